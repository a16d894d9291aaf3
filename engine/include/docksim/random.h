// docksim — deterministic random numbers. Every stream is a std::mt19937_64 seeded
// explicitly and kept in State; the distributions are written here (not std::*_distribution,
// whose algorithms differ between standard libraries), so a seed means the same numbers
// everywhere.
#pragma once

#include <cstdint>
#include <random>

namespace docksim {

using Rng = std::mt19937_64;

// Uniform in [0, 1) with 53 random bits.
double uniform01(Rng& rng);
// Uniform in [lo, hi).
double uniform(Rng& rng, double lo, double hi);
// Standard normal (Box-Muller, one variate per two uniforms).
double standard_normal(Rng& rng);
// Derives an independent seed for a sub-stream (splitmix64 of seed and stream id).
std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream);

}  // namespace docksim
