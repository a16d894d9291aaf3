#include "docksim/agents/obs_normalizer.h"

#include <algorithm>
#include <cmath>

namespace docksim::agents {

void RunningMeanStd::merge(std::size_t i, double m, double v, double n) {
  const double total = count + n;
  const double delta = m - mean[i];
  mean[i] += delta * n / total;
  var[i] = (var[i] * count + v * n + delta * delta * count * n / total) / total;
}

void RunningMeanStd::merge(const RunningMeanStd& o) {
  if (o.count <= 0) return;
  for (std::size_t i = 0; i < mean.size(); ++i) merge(i, o.mean[i], o.var[i], o.count);
  count += o.count;
}

RunningMeanStd RunningMeanStd::empty(std::size_t n) {
  RunningMeanStd r(n);
  r.count = 0;
  return r;
}

void RunningMeanStd::update(const nn::Matrix& batch) {
  if (batch.cols() == 0) return;
  const double n = static_cast<double>(batch.cols());
  for (std::size_t i = 0; i < mean.size(); ++i) {
    const auto row = batch.row(static_cast<nn::Index>(i));
    double m = 0, v = 0;
    for (nn::Index j = 0; j < row.size(); ++j) m += row(j);
    m /= n;
    for (nn::Index j = 0; j < row.size(); ++j) v += (row(j) - m) * (row(j) - m);
    merge(i, m, v / n, n);
  }
  count += n;
}

void RunningMeanStd::update(std::span<const double> values) {
  if (values.empty()) return;
  const double n = static_cast<double>(values.size());
  double m = 0, v = 0;
  for (double x : values) m += x;
  m /= n;
  for (double x : values) v += (x - m) * (x - m);
  merge(0, m, v / n, n);
  count += n;
}

namespace {
// The statistics of the last merge with every rank's pending statistics merged in, rank by rank.
void merge_into(RunningMeanStd& rms, RunningMeanStd& base, RunningMeanStd& pending,
                const std::vector<RunningMeanStd>& by_rank) {
  rms = base;
  for (const auto& p : by_rank) rms.merge(p);
  base = rms;
  pending = RunningMeanStd::empty(rms.mean.size());
}
}  // namespace

void ObsNormalizer::merge_ranks(const std::vector<RunningMeanStd>& by_rank) {
  if (enabled_) merge_into(rms_, base_, pending_, by_rank);
}

void RewardScaler::merge_ranks(const std::vector<RunningMeanStd>& by_rank) {
  if (enabled_) merge_into(rms_, base_, pending_, by_rank);
}

void ObsNormalizer::normalize(const nn::Matrix& raw, nn::Matrix& out) const {
  if (&out != &raw) out.resize(raw.rows(), raw.cols());
  if (!enabled_) {
    if (&out != &raw) out = raw;
    return;
  }
  for (nn::Index j = 0; j < raw.cols(); ++j)
    for (nn::Index i = 0; i < raw.rows(); ++i) {
      const auto k = static_cast<std::size_t>(i);
      const double x = (static_cast<double>(raw(i, j)) - rms_.mean[k]) / std::sqrt(rms_.var[k] + epsilon_);
      out(i, j) = static_cast<float>(std::clamp(x, -clip_, clip_));
    }
}

void RewardScaler::scale(std::vector<double>& rewards, const std::vector<std::uint8_t>& done) {
  if (!enabled_) return;
  for (std::size_t i = 0; i < rewards.size(); ++i) returns_[i] = returns_[i] * gamma_ + rewards[i];
  rms_.update(returns_);
  if (shared_) pending_.update(returns_);
  const double s = std::sqrt(rms_.var[0] + epsilon_);
  for (std::size_t i = 0; i < rewards.size(); ++i) {
    rewards[i] = std::clamp(rewards[i] / s, -clip_, clip_);
    if (done[i]) returns_[i] = 0.0;
  }
}

}  // namespace docksim::agents
