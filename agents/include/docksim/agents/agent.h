// docksim agents — what the trainer (trainer.h) sees of a learning algorithm (td3.h, sac.h,
// ppo.h). Observations reach the agent raw; it normalises them itself (its ObsNormalizer, which
// the trainer updates with every new observation, as SB3's VecNormalize does), so replay
// buffers can keep raw observations and normalise batches with the current statistics.
// Actions are in [-1, 1] (the environment clips what it receives).
#pragma once

#include <cstdint>
#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

#include "docksim/agents/archive.h"
#include "docksim/agents/data_parallel.h"
#include "docksim/thread_pool.h"
#include "docksim/agents/nn/mlp.h"
#include "docksim/agents/nn/split.h"
#include "docksim/agents/obs_normalizer.h"
#include "docksim/agents/policy_file.h"

namespace docksim::agents {

// One step of N environments, column i for environment i.
struct StepBatch {
  const nn::Matrix& obs;        // [D, N] raw observations the actions were chosen for
  const nn::Matrix& actions;    // [A, N] what act() returned
  const std::vector<double>& rewards;
  const std::vector<std::uint8_t>& terminated;
  const std::vector<std::uint8_t>& truncated;
  const nn::Matrix& final_obs;  // [D, N] the observation this step produced (an episode's last one)
  const nn::Matrix& next_obs;   // [D, N] what the agent sees next (the reset one where an episode ended)
};

class Agent {
 public:
  virtual ~Agent() = default;
  virtual std::string algorithm() const = 0;
  virtual int num_envs() const { return 1; }
  ObsNormalizer& normalizer() { return norm_; }
  // Threads for work that splits exactly in two (the twin critics, the halves of the large
  // products: nn/split.h); null: one thread. The results do not depend on it.
  void set_thread_pool(ThreadPool* pool) {
    pool_ = pool;
    halves_.pool = pool;
  }
  // Data-parallel training over the ranks of `dp` (data_parallel.h; PPO only: the others throw
  // std::invalid_argument). Called once, before training or load().
  virtual void set_data_parallel(DataParallel* dp);
  // Data parallel: merges what every rank has seen into statistics shared by all (collective).
  virtual void sync_statistics() {}

  // Exploration actions [A, N] for the raw observations [D, N].
  virtual void act(const nn::Matrix& obs, nn::Matrix& actions) = 0;
  // Stores the step and runs the updates that are due.
  virtual void observe(const StepBatch& step) = 0;
  // Names of the logged losses, and their means over the updates since the last call (the
  // previous means when no update ran since; NaN before the first update).
  virtual std::vector<std::string> loss_names() const = 0;
  std::vector<double> take_losses();
  // The deterministic policy (networks, normalisation; the trainer adds spaces and scenario).
  virtual PolicyFile export_policy() = 0;
  // Everything needed to continue bit-identically: networks, targets, optimisers, buffers,
  // RNG states, normaliser, counters.
  virtual void save(Archive& ar) = 0;
  virtual void load(const Archive& ar) = 0;

 protected:
  void record_losses(std::initializer_list<double> values);
  void save_common(Archive& ar) const;
  void load_common(const Archive& ar);
  // The policy-file view of a network whose parameters are `net` (tensors renamed "policy.").
  PolicyFile policy_from(nn::Mlp& net, int take, const std::string& squash) const;
  // a() and b() side by side on the pool (they must share no state), else one after the other.
  // Inside them the products do not split again.
  void both(const std::function<void()>& a, const std::function<void()>& b);
  // The pool as the nn core's two-way runner (give it to an nn::SplitScope around an update),
  // or null without a second thread.
  nn::TwoWay* halves() { return pool_ && pool_->size() >= 2 ? &halves_ : nullptr; }

  ObsNormalizer norm_;
  ThreadPool* pool_ = nullptr;
  struct PoolHalves : nn::TwoWay {
    ThreadPool* pool = nullptr;
    void run(const std::function<void(int)>& half) override { pool->run(2, half); }
  } halves_;
  std::vector<double> loss_sum_, last_losses_;
  std::int64_t loss_count_ = 0;
};

// "relu" or "tanh" -> Activation (std::invalid_argument otherwise).
nn::Activation hidden_activation(const std::string& name);
// std::vector<int64> -> the MLP's hidden sizes.
std::vector<nn::Index> to_sizes(const std::vector<std::int64_t>& v);

}  // namespace docksim::agents
