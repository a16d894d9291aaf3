// docksim agents — running observation normalisation and reward scaling, as SB3's
// VecNormalize / RunningMeanStd and Gymnasium's NormalizeObservation / NormalizeReward
// (which CleanRL's PPO uses):
//   statistics (float64):  mean₀ = 0, var₀ = 1, count₀ = 1e-4; a batch of n samples with mean
//     m_b, population variance v_b updates (Chan et al.)  δ = m_b - mean, N = count + n,
//     mean += δ n / N,  var = (var·count + v_b·n + δ² count n / N) / N,  count = N
//   observation:  x̂ = clip((x - mean) / sqrt(var + ε), -clip, clip)  computed in double, stored float32
//   reward:       G ← γ G + r (G reset at episode ends), statistics of G, r̂ = clip(r / sqrt(var_G + ε), ±clip)
// Disabled, the normaliser is the identity (and update() does nothing). Policy files carry
// mean, var, ε and clip, so a policy normalises exactly as it did in training.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "docksim/agents/nn/tensor.h"

namespace docksim::agents {

struct RunningMeanStd {
  std::vector<double> mean, var;
  double count = 1e-4;
  explicit RunningMeanStd(std::size_t n = 0) : mean(n, 0.0), var(n, 1.0) {}
  // One column per sample.
  void update(const nn::Matrix& batch);
  // One-dimensional statistics (size 1): one value per sample.
  void update(std::span<const double> values);
  // The batch's mean and population variance of dimension i, merged in.
  void merge(std::size_t i, double batch_mean, double batch_var, double n);
  // Another set of statistics (of `other.count` samples) merged in, every dimension.
  void merge(const RunningMeanStd& other);
  // Statistics of no sample yet (count 0), to accumulate a batch of batches in.
  static RunningMeanStd empty(std::size_t n);
};

class ObsNormalizer {
 public:
  ObsNormalizer() = default;
  ObsNormalizer(std::size_t size, bool enabled, double epsilon = 1e-8, double clip = 10.0)
      : enabled_(enabled), epsilon_(epsilon), clip_(clip), rms_(size) {}

  bool enabled() const { return enabled_; }
  double epsilon() const { return epsilon_; }
  double clip() const { return clip_; }
  RunningMeanStd& stats() { return rms_; }
  const RunningMeanStd& stats() const { return rms_; }
  void update(const nn::Matrix& obs) {
    if (!enabled_) return;
    rms_.update(obs);
    if (shared_) pending_.update(obs);
  }
  // Data parallel (ppo.h), as RLlib's MeanStdFilter: each rank updates its statistics with its
  // own observations and also keeps them apart (pending()); merge_ranks() makes the statistics
  // those of the last merge with every rank's pending ones merged in, the same on every rank.
  void set_shared(bool on) {
    shared_ = on;
    base_ = rms_;
    pending_ = RunningMeanStd::empty(rms_.mean.size());
  }
  RunningMeanStd& pending() { return pending_; }
  RunningMeanStd& base() { return base_; }
  void merge_ranks(const std::vector<RunningMeanStd>& pending_by_rank);
  // out may alias raw.
  void normalize(const nn::Matrix& raw, nn::Matrix& out) const;

 private:
  bool enabled_ = false, shared_ = false;
  double epsilon_ = 1e-8, clip_ = 10.0;
  RunningMeanStd rms_, base_, pending_;
};

class RewardScaler {
 public:
  RewardScaler(std::size_t num_envs = 1, bool enabled = false, double gamma = 0.99, double epsilon = 1e-8,
               double clip = 10.0)
      : enabled_(enabled), gamma_(gamma), epsilon_(epsilon), clip_(clip), rms_(1), returns_(num_envs, 0.0) {}
  // Scales the rewards of one vector step in place; done[i] ends env i's running return.
  void scale(std::vector<double>& rewards, const std::vector<std::uint8_t>& done);
  RunningMeanStd& stats() { return rms_; }
  const RunningMeanStd& stats() const { return rms_; }
  std::vector<double>& returns() { return returns_; }
  const std::vector<double>& returns() const { return returns_; }
  // As ObsNormalizer::set_shared, for the statistics of the discounted returns.
  void set_shared(bool on) {
    shared_ = on;
    base_ = rms_;
    pending_ = RunningMeanStd::empty(1);
  }
  RunningMeanStd& pending() { return pending_; }
  RunningMeanStd& base() { return base_; }
  void merge_ranks(const std::vector<RunningMeanStd>& pending_by_rank);

 private:
  bool enabled_, shared_ = false;
  double gamma_, epsilon_, clip_;
  RunningMeanStd rms_, base_, pending_;
  std::vector<double> returns_;
};

}  // namespace docksim::agents
