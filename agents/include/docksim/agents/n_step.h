// docksim agents — n-step returns for TD3 and SAC (td3.n_step, sac.n_step; Sutton & Barto §7.1,
// as Rainbow and SB3's n-step replay): each environment's last n transitions wait in a window;
// the oldest leaves as one replay transition
//   (s_t, a_t, R = Σ_{k<m} γ^k r_{t+k}, s_{t+m}, terminated, discount γ^m)
// with m = n, or, when the episode ends at t + m ≤ t + n, every waiting transition leaves with
// the rest of the episode's rewards (m < n): a terminated episode does not bootstrap, a
// truncated one (the time limit) bootstraps from its last observation with γ^m. The TD target
// is then y = R + discount · (1 - terminated) · Q'(s_{t+m}, ·). Rewards are summed in double,
// after the reward scale. n = 1 is not routed through here (the agents keep their one-step
// arithmetic, bit for bit). The windows are part of a checkpoint: a resumed run continues them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "docksim/agents/agent.h"
#include "docksim/agents/archive.h"
#include "docksim/agents/nn/tensor.h"
#include "docksim/agents/replay_buffer.h"

namespace docksim::agents {

class NStepWindows {
 public:
  NStepWindows(int n, double gamma, nn::Index obs_size, nn::Index action_size);

  // One step of every environment: the windows advance and what leaves them goes into `replay`
  // (oldest first, environment by environment). Returns the step's transitions (columns).
  std::int64_t add(const StepBatch& s, double reward_scale, ReplayBuffer& replay);
  // Transitions waiting in the windows (for tests and the progress of a short run).
  std::int64_t pending() const;

  void save(Archive& ar, const std::string& prefix) const;
  void load(const Archive& ar, const std::string& prefix);

 private:
  struct Window {
    nn::Matrix obs, actions;       // [D, n], [A, n]: columns 0..count-1 wait, oldest first
    std::vector<double> rewards;   // scaled rewards, oldest first
    int count = 0;
  };
  // The oldest `leave` transitions of `w` go to `replay`, all bootstrapping from next_obs.
  void emit(Window& w, int leave, const float* next_obs, bool terminated, ReplayBuffer& replay) const;
  Window fresh() const;

  int n_;
  double gamma_;
  nn::Index D_, A_;
  std::vector<Window> windows_;  // one per environment column
};

}  // namespace docksim::agents
