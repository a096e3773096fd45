#pragma once

#include <string>
#include <vector>

namespace atb::io {

// The candidate closest to `word` by edit distance, or "" if none is plausibly meant.
std::string findClosestMatch(const std::string& word, const std::vector<std::string>& candidates);

// " (did you mean 'x'?)" or "".
std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace atb::io
