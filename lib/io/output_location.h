#pragma once
// The folder a command writes into (its -o): created if missing, and refused with one message
// (an InputError, exit code 2) if it is not a folder the process can write into: an existing
// file, a device such as /dev/null, a path under a regular file, a read-only folder.

#include <string>

namespace atb::io {

// Creates `dir` (and its parents) if needed and checks that a file can be made in it.
void prepareOutputDirectory(const std::string& dir);

}  // namespace atb::io
