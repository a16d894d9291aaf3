// docksim agents — PPO's on-policy rollout storage and GAE (as SB3's RolloutBuffer).
// n_steps × n_envs transitions, column t·n_envs + i for step t of env i: normalised obs, the
// sampled (unclipped) actions, log π_old, V_old, rewards (already scaled, with the time-limit
// bootstrap r += γ V(s_final) added by the agent) and done_t = "the episode ended at step t".
// GAE (Schulman et al. 2016), backwards over t with next_nonterminal = 1 - done_t:
//   δ_t = r_t + γ V_{t+1} (1 - done_t) - V_t,     A_t = δ_t + γ λ (1 - done_t) A_{t+1}
//   R_t = A_t + V_t       (V_T = V(s_T) of the observation after the last step)
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "docksim/agents/archive.h"
#include "docksim/agents/nn/random.h"
#include "docksim/agents/nn/tensor.h"

namespace docksim::agents {

class RolloutBuffer {
 public:
  RolloutBuffer(std::int64_t n_steps, std::int64_t n_envs, nn::Index obs_size, nn::Index action_size);

  bool full() const { return pos_ == n_steps_; }
  std::int64_t steps() const { return pos_; }
  void clear() { pos_ = 0; }
  // One step of every env: obs [D, N], actions [A, N], logp, values [1, N], rewards, done [N].
  void add(const nn::Matrix& obs, const nn::Matrix& actions, const nn::RowVector& logp, const nn::RowVector& values,
           const std::vector<double>& rewards, const std::vector<std::uint8_t>& done);
  void compute_gae(const nn::RowVector& last_values, double gamma, double lambda);
  // A permutation of 0 .. size-1 (Fisher-Yates from rng), for minibatches.
  std::vector<std::int64_t> permutation(nn::Rng& rng) const;
  std::int64_t size() const { return n_steps_ * n_envs_; }

  nn::Matrix obs, actions;                       // [D, size], [A, size]
  nn::RowVector logp, values, rewards, dones;    // [1, size]
  nn::RowVector advantages, returns;             // [1, size] after compute_gae

  void save(Archive& ar, const std::string& prefix) const;
  void load(const Archive& ar, const std::string& prefix);

 private:
  std::int64_t n_steps_, n_envs_, pos_ = 0;
};

}  // namespace docksim::agents
