#pragma once
// Files that are either the old or the new version, never half written: the text goes to a
// temporary file next to the target, which is then renamed over it (atomic on POSIX).

#include <optional>
#include <string>

namespace atb::study {

// Throws std::runtime_error if the file cannot be written.
void writeFileAtomically(const std::string& path, const std::string& text);

// The file's text, or nothing if it does not exist or cannot be read.
std::optional<std::string> readTextFile(const std::string& path);

}  // namespace atb::study
