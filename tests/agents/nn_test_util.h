// Small helpers shared by the nn tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "docksim/agents/nn/mlp.h"
#include "docksim/agents/nn/random.h"

namespace docksim::nn::testing {

// Uniform random matrix from its own seed.
template <typename T>
Mat<T> random_mat(Index rows, Index cols, std::uint64_t seed, double lo = -1.0, double hi = 1.0) {
  Rng rng(seed);
  Mat<T> m(rows, cols);
  fill_uniform<T>(m, rng, lo, hi);
  return m;
}

// max |a - b| / max |b|: how closely float gradients follow the double ones.
template <typename A, typename B>
double relative_to_max(const A& a, const B& b) {
  const double scale = b.template cast<double>().cwiseAbs().maxCoeff();
  return (a.template cast<double>() - b.template cast<double>()).cwiseAbs().maxCoeff() / scale;
}

}  // namespace docksim::nn::testing
