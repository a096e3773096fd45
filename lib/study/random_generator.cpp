#include "study/random_generator.h"

namespace atb::study {

namespace {

std::uint64_t rotateLeft(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

// splitmix64: spreads any seed (even 0) over the 256-bit state, as the xoshiro authors advise.
std::uint64_t nextSplitMix(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

}  // namespace

RandomGenerator::RandomGenerator(std::uint64_t seed) {
    for (std::uint64_t& word : m_state) word = nextSplitMix(seed);
}

std::uint64_t RandomGenerator::nextBits() {
    const std::uint64_t result = rotateLeft(m_state[1] * 5, 7) * 9;
    const std::uint64_t t = m_state[1] << 17;
    m_state[2] ^= m_state[0];
    m_state[3] ^= m_state[1];
    m_state[1] ^= m_state[2];
    m_state[0] ^= m_state[3];
    m_state[2] ^= t;
    m_state[3] = rotateLeft(m_state[3], 45);
    return result;
}

double RandomGenerator::nextUniform() { return static_cast<double>(nextBits() >> 11) * 0x1.0p-53; }

std::uint64_t RandomGenerator::nextBelow(std::uint64_t n) {
    // Reject the top partial block of 2^64 so every residue is equally likely.
    const std::uint64_t limit = -n % n;  // (2^64 - n) mod n = 2^64 mod n
    for (;;) {
        const std::uint64_t x = nextBits();
        if (x >= limit) return x % n;
    }
}

}  // namespace atb::study
