// docksim nn — seeded random numbers for initialisation and sampling. The generator is an
// explicit std::mt19937_64 (fully specified by the C++ standard); the transforms are written
// here rather than taken from std::*_distribution, whose algorithms differ between standard
// libraries, so one seed gives the same numbers with any compiler. They are the same
// algorithms as docksim/random.h (53-bit uniform, Box-Muller), repeated so this library needs
// only Eigen.
#pragma once

#include <random>

#include "docksim/agents/nn/tensor.h"

namespace docksim::nn {

using Rng = std::mt19937_64;

// Uniform in [0, 1) with 53 random bits: one draw.
double uniform01(Rng& rng);
// Uniform in [lo, hi).
double uniform(Rng& rng, double lo, double hi);
// Standard normal by Box-Muller, cosine branch only: two uniform draws per variate.
double standard_normal(Rng& rng);

// Fill M in column-major order (column 0 top to bottom, then column 1, ...).
template <typename T>
void fill_uniform(MatOut<T> M, Rng& rng, double lo, double hi);
template <typename T>
void fill_standard_normal(MatOut<T> M, Rng& rng);

}  // namespace docksim::nn
