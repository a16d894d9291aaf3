#include "docksim/agents/rliable_metrics.h"

#include <algorithm>
#include <stdexcept>

#include "docksim/agents/eval_stats.h"
#include "docksim/agents/nn/random.h"

namespace docksim::agents {

namespace {

std::vector<double> task_means(const ScoreMatrix& x) {
  std::vector<double> m(static_cast<std::size_t>(x.cols()));
  for (Eigen::Index t = 0; t < x.cols(); ++t) m[static_cast<std::size_t>(t)] = x.col(t).mean();
  return m;
}

void check(const ScoreMatrix& x) {
  if (x.rows() < 1 || x.cols() < 1) throw std::invalid_argument("a score matrix needs at least one run and one task");
}

// One stratified resample of x: column t gets x's column t at rows drawn with replacement.
void resample(const ScoreMatrix& x, nn::Rng& rng, ScoreMatrix& out) {
  out.resize(x.rows(), x.cols());
  const auto n = static_cast<std::size_t>(x.rows());
  for (Eigen::Index t = 0; t < x.cols(); ++t)
    for (Eigen::Index r = 0; r < x.rows(); ++r) {
      const auto k = std::min(n - 1, static_cast<std::size_t>(nn::uniform01(rng) * static_cast<double>(n)));
      out(r, t) = x(static_cast<Eigen::Index>(k), t);
    }
}

IntervalEstimates intervals(std::vector<double> point, const std::vector<std::vector<double>>& stats,
                            double confidence) {
  IntervalEstimates e;
  e.point = std::move(point);
  const double tail = 50.0 * (1.0 - confidence);
  for (std::size_t k = 0; k < e.point.size(); ++k) {
    std::vector<double> v;
    v.reserve(stats.size());
    for (const auto& s : stats) v.push_back(s[k]);
    e.low.push_back(percentile(v, tail));
    e.high.push_back(percentile(std::move(v), 100.0 - tail));
  }
  return e;
}

}  // namespace

double aggregate_mean(const ScoreMatrix& x) {
  check(x);
  const auto m = task_means(x);
  double s = 0;
  for (double v : m) s += v;
  return s / static_cast<double>(m.size());
}

double aggregate_median(const ScoreMatrix& x) {
  check(x);
  auto m = task_means(x);
  std::sort(m.begin(), m.end());
  const std::size_t n = m.size();
  return n % 2 ? m[n / 2] : 0.5 * (m[n / 2 - 1] + m[n / 2]);
}

double aggregate_iqm(const ScoreMatrix& x) {
  check(x);
  return interquartile_mean(std::vector<double>(x.data(), x.data() + x.size()));
}

double aggregate_optimality_gap(const ScoreMatrix& x, double gamma) {
  check(x);
  return gamma - x.array().min(gamma).mean();
}

double probability_of_improvement(const ScoreMatrix& x, const ScoreMatrix& y) {
  check(x);
  check(y);
  if (x.cols() != y.cols()) throw std::invalid_argument("probability of improvement: the matrices need the same tasks");
  double sum = 0;
  for (Eigen::Index t = 0; t < x.cols(); ++t) {
    if (x.rows() == y.rows() && x.col(t) == y.col(t)) {
      sum += 0.5;
      continue;
    }
    double u = 0;  // Mann-Whitney U of x's runs: pairs x > y, plus half of the ties
    for (Eigen::Index i = 0; i < x.rows(); ++i)
      for (Eigen::Index j = 0; j < y.rows(); ++j) u += x(i, t) > y(j, t) ? 1.0 : x(i, t) == y(j, t) ? 0.5 : 0.0;
    sum += u / static_cast<double>(x.rows() * y.rows());
  }
  return sum / static_cast<double>(x.cols());
}

std::vector<double> score_distribution(const ScoreMatrix& x, const std::vector<double>& taus) {
  check(x);
  std::vector<double> out;
  for (double tau : taus) out.push_back((x.array() > tau).cast<double>().mean());
  return out;
}

IntervalEstimates stratified_bootstrap(const ScoreMatrix& x, const Statistic& f, int reps, std::uint64_t seed,
                                       double confidence) {
  check(x);
  nn::Rng rng(seed);
  ScoreMatrix sample;
  std::vector<std::vector<double>> stats;
  stats.reserve(static_cast<std::size_t>(reps));
  for (int r = 0; r < reps; ++r) {
    resample(x, rng, sample);
    stats.push_back(f(sample));
  }
  return intervals(f(x), stats, confidence);
}

IntervalEstimates stratified_bootstrap(const ScoreMatrix& x, const ScoreMatrix& y, const PairStatistic& f, int reps,
                                       std::uint64_t seed, double confidence) {
  check(x);
  check(y);
  nn::Rng rng(seed);
  ScoreMatrix sx, sy;
  std::vector<std::vector<double>> stats;
  stats.reserve(static_cast<std::size_t>(reps));
  for (int r = 0; r < reps; ++r) {
    resample(x, rng, sx);
    resample(y, rng, sy);
    stats.push_back(f(sx, sy));
  }
  return intervals(f(x, y), stats, confidence);
}

}  // namespace docksim::agents
