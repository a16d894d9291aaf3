// docksim agents — SAC (Haarnoja et al. 2018, "Soft Actor-Critic Algorithms and
// Applications"), with automatic entropy tuning, as SB3 / CleanRL sac_continuous_action.py.
// See sac.cpp.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "docksim/agents/agent.h"
#include "docksim/agents/config.h"
#include "docksim/agents/nn/adam.h"
#include "docksim/agents/nn/critic.h"
#include "docksim/agents/nn/tanh_gaussian_policy.h"
#include "docksim/agents/n_step.h"
#include "docksim/agents/replay_buffer.h"

namespace docksim::agents {

struct SacConfig {
  static constexpr const char* kAlgorithm = "sac";  // its name in the registry (algorithms.h)
  std::vector<std::int64_t> hidden_sizes = {400, 300, 200, 100};  // paper: policy and both critics
  std::string activation = "relu";     // paper; actions are tanh-squashed (SB3)
  double learning_rate = 3e-4;         // SB3 (policy, critics and temperature)
  std::int64_t buffer_size = 1000000;  // SB3
  std::int64_t batch_size = 256;       // SB3
  std::int64_t learning_starts = 1000; // uniform random steps first: docksim (SB3 100), as TD3
  double tau = 0.005;                  // SB3
  double gamma = 0.99;                 // SB3
  std::int64_t train_freq = 1;         // SB3
  std::int64_t gradient_steps = 1;     // SB3
  std::int64_t target_update_interval = 1;  // SB3
  bool auto_entropy = true;            // learn α (SB3 ent_coef "auto")
  double ent_coef = 1.0;               // initial α when learned (SB3 "auto" starts at 1.0), else fixed α
  double target_entropy_per_action = -1.0;  // target entropy = this × dim A (SB3 "auto": -dim A)
  bool normalize_obs = true;           // running mean/std (SB3 VecNormalize): docksim, as TD3
  std::int64_t n_step = 1;             // rewards summed into each TD target (n_step.h); 1: one-step (SB3)
  double reward_scale = 1.0;           // rewards × this in the soft TD target (SB3: 1). It sets the
                                       // balance with the entropy bonus: keep rewards >> α·dim A
};
ConfigFields sac_fields(SacConfig& c, const std::string& prefix = "sac.");
// Problems across its keys ("" if none); `runs`: sac is the algorithm that trains (algorithms.h).
std::string sac_config_problem(const SacConfig& c, bool runs);

class SacAgent final : public Agent {
 public:
  SacAgent(const SacConfig& config, nn::Index obs_size, nn::Index action_size, std::uint64_t seed);
  std::string algorithm() const override { return "sac"; }
  void act(const nn::Matrix& obs, nn::Matrix& actions) override;
  void observe(const StepBatch& step) override;
  std::vector<std::string> loss_names() const override {
    return {"critic_loss", "actor_loss", "alpha", "alpha_loss", "entropy", "q_mean"};
  }
  PolicyFile export_policy() override { return policy_from(policy_.trunk(), static_cast<int>(A_), "tanh"); }
  void save(Archive& ar) override;
  void load(const Archive& ar) override;
  void update();

 private:
  std::vector<nn::TensorView<float>> checkpoint_tensors();  // what save() and load() walk
  SacConfig c_;
  nn::Index D_, A_;
  double target_entropy_;
  nn::TanhGaussianPolicy policy_;
  nn::QCritic q1_, q2_, q1_target_, q2_target_;
  nn::Vector log_alpha_, log_alpha_grad_;  // [1]
  nn::Adam actor_opt_, critic_opt_, alpha_opt_;
  ReplayBuffer replay_;
  std::optional<NStepWindows> nstep_;  // n_step > 1 only
  nn::Rng rng_;  // exploration, minibatches, reparameterisation noise
  std::int64_t steps_ = 0, updates_ = 0;
  ReplayBatch batch_;
  nn::Matrix obs_n_, next_n_, eps_, next_a_, x_;
  nn::RowVector next_logp_, y_;
};

}  // namespace docksim::agents
