// docksim agents — SAC: soft actor-critic with twin critics and a learned temperature α.
//
//   act:     a = tanh(μ(s) + σ(s) ε), ε ~ N(0, I)               (uniform random for learning_starts steps)
//   each update, on a minibatch (the order of SB3's SAC.train()):
//   1. ã = π(s) reparameterised with fresh ε; α = exp(log α) (the value before this update)
//   2. temperature  L(log α) = -mean log α · (log π(ã|s) + H̄),   H̄ = -dim A         (auto entropy)
//   3. target       a' ~ π(·|s'),  y = r + γ (1 - terminated) (min(Q1', Q2')(s', a') - α log π(a'|s'))
//                   (n_step > 1: r the discounted sum of up to n rewards, γ^m, s' m steps on: n_step.h)
//   4. critics      L = ½ mean (Q1(s, a) - y)² + ½ mean (Q2(s, a) - y)²
//   5. actor        L = mean (α log π(ã|s) - min(Q1, Q2)(s, ã)), the same ε as in 1, updated critics
//   6. targets      θ' ← τ θ + (1 - τ) θ'  every target_update_interval updates
// update() computes 3 before 1-2 (the same values: 3 uses α before its step and no policy
// gradient), so the actor step 5 reuses 1's forward pass on s instead of running it again.
// The deterministic policy (evaluation, policy files) is a = tanh(μ(s)).
#include "docksim/agents/sac.h"

#include <algorithm>
#include <cmath>

#include "docksim/agents/nn/init.h"
#include "docksim/agents/nn/losses.h"
#include "docksim/agents/nn/polyak.h"

namespace docksim::agents {

std::string sac_config_problem(const SacConfig& c, bool runs) {
  if (std::string p = activation_problem("sac.activation", c.activation); !p.empty()) return p;
  return runs ? replay_batch_problem("sac", c.batch_size, c.buffer_size) : "";
}

ConfigFields sac_fields(SacConfig& c, const std::string& p) {
  return {
      {p + "hidden_sizes", &c.hidden_sizes, "hidden layers of the policy and both critics (paper)", between(1, 65536)},
      {p + "activation", &c.activation, "hidden activation: relu or tanh (paper: relu)"},
      {p + "learning_rate", &c.learning_rate, "Adam step size: policy, critics, temperature (SB3)", between(0, 1, true)},
      {p + "buffer_size", &c.buffer_size, "replay capacity in transitions (SB3)", between(1, 1e8)},
      {p + "batch_size", &c.batch_size, "minibatch size (SB3)", between(1, 1e6)},
      {p + "learning_starts", &c.learning_starts, "steps of uniform random actions before learning", at_least(0)},
      {p + "tau", &c.tau, "Polyak factor of the target critics (SB3)", between(0, 1, true)},
      {p + "gamma", &c.gamma, "discount factor (SB3)", between(0, 1, true)},
      {p + "train_freq", &c.train_freq, "environment steps between updates (SB3)", between(1, 1e6)},
      {p + "gradient_steps", &c.gradient_steps, "gradient steps per update (SB3)", between(1, 1e6)},
      {p + "target_update_interval", &c.target_update_interval, "updates between target updates (SB3)", between(1, 1e6)},
      {p + "auto_entropy", &c.auto_entropy, "learn the temperature alpha (SB3 ent_coef auto)"},
      {p + "ent_coef", &c.ent_coef, "initial alpha if learned (SB3: 1.0), else the fixed alpha", positive()},
      {p + "target_entropy_per_action", &c.target_entropy_per_action, "target entropy / dim A (SB3: -1)"},
      {p + "normalize_obs", &c.normalize_obs, "running mean/std observation normalisation"},
      {p + "n_step", &c.n_step, "rewards summed into each TD target, then gamma^n bootstrap (1: one-step)", between(1, 1000)},
      {p + "reward_scale", &c.reward_scale, "rewards are multiplied by this in the TD target", positive()},
  };
}

SacAgent::SacAgent(const SacConfig& c, nn::Index D, nn::Index A, std::uint64_t seed)
    : c_(c), D_(D), A_(A), target_entropy_(c.target_entropy_per_action * static_cast<double>(A)),
      policy_([&] {
        auto def = nn::TanhGaussianPolicy::trunk_def(D, to_sizes(c.hidden_sizes), A);
        def.hidden_activation = hidden_activation(c.activation);
        return def;
      }()),
      q1_(D, A, to_sizes(c.hidden_sizes), hidden_activation(c.activation)), q2_(q1_), q1_target_(q1_), q2_target_(q1_),
      log_alpha_(nn::Vector::Constant(1, static_cast<float>(std::log(c.ent_coef)))),
      log_alpha_grad_(nn::Vector::Zero(1)),
      actor_opt_({c.learning_rate}, {policy_.param_block()}),
      critic_opt_({c.learning_rate}, {q1_.param_block(), q2_.param_block()}),
      alpha_opt_({c.learning_rate}, {{log_alpha_.data(), log_alpha_grad_.data(), 1}}),
      replay_(c.buffer_size, D, A, c.n_step > 1), rng_(seed) {
  norm_ = ObsNormalizer(static_cast<std::size_t>(D), c.normalize_obs);
  if (c.n_step > 1) nstep_.emplace(static_cast<int>(c.n_step), c.gamma, D, A);
  // ---- initialisation: torch.nn.Linear's default (kept by SB3), targets = copies ----------
  nn::init_pytorch_default(policy_.trunk(), rng_);
  nn::init_pytorch_default(q1_.net(), rng_);
  nn::init_pytorch_default(q2_.net(), rng_);
  q1_target_ = q1_;
  q2_target_ = q2_;
}

void SacAgent::act(const nn::Matrix& obs, nn::Matrix& actions) {
  if (steps_ < c_.learning_starts) {  // warm-up: uniform random actions
    actions.resize(A_, obs.cols());
    nn::fill_uniform<float>(actions, rng_, -1.0, 1.0);
    return;
  }
  norm_.normalize(obs, x_);
  policy_.forward_sample(x_, rng_);
  actions = policy_.action();
}

void SacAgent::observe(const StepBatch& s) {
  steps_ += nstep_ ? nstep_->add(s, c_.reward_scale, replay_) : replay_.add(s, c_.reward_scale);
  // (with n-step returns the first transitions wait in their windows: nothing to sample yet)
  if (steps_ >= c_.learning_starts && steps_ % c_.train_freq == 0 && replay_.size() > 0)
    for (std::int64_t g = 0; g < c_.gradient_steps; ++g) update();
}

void SacAgent::update() {
  const nn::SplitScope split(halves());  // the large products in two halves on the pool (nn/split.h)
  replay_.sample(c_.batch_size, rng_, batch_);
  norm_.normalize(batch_.obs, obs_n_);
  norm_.normalize(batch_.next_obs, next_n_);
  const nn::Index B = c_.batch_size;

  // The noise of the current policy on s is drawn first, then the target's on s' (the order
  // of the random draws of steps 1 and 3). The target is computed before the policy's pass on s,
  // so that pass is still the policy's last when the actor step (5) uses it: it runs once.
  eps_.resize(A_, B);
  nn::fill_standard_normal<float>(eps_, rng_);
  const double alpha = std::exp(static_cast<double>(log_alpha_(0)));  // α before this update's step

  // ---- 3. soft TD target from the target critics ------------------------------------------
  policy_.forward_sample(next_n_, rng_);
  next_a_ = policy_.action();
  next_logp_ = policy_.log_prob();
  // (the twin critics side by side on two threads: they share nothing)
  both([&] { q1_target_.forward(next_n_, next_a_); }, [&] { q2_target_.forward(next_n_, next_a_); });
  const auto q1_next = q1_target_.q(), q2_next = q2_target_.q();
  y_.resize(B);
  for (nn::Index j = 0; j < B; ++j) {
    const double soft_q = std::min(q1_next(j), q2_next(j)) - alpha * next_logp_(j);
    const double discount = nstep_ ? static_cast<double>(batch_.discounts(j)) : c_.gamma;  // γ^m, or γ
    y_(j) = static_cast<float>(batch_.rewards(j) + discount * (1.0 - batch_.dones(j)) * soft_q);
  }

  // ---- 1-2. current policy on s; the temperature step (α moves after the target used it) ----
  policy_.forward(obs_n_, eps_);
  double alpha_loss = 0.0;
  const double entropy = -policy_.log_prob().cast<double>().mean();
  if (c_.auto_entropy) {
    double dlog_alpha = 0.0;
    alpha_loss = nn::sac_temperature_loss<float>(log_alpha_(0), policy_.log_prob(), target_entropy_, dlog_alpha);
    log_alpha_grad_(0) = static_cast<float>(dlog_alpha);
    alpha_opt_.step();
  }

  // ---- 4. critics (SB3: 0.5 × the sum of the two MSEs) ------------------------------------
  double loss1 = 0, loss2 = 0;
  both([&] { loss1 = nn::critic_loss<float>(q1_, obs_n_, batch_.actions, y_, 0.5); },
       [&] { loss2 = nn::critic_loss<float>(q2_, obs_n_, batch_.actions, y_, 0.5); });
  const double critic_loss = loss1 + loss2;
  const double q_mean = q1_.q().cast<double>().mean();
  critic_opt_.step();

  // ---- 5. actor through the updated critics: step 1's pass on s (same noise, same policy) ---
  const double actor_loss = nn::sac_actor_loss_after_forward<float>(policy_, q1_, q2_, obs_n_, alpha);
  actor_opt_.step();

  // ---- 6. target critics ------------------------------------------------------------------
  if (++updates_ % c_.target_update_interval == 0) {
    nn::polyak_update(q1_.net(), q1_target_.net(), c_.tau);
    nn::polyak_update(q2_.net(), q2_target_.net(), c_.tau);
  }
  record_losses({critic_loss, actor_loss, alpha, alpha_loss, entropy, q_mean});
}

// ---- checkpoints ----------------------------------------------------------------------------
// Every tensor of the agent's state, named, in file order: the one list save and load walk.
std::vector<nn::TensorView<float>> SacAgent::checkpoint_tensors() {
  auto all = nn::joined<float>({policy_.tensors("sac.policy."), q1_.tensors("sac.q1."), q2_.tensors("sac.q2."),
                      q1_target_.tensors("sac.q1_target."), q2_target_.tensors("sac.q2_target."),
                      actor_opt_.state_tensors("sac.actor_opt."), critic_opt_.state_tensors("sac.critic_opt."),
                      alpha_opt_.state_tensors("sac.alpha_opt.")});
  all.push_back({"sac.log_alpha", 1, 1, log_alpha_.data()});
  return all;
}

void SacAgent::save(Archive& ar) {
  ar.put_tensors(checkpoint_tensors());
  replay_.save(ar, "sac.replay.");
  if (nstep_) nstep_->save(ar, "sac.nstep.");
  save_common(ar);
  ar.meta["sac"] = {{"rng", rng_state(rng_)}, {"steps", steps_}, {"updates", updates_},
                    {"actor_opt_t", actor_opt_.step_count()}, {"critic_opt_t", critic_opt_.step_count()},
                    {"alpha_opt_t", alpha_opt_.step_count()}};
}

void SacAgent::load(const Archive& ar) {
  ar.get_tensors(checkpoint_tensors());
  replay_.load(ar, "sac.replay.");
  if (nstep_) nstep_->load(ar, "sac.nstep.");
  load_common(ar);
  const auto& m = ar.meta.at("sac");
  set_rng_state(rng_, m.at("rng").get<std::string>(), ar.file());
  steps_ = m.at("steps").get<std::int64_t>();
  updates_ = m.at("updates").get<std::int64_t>();
  actor_opt_.set_step_count(m.at("actor_opt_t").get<std::int64_t>());
  critic_opt_.set_step_count(m.at("critic_opt_t").get<std::int64_t>());
  alpha_opt_.set_step_count(m.at("alpha_opt_t").get<std::int64_t>());
}

}  // namespace docksim::agents
