#pragma once
// Names that become a folder under the output folder (an experiment's or a study's name): one
// plain path component, short enough that the run's working names (".<name>.partial.XXXXXX",
// ".<name>.lock") fit the file system's 255-byte limit.

#include <cstddef>
#include <optional>
#include <string>

namespace atb::io {

// 255 bytes (NAME_MAX) less the 16 that ".<name>.partial.XXXXXX" adds to the name.
constexpr std::size_t kMaxFolderNameBytes = 239;

// Why `name` cannot be a folder name, or nothing if it can: empty, ".", "..", a slash,
// backslash, space, NUL or other control character, or longer than kMaxFolderNameBytes.
std::optional<std::string> findFolderNameProblem(const std::string& name);

// Throws InputError "<what> '<name>': <problem>" if the name is not a plain folder name.
void checkFolderName(const std::string& name, const std::string& what);

}  // namespace atb::io
