#pragma once
// The one way every loader reads an input file (experiment, body, muscles, posture, study, deck):
// whole, and only if it is a regular file of at most kMaxInputFileBytes. A device (/dev/zero), a
// FIFO or a directory named as an input is an InputError at once instead of a read that never
// ends or fills the memory.

#include <cstdint>
#include <string>

namespace atb::io {

inline constexpr std::uint64_t kMaxInputFileBytes = 16u << 20;  // 16 MiB
inline constexpr const char* kMaxInputFileText = "16 MiB";

// The file's bytes. Throws InputError "PATH: cannot open WHAT (missing or unreadable)", or
// naming PATH and why it is not read (not a regular file, over the limit). `what` says what the
// file is in that message, e.g. "file" or "the deck".
std::string readInputFile(const std::string& path, const std::string& what = "file");

}  // namespace atb::io
