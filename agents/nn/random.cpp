#include "docksim/agents/nn/random.h"

#include <cmath>
#include <numbers>

namespace docksim::nn {

double uniform01(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double uniform(Rng& rng, double lo, double hi) { return lo + (hi - lo) * uniform01(rng); }

double standard_normal(Rng& rng) {
  const double u1 = 1.0 - uniform01(rng);  // (0, 1]: log is finite
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

template <typename T>
void fill_uniform(MatOut<T> M, Rng& rng, double lo, double hi) {
  for (Index j = 0; j < M.cols(); ++j)
    for (Index i = 0; i < M.rows(); ++i) M(i, j) = static_cast<T>(uniform(rng, lo, hi));
}

template <typename T>
void fill_standard_normal(MatOut<T> M, Rng& rng) {
  for (Index j = 0; j < M.cols(); ++j)
    for (Index i = 0; i < M.rows(); ++i) M(i, j) = static_cast<T>(standard_normal(rng));
}

template void fill_uniform<float>(MatOut<float>, Rng&, double, double);
template void fill_uniform<double>(MatOut<double>, Rng&, double, double);
template void fill_standard_normal<float>(MatOut<float>, Rng&);
template void fill_standard_normal<double>(MatOut<double>, Rng&);

}  // namespace docksim::nn
