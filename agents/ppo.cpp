// docksim agents — PPO: proximal policy optimisation, clipped surrogate, GAE.
//
//   rollout: n_steps × num_envs steps of a ~ N(μ(s), σ²) (σ state-independent); the env gets
//            clip(a, -1, 1), the buffer keeps a, log π_old(a|s), V_old(s) and the (scaled)
//            reward. A time-limit truncation bootstraps: r += γ V(s_final) (SB3).
//   GAE:     A_t = Σ_k (γλ)^k δ_{t+k},  δ_t = r_t + γ V(s_{t+1}) (1 - done_t) - V(s_t);  R = A + V
//   update:  n_epochs passes over shuffled minibatches; per minibatch, advantages normalised,
//            L = -mean min(ρ A, clip(ρ, 1 ± ε) A) - c_ent H + c_vf mean (V(s) - R)²,  ρ = π/π_old
//            one global gradient-norm clip over both networks, one Adam step.
// The deterministic policy (evaluation, policy files) is clip(μ(s), -1, 1).
#include "ppo.h"

#include <algorithm>
#include <cmath>

#include "nn/grad_clip.h"
#include "nn/init.h"
#include "nn/losses.h"

namespace docksim::agents {

ConfigFields ppo_fields(PpoConfig& c, const std::string& p) {
  return {
      {p + "hidden_sizes", &c.hidden_sizes, "hidden layers of the policy mean and value networks (paper)"},
      {p + "activation", &c.activation, "hidden activation: relu or tanh (paper: relu; SB3: tanh)"},
      {p + "learning_rate", &c.learning_rate, "Adam step size (SB3)"},
      {p + "n_steps", &c.n_steps, "steps per environment per rollout (SB3)"},
      {p + "num_envs", &c.num_envs, "environments stepped together"},
      {p + "batch_size", &c.batch_size, "minibatch size (SB3)"},
      {p + "n_epochs", &c.n_epochs, "passes over each rollout (SB3)"},
      {p + "gamma", &c.gamma, "discount factor (SB3)"},
      {p + "gae_lambda", &c.gae_lambda, "GAE lambda (SB3)"},
      {p + "clip_range", &c.clip_range, "surrogate clip epsilon (SB3)"},
      {p + "clip_range_vf", &c.clip_range_vf, "value clipping range, 0 = off (SB3)"},
      {p + "ent_coef", &c.ent_coef, "entropy bonus coefficient (SB3)"},
      {p + "vf_coef", &c.vf_coef, "value-loss coefficient (SB3)"},
      {p + "max_grad_norm", &c.max_grad_norm, "global gradient-norm clip (SB3)"},
      {p + "normalize_advantage", &c.normalize_advantage, "normalise advantages per minibatch (SB3)"},
      {p + "target_kl", &c.target_kl, "early stop when approx KL > 1.5 x this, 0 = off (SB3)"},
      {p + "log_std_init", &c.log_std_init, "initial log std of the Gaussian (SB3)"},
      {p + "normalize_obs", &c.normalize_obs, "running mean/std observations (CleanRL)"},
      {p + "normalize_reward", &c.normalize_reward, "scale rewards by the return std (CleanRL)"},
  };
}

PpoAgent::PpoAgent(const PpoConfig& c, nn::Index D, nn::Index A, std::uint64_t seed)
    : c_(c), D_(D), A_(A),
      policy_({D, to_sizes(c.hidden_sizes), A, hidden_activation(c.activation), nn::Activation::kIdentity},
              c.log_std_init),
      value_({D, to_sizes(c.hidden_sizes), 1, hidden_activation(c.activation), nn::Activation::kIdentity}),
      blocks_([&] {
        auto b = policy_.param_blocks();
        b.push_back(value_.param_block());
        return b;
      }()),
      opt_({c.learning_rate}, blocks_), rollout_(c.n_steps, c.num_envs, D, A),
      reward_scaler_(static_cast<std::size_t>(c.num_envs), c.normalize_reward, c.gamma), rng_(seed) {
  norm_ = ObsNormalizer(static_cast<std::size_t>(D), c.normalize_obs);
  // ---- initialisation: orthogonal, gains √2 hidden, 0.01 policy output, 1 value (SB3) ----
  nn::init_orthogonal(policy_.mean_net(), rng_, nn::kGainReLU, nn::kGainPolicyOutput);
  nn::init_orthogonal(value_, rng_, nn::kGainReLU, nn::kGainValueOutput);
}

void PpoAgent::act(const nn::Matrix& obs, nn::Matrix& actions) {
  norm_.normalize(obs, x_);
  policy_.forward(x_);
  actions_.resize(A_, obs.cols());
  policy_.sample(rng_, actions_);
  logp_ = policy_.log_prob(actions_);
  values_ = value_.forward(x_);
  actions = actions_;  // unclipped: the environment clips, the buffer keeps the sample
}

void PpoAgent::observe(const StepBatch& s) {
  // ---- rewards: scaled, and bootstrapped through a time limit (easy to miss) --------------
  std::vector<double> r = s.rewards;
  std::vector<std::uint8_t> done(r.size());
  for (std::size_t i = 0; i < r.size(); ++i) done[i] = s.terminated[i] || s.truncated[i];
  reward_scaler_.scale(r, done);
  for (nn::Index i = 0; i < s.obs.cols(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (!s.truncated[k] || s.terminated[k]) continue;
    norm_.normalize(s.final_obs.col(i), xf_);
    r[k] += c_.gamma * static_cast<double>(value_.forward(xf_)(0, 0));
  }
  rollout_.add(x_, actions_, logp_, values_, r, done);
  if (!rollout_.full()) return;

  // ---- rollout complete: GAE from V of the next observations, then learn ------------------
  norm_.normalize(s.next_obs, xf_);
  const nn::RowVector last_values = value_.forward(xf_);
  rollout_.compute_gae(last_values, c_.gamma, c_.gae_lambda);
  update();
  rollout_.clear();
}

void PpoAgent::update() {
  const std::int64_t n = rollout_.size();
  double pl = 0, vl = 0, ent = 0, kl = 0, cf = 0;
  std::int64_t batches = 0;
  bool stop = false;
  for (std::int64_t epoch = 0; epoch < c_.n_epochs && !stop; ++epoch) {
    const std::vector<std::int64_t> perm = rollout_.permutation(rng_);
    double epoch_kl = 0;
    std::int64_t epoch_batches = 0;
    for (std::int64_t start = 0; start < n; start += c_.batch_size) {
      // ---- gather the minibatch ---------------------------------------------------------
      const nn::Index B = std::min<std::int64_t>(c_.batch_size, n - start);
      mb_obs_.resize(D_, B); mb_act_.resize(A_, B);
      mb_logp_.resize(B); mb_adv_.resize(B); mb_ret_.resize(B); mb_val_.resize(B);
      for (nn::Index j = 0; j < B; ++j) {
        const auto k = perm[static_cast<std::size_t>(start + j)];
        mb_obs_.col(j) = rollout_.obs.col(k);
        mb_act_.col(j) = rollout_.actions.col(k);
        mb_logp_(j) = rollout_.logp(k);
        mb_adv_(j) = rollout_.advantages(k);
        mb_ret_(j) = rollout_.returns(k);
        mb_val_(j) = rollout_.values(k);
      }
      if (c_.normalize_advantage && B > 1) {  // torch's unbiased std, + 1e-8 (SB3)
        const double mean = mb_adv_.cast<double>().mean();
        const double var = (mb_adv_.cast<double>().array() - mean).square().sum() / static_cast<double>(B - 1);
        mb_adv_ = ((mb_adv_.cast<double>().array() - mean) / (std::sqrt(var) + 1e-8)).cast<float>().matrix();
      }
      // ---- losses: clipped surrogate - entropy bonus, weighted value loss ---------------
      const nn::PpoPolicyLoss p = nn::ppo_policy_loss<float>(policy_, mb_obs_, mb_act_, mb_logp_, mb_adv_,
                                                              c_.clip_range, c_.ent_coef);
      const double v = nn::value_net_loss<float>(value_, mb_obs_, mb_ret_, mb_val_, c_.clip_range_vf, c_.vf_coef);
      nn::clip_grad_norm(blocks_, c_.max_grad_norm);
      opt_.step();
      pl += p.surrogate; vl += v / c_.vf_coef; ent += p.entropy; kl += p.stats.approx_kl; cf += p.stats.clip_fraction;
      epoch_kl += p.stats.approx_kl;
      ++batches;
      ++epoch_batches;
    }
    if (c_.target_kl > 0 && epoch_kl / epoch_batches > 1.5 * c_.target_kl) stop = true;
  }
  // ---- diagnostics: explained variance of V_old for the GAE returns (SB3) ------------------
  const auto ret = rollout_.returns.cast<double>().array();
  const auto val = rollout_.values.cast<double>().array();
  const double var_ret = (ret - ret.mean()).square().mean();
  const double var_res = ((ret - val) - (ret - val).mean()).square().mean();
  const double ev = var_ret > 0 ? 1.0 - var_res / var_ret : std::nan("");
  const double nb = static_cast<double>(batches);
  record_losses({pl / nb, vl / nb, ent / nb, kl / nb, cf / nb, ev, policy_.log_std().cast<double>().array().exp().mean()});
}

// ---- checkpoints ----------------------------------------------------------------------------
void PpoAgent::save(Archive& ar) {
  ar.put_tensors(policy_.tensors("ppo.policy."));
  ar.put_tensors(value_.tensors("ppo.value."));
  ar.put_tensors(opt_.state_tensors("ppo.opt."));
  rollout_.save(ar, "ppo.rollout.");
  ar.put_f64("ppo.reward_returns", reward_scaler_.returns());
  ar.put_f64("ppo.reward_mean", reward_scaler_.stats().mean);
  ar.put_f64("ppo.reward_var", reward_scaler_.stats().var);
  save_common(ar);
  ar.meta["ppo"] = {{"rng", rng_state(rng_)}, {"opt_t", opt_.step_count()},
                    {"reward_count", reward_scaler_.stats().count}};
}

void PpoAgent::load(const Archive& ar) {
  ar.get_tensors(policy_.tensors("ppo.policy."));
  ar.get_tensors(value_.tensors("ppo.value."));
  ar.get_tensors(opt_.state_tensors("ppo.opt."));
  rollout_.load(ar, "ppo.rollout.");
  const auto N = static_cast<std::size_t>(c_.num_envs);
  reward_scaler_.returns() = ar.get_f64("ppo.reward_returns", N);
  reward_scaler_.stats().mean = ar.get_f64("ppo.reward_mean", 1);
  reward_scaler_.stats().var = ar.get_f64("ppo.reward_var", 1);
  load_common(ar);
  const auto& m = ar.meta.at("ppo");
  set_rng_state(rng_, m.at("rng").get<std::string>(), ar.file());
  opt_.set_step_count(m.at("opt_t").get<std::int64_t>());
  reward_scaler_.stats().count = m.at("reward_count").get<double>();
}

}  // namespace docksim::agents
