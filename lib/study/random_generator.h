#pragma once
// A small, seedable random number generator for sampled study designs: xoshiro256** (Blackman
// and Vigna 2018) seeded through splitmix64. No global state and no std::random_device, and
// unlike the std distributions its output is the same with every compiler and library, so a
// seed in a study file names the same cases everywhere.

#include <cstdint>

namespace atb::study {

class RandomGenerator {
public:
    explicit RandomGenerator(std::uint64_t seed);

    std::uint64_t nextBits();
    // Uniform in [0, 1), with 53 random bits.
    double nextUniform();
    // Uniform in {0, ..., n - 1} without modulo bias (n >= 1).
    std::uint64_t nextBelow(std::uint64_t n);

private:
    std::uint64_t m_state[4];
};

}  // namespace atb::study
