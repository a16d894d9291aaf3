// docksim agents — PPO (Schulman et al. 2017, "Proximal Policy Optimization Algorithms") with
// GAE, the clipped surrogate, a value loss, an entropy bonus, minibatch epochs and global
// gradient clipping, over one or several environments, as SB3 / CleanRL
// ppo_continuous_action.py. See ppo.cpp.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "docksim/agents/agent.h"
#include "docksim/agents/config.h"
#include "docksim/agents/nn/adam.h"
#include "docksim/agents/nn/gaussian_policy.h"
#include "docksim/agents/rollout_buffer.h"

namespace docksim::agents {

struct PpoConfig {
  static constexpr const char* kAlgorithm = "ppo";  // its name in the registry (algorithms.h)
  std::vector<std::int64_t> hidden_sizes = {400, 300, 200, 100};  // paper: policy mean and value nets
  std::string activation = "relu";     // paper (SB3's default is tanh)
  double learning_rate = 3e-4;         // SB3, CleanRL
  std::int64_t n_steps = 2048;         // steps per env per rollout (SB3, CleanRL)
  std::int64_t num_envs = 1;           // environments stepped together (SB3 with one env)
  std::int64_t batch_size = 64;        // minibatch size (SB3)
  std::int64_t n_epochs = 10;          // passes over each rollout (SB3, CleanRL)
  double gamma = 0.99;                 // SB3, CleanRL
  double gae_lambda = 0.95;            // SB3, CleanRL
  double clip_range = 0.2;             // surrogate clip ε (SB3, CleanRL)
  double clip_range_vf = 0.0;          // value clipping (0: off, SB3; CleanRL 0.2)
  double ent_coef = 0.0;               // entropy bonus (SB3, CleanRL)
  double vf_coef = 0.5;                // value-loss weight (SB3, CleanRL)
  double max_grad_norm = 0.5;          // global gradient-norm clip (SB3, CleanRL)
  bool normalize_advantage = true;     // per minibatch (SB3, CleanRL)
  double target_kl = 0.0;              // stop the epochs when approx. KL > 1.5 × this (0: off, SB3)
  double log_std_init = 0.0;           // initial log σ (SB3)
  bool normalize_obs = true;           // running mean/std (CleanRL's NormalizeObservation)
  bool normalize_reward = true;        // return-std scaling (CleanRL's NormalizeReward)
};
ConfigFields ppo_fields(PpoConfig& c, const std::string& prefix = "ppo.");
// Problems across its keys ("" if none); `runs`: ppo is the algorithm that trains (algorithms.h).
std::string ppo_config_problem(const PpoConfig& c, bool runs);
// Data parallel: c becomes one of `ranks` ranks' share (n_steps and batch_size divided); the
// problem if they do not divide, else "".
std::string ppo_split_for_ranks(PpoConfig& c, int ranks);

class PpoAgent final : public Agent {
 public:
  PpoAgent(const PpoConfig& config, nn::Index obs_size, nn::Index action_size, std::uint64_t seed);
  std::string algorithm() const override { return "ppo"; }
  int num_envs() const override { return static_cast<int>(c_.num_envs); }
  void act(const nn::Matrix& obs, nn::Matrix& actions) override;
  void observe(const StepBatch& step) override;
  std::vector<std::string> loss_names() const override {
    return {"policy_loss", "value_loss", "entropy", "approx_kl", "clip_fraction", "explained_variance", "std"};
  }
  PolicyFile export_policy() override { return policy_from(policy_.mean_net(), static_cast<int>(A_), "clip"); }
  void save(Archive& ar) override;
  void load(const Archive& ar) override;
  // Data parallel (data_parallel.h), as Spinning Up's PPO: rank 0's parameters on every rank
  // now; each minibatch's gradient averaged over the ranks (allreduce), its advantages
  // normalised with the statistics of all ranks' minibatches together; the KL early stop and
  // the logged losses on the ranks' means; after each update the parameters are checked to be
  // identical on every rank. The observation and return statistics are merged over the ranks
  // at the end of every rollout (during a rollout they stay as they were: no communication
  // per step). Each rank gets n_steps / ranks and batch_size / ranks in its config
  // (trainer.cpp): the rollouts and minibatches of all ranks together have the configured sizes.
  void set_data_parallel(DataParallel* dp) override;
  void sync_statistics() override;
  void update();

 private:
  std::vector<nn::TensorView<float>> checkpoint_tensors();  // what save() and load() walk
  void advantage_stats_across_ranks(const std::vector<std::int64_t>& perm);
  void average_gradients();
  void check_parameters_identical();
  DataParallel* dp_ = nullptr;
  std::vector<float> grad_buf_;
  std::vector<double> mb_mean_, mb_std_;  // this epoch's minibatch advantage statistics (data parallel)
  std::int64_t updates_ = 0;
  PpoConfig c_;
  nn::Index D_, A_;
  nn::DiagGaussianPolicy policy_;
  nn::Mlp value_;
  std::vector<nn::ParamBlock<float>> blocks_;  // policy mean, log σ, value: one optimiser, one clip
  nn::Adam opt_;
  RolloutBuffer rollout_;
  RewardScaler reward_scaler_;
  nn::Rng rng_;  // action sampling, minibatch permutations
  // What act() computed for the pending step.
  nn::Matrix x_, actions_;
  nn::RowVector logp_, values_;
  // Minibatch scratch.
  nn::Matrix mb_obs_, mb_act_, xf_;
  nn::RowVector mb_logp_, mb_adv_, mb_ret_, mb_val_;
};

}  // namespace docksim::agents
