#include "docksim/agents/eval_stats.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "docksim/agents/nn/random.h"

namespace docksim::agents {

double percentile(std::vector<double> v, double q) {  // numpy.percentile, method "linear"
  std::sort(v.begin(), v.end());
  const double pos = q / 100.0 * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

double interquartile_mean(std::vector<double> x) {
  if (x.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(x.begin(), x.end());
  const std::size_t cut = x.size() / 4;
  double s = 0;
  for (std::size_t i = cut; i < x.size() - cut; ++i) s += x[i];
  return s / static_cast<double>(x.size() - 2 * cut);
}

Interval iqm_bootstrap_ci(const std::vector<double>& all, int reps, std::uint64_t seed, double confidence) {
  std::vector<double> x;
  for (double v : all)
    if (std::isfinite(v)) x.push_back(v);
  Interval out;
  out.n = static_cast<int>(x.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (x.empty()) return {nan, nan, nan, 0};
  out.estimate = interquartile_mean(x);
  nn::Rng rng(seed);
  std::vector<double> stats, sample(x.size());
  stats.reserve(static_cast<std::size_t>(reps));
  for (int r = 0; r < reps; ++r) {
    for (auto& s : sample)
      s = x[std::min(x.size() - 1, static_cast<std::size_t>(nn::uniform01(rng) * static_cast<double>(x.size())))];
    stats.push_back(interquartile_mean(sample));
  }
  const double tail = 50.0 * (1.0 - confidence);
  out.low = percentile(stats, tail);
  out.high = percentile(stats, 100.0 - tail);
  return out;
}

}  // namespace docksim::agents
