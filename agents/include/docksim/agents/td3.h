// docksim agents — TD3 (Fujimoto et al. 2018, "Addressing Function Approximation Error in
// Actor-Critic Methods"), as SB3 / CleanRL td3_continuous_action.py. See td3.cpp.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "docksim/agents/agent.h"
#include "docksim/agents/config.h"
#include "docksim/agents/nn/adam.h"
#include "docksim/agents/nn/critic.h"
#include "docksim/agents/n_step.h"
#include "docksim/agents/replay_buffer.h"

namespace docksim::agents {

struct Td3Config {
  static constexpr const char* kAlgorithm = "td3";  // its name in the registry (algorithms.h)
  std::vector<std::int64_t> hidden_sizes = {400, 300, 200, 100};  // paper: actor and both critics
  std::string activation = "relu";     // paper; the actor's output is tanh (paper, SB3)
  double learning_rate = 1e-3;         // SB3, Spinning Up (actor and critics)
  std::int64_t buffer_size = 1000000;  // SB3, Spinning Up
  std::int64_t batch_size = 100;       // Spinning Up, SB2 (SB3: 256)
  std::int64_t learning_starts = 1000; // uniform random steps first: docksim, between SB3 (100) and
                                       // Spinning Up (10000): ~10 episodes, 1% of the paper's budget
  double tau = 0.005;                  // Polyak factor (SB3, Spinning Up)
  double gamma = 0.99;                 // discount (SB3, Spinning Up)
  double exploration_noise = 0.1;      // σ of the Gaussian action noise (paper, Spinning Up)
  double target_noise = 0.2;           // target policy smoothing σ (SB3, paper of Fujimoto)
  double target_noise_clip = 0.5;      // ... clipped to ±this (SB3)
  std::int64_t policy_delay = 2;       // critic updates per actor/target update (SB3)
  std::int64_t train_freq = 1;         // env steps between updates (SB3)
  std::int64_t gradient_steps = 1;     // updates each time (SB3)
  bool normalize_obs = true;           // running mean/std (SB3 VecNormalize): docksim, positions span
                                       // ±11 m while rates stay below 1
  std::int64_t n_step = 1;             // rewards summed into each TD target (n_step.h); 1: one-step (SB3)
  double reward_scale = 1.0;           // rewards × this in the TD target (SB3: 1; Adam is scale-free)
};
ConfigFields td3_fields(Td3Config& c, const std::string& prefix = "td3.");
// Problems across its keys ("" if none); `runs`: td3 is the algorithm that trains (algorithms.h).
std::string td3_config_problem(const Td3Config& c, bool runs);

class Td3Agent final : public Agent {
 public:
  Td3Agent(const Td3Config& config, nn::Index obs_size, nn::Index action_size, std::uint64_t seed);
  std::string algorithm() const override { return "td3"; }
  void act(const nn::Matrix& obs, nn::Matrix& actions) override;
  void observe(const StepBatch& step) override;
  std::vector<std::string> loss_names() const override { return {"critic_loss", "actor_loss", "q_mean"}; }
  PolicyFile export_policy() override { return policy_from(actor_, static_cast<int>(A_), "clip"); }
  void save(Archive& ar) override;
  void load(const Archive& ar) override;
  void update();  // one gradient step (public for the benchmark)

 private:
  std::vector<nn::TensorView<float>> checkpoint_tensors();  // what save() and load() walk
  Td3Config c_;
  nn::Index D_, A_;
  nn::Mlp actor_, actor_target_;
  nn::QCritic q1_, q2_, q1_target_, q2_target_;
  nn::Adam actor_opt_, critic_opt_;
  ReplayBuffer replay_;
  std::optional<NStepWindows> nstep_;  // n_step > 1 only
  nn::Rng rng_;  // exploration, minibatches, target noise
  std::int64_t steps_ = 0, updates_ = 0;
  double last_actor_loss_;
  ReplayBatch batch_;
  nn::Matrix obs_n_, next_n_, next_a_, x_;
  nn::RowVector y_;
};

}  // namespace docksim::agents
