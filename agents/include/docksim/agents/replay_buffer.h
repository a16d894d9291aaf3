// docksim agents — the off-policy replay buffer of TD3 and SAC (as SB3's ReplayBuffer):
// a ring of `capacity` transitions (s, a, r, s', terminated) with raw float32 observations
// (one column each). done = terminated only: a time-limit truncation bootstraps from s'
// (SB3's handle_timeout_termination). Sampling draws indices uniformly with replacement from
// the agent's RNG: floor(u · size) with u the 53-bit uniform of nn/random.h. With n-step returns
// (n_step.h) each transition also carries its bootstrap discount γ^m (`discounts`: true).
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "docksim/agents/agent.h"
#include "docksim/agents/archive.h"
#include "docksim/agents/nn/random.h"
#include "docksim/agents/nn/tensor.h"

namespace docksim::agents {

struct ReplayBatch {
  nn::Matrix obs, actions, next_obs;  // [D, B], [A, B], [D, B]
  nn::RowVector rewards, dones;       // [1, B]
  nn::RowVector discounts;            // [1, B] γ^m of each transition (buffers with discounts only)
};

class ReplayBuffer {
 public:
  ReplayBuffer(std::int64_t capacity, nn::Index obs_size, nn::Index action_size, bool discounts = false);

  std::int64_t size() const { return size_; }
  std::int64_t capacity() const { return capacity_; }
  void add(std::span<const float> obs, std::span<const float> action, double reward, std::span<const float> next_obs,
           bool terminated);
  // A transition with its own bootstrap discount (a buffer made with discounts = true).
  void add(std::span<const float> obs, std::span<const float> action, double reward, std::span<const float> next_obs,
           bool terminated, double discount);
  // Every environment's transition of one step (s, a, reward_scale · r, final s', terminated);
  // returns how many were added.
  std::int64_t add(const StepBatch& s, double reward_scale);
  void sample(nn::Index batch, nn::Rng& rng, ReplayBatch& out) const;

  // The filled part and the write position (storage grows as the buffer fills).
  void save(Archive& ar, const std::string& prefix) const;
  void load(const Archive& ar, const std::string& prefix);

 private:
  void grow(std::int64_t n);
  void put(std::span<const float> obs, std::span<const float> action, double reward, std::span<const float> next_obs,
           bool terminated);

  std::int64_t capacity_, size_ = 0, pos_ = 0;
  bool with_discounts_;
  nn::Matrix obs_, actions_, next_obs_;
  nn::RowVector rewards_, dones_, discounts_;
};

}  // namespace docksim::agents
