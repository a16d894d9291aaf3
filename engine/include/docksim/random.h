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

// The named sub-streams, the one list of what each seed feeds (the numbers are part of every
// recorded run: changing one changes the runs). A stream is derived from its parent seed with
// derive_seed(parent, stream); streams of different parents may share a number.
enum class SeedStream : std::uint64_t {
  // of an episode's seed (DockingEnv) or a scenario's seed
  kCurrent = 1,       // the current process's random walk (currents/current.cpp)
  kSpawns = 2,        // a DockingEnv's start draws (task/env.cpp; docksim simulate --random-start)
  kRangeNoise = 3,    // the sensors' range noise (task/env_sensors.cpp)
  kCoefficients = 4,  // the episode's scale factors on the vehicle's coefficients (task/env.cpp)
  kToyEnv = 7,        // PointReachEnv's start draws (agents/toy_env.cpp)
  // of a training run's train.seed (agents/trainer.cpp)
  kAgent = 1,         // the networks' initialisation, exploration and minibatches (then per MPI rank: index rank)
  kEvaluation = 2,    // the periodic evaluation's first reset
  kTrainingEnvs = 100 // training environment i: kTrainingEnvs + i, then its episode e: index e
};
inline std::uint64_t derive_seed(std::uint64_t seed, SeedStream stream) {
  return derive_seed(seed, static_cast<std::uint64_t>(stream));
}

}  // namespace docksim
