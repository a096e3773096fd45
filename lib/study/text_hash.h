#pragma once
// FNV-1a, 64 bit: a stable fingerprint of text (the same on every platform and run, unlike
// std::hash), used to recognise a finished case on resume.

#include <cstdint>
#include <string>

namespace atb::study {

constexpr std::uint64_t kTextHashStart = 0xcbf29ce484222325ULL;

inline std::uint64_t calcTextHash(const std::string& text, std::uint64_t hash = kTextHashStart) {
    for (unsigned char c : text) hash = (hash ^ c) * 0x100000001b3ULL;
    return hash;
}

}  // namespace atb::study
