// docksim agents — TD3: twin delayed deep deterministic policy gradient.
//
//   act:     a = clip(π(s) + N(0, σ_explore), -1, 1)        (uniform random for learning_starts steps)
//   target:  ã = clip(π'(s') + clip(N(0, σ_target), -c, c), -1, 1)            target policy smoothing
//            y = r + γ (1 - terminated) min(Q1'(s', ã), Q2'(s', ã))            clipped double Q
//            (n_step > 1: r the discounted sum of up to n rewards, γ^m, s' m steps on: n_step.h)
//   critics: L = mean (Q1(s, a) - y)² + mean (Q2(s, a) - y)²
//   every policy_delay critic updates:                                          delayed updates
//            actor  L = -mean Q1(s, π(s));   θ' ← τ θ + (1 - τ) θ' for π', Q1', Q2'
// The same order of operations as SB3's TD3.train() and CleanRL's td3_continuous_action.py.
#include "docksim/agents/td3.h"

#include <algorithm>
#include <limits>

#include "docksim/agents/nn/init.h"
#include "docksim/agents/nn/losses.h"
#include "docksim/agents/nn/polyak.h"

namespace docksim::agents {

std::string td3_config_problem(const Td3Config& c, bool runs) {
  if (std::string p = activation_problem("td3.activation", c.activation); !p.empty()) return p;
  return runs ? replay_batch_problem("td3", c.batch_size, c.buffer_size) : "";
}

ConfigFields td3_fields(Td3Config& c, const std::string& p) {
  return {
      {p + "hidden_sizes", &c.hidden_sizes, "hidden layers of the actor and both critics (paper)", between(1, 65536)},
      {p + "activation", &c.activation, "hidden activation: relu or tanh (paper: relu)"},
      {p + "learning_rate", &c.learning_rate, "Adam step size, actor and critics (SB3, Spinning Up)", between(0, 1, true)},
      {p + "buffer_size", &c.buffer_size, "replay capacity in transitions (SB3, Spinning Up)", between(1, 1e8)},
      {p + "batch_size", &c.batch_size, "minibatch size (Spinning Up, SB2; SB3 256)", between(1, 1e6)},
      {p + "learning_starts", &c.learning_starts, "steps of uniform random actions before learning", at_least(0)},
      {p + "tau", &c.tau, "Polyak factor of the target networks (SB3)", between(0, 1, true)},
      {p + "gamma", &c.gamma, "discount factor (SB3)", between(0, 1, true)},
      {p + "exploration_noise", &c.exploration_noise, "std of the Gaussian action noise (paper)", at_least(0)},
      {p + "target_noise", &c.target_noise, "std of the target policy smoothing noise (SB3)", at_least(0)},
      {p + "target_noise_clip", &c.target_noise_clip, "target noise clipped to +-this (SB3)", at_least(0)},
      {p + "policy_delay", &c.policy_delay, "critic updates per actor and target update (SB3)", between(1, 1e6)},
      {p + "train_freq", &c.train_freq, "environment steps between updates (SB3)", between(1, 1e6)},
      {p + "gradient_steps", &c.gradient_steps, "gradient steps per update (SB3)", between(1, 1e6)},
      {p + "normalize_obs", &c.normalize_obs, "running mean/std observation normalisation"},
      {p + "n_step", &c.n_step, "rewards summed into each TD target, then gamma^n bootstrap (1: one-step)", between(1, 1000)},
      {p + "reward_scale", &c.reward_scale, "rewards are multiplied by this in the TD target", positive()},
  };
}

Td3Agent::Td3Agent(const Td3Config& c, nn::Index D, nn::Index A, std::uint64_t seed)
    : c_(c), D_(D), A_(A),
      actor_({D, to_sizes(c.hidden_sizes), A, hidden_activation(c.activation), nn::Activation::kTanh}),
      actor_target_(actor_.def()),
      q1_(D, A, to_sizes(c.hidden_sizes), hidden_activation(c.activation)), q2_(q1_), q1_target_(q1_), q2_target_(q1_),
      actor_opt_({c.learning_rate}, {actor_.param_block()}),
      critic_opt_({c.learning_rate}, {q1_.param_block(), q2_.param_block()}),
      replay_(c.buffer_size, D, A, c.n_step > 1), rng_(seed), last_actor_loss_(std::numeric_limits<double>::quiet_NaN()) {
  norm_ = ObsNormalizer(static_cast<std::size_t>(D), c.normalize_obs);
  if (c.n_step > 1) nstep_.emplace(static_cast<int>(c.n_step), c.gamma, D, A);
  // ---- initialisation: torch.nn.Linear's default (kept by SB3), targets = copies ----------
  nn::init_pytorch_default(actor_, rng_);
  nn::init_pytorch_default(q1_.net(), rng_);
  nn::init_pytorch_default(q2_.net(), rng_);
  actor_target_ = actor_;
  q1_target_ = q1_;
  q2_target_ = q2_;
}

void Td3Agent::act(const nn::Matrix& obs, nn::Matrix& actions) {
  actions.resize(A_, obs.cols());
  if (steps_ < c_.learning_starts) {  // warm-up: uniform random actions
    nn::fill_uniform<float>(actions, rng_, -1.0, 1.0);
    return;
  }
  norm_.normalize(obs, x_);
  actions = actor_.forward(x_);
  for (nn::Index j = 0; j < actions.cols(); ++j)
    for (nn::Index i = 0; i < A_; ++i)
      actions(i, j) = std::clamp(actions(i, j) + static_cast<float>(c_.exploration_noise * nn::standard_normal(rng_)),
                                 -1.0f, 1.0f);
}

void Td3Agent::observe(const StepBatch& s) {
  steps_ += nstep_ ? nstep_->add(s, c_.reward_scale, replay_) : replay_.add(s, c_.reward_scale);
  // (with n-step returns the first transitions wait in their windows: nothing to sample yet)
  if (steps_ >= c_.learning_starts && steps_ % c_.train_freq == 0 && replay_.size() > 0)
    for (std::int64_t g = 0; g < c_.gradient_steps; ++g) update();
}

void Td3Agent::update() {
  const nn::SplitScope split(halves());  // the large products in two halves on the pool (nn/split.h)
  // ---- a minibatch, normalised with the current statistics -------------------------------
  replay_.sample(c_.batch_size, rng_, batch_);
  norm_.normalize(batch_.obs, obs_n_);
  norm_.normalize(batch_.next_obs, next_n_);
  const nn::Index B = c_.batch_size;

  // ---- TD target with target policy smoothing and the smaller of the target critics -------
  next_a_ = actor_target_.forward(next_n_);
  for (nn::Index j = 0; j < B; ++j)
    for (nn::Index i = 0; i < A_; ++i) {
      const double noise = std::clamp(c_.target_noise * nn::standard_normal(rng_), -c_.target_noise_clip,
                                      c_.target_noise_clip);
      next_a_(i, j) = std::clamp(next_a_(i, j) + static_cast<float>(noise), -1.0f, 1.0f);
    }
  // (the twin critics side by side on two threads: they share nothing)
  both([&] { q1_target_.forward(next_n_, next_a_); }, [&] { q2_target_.forward(next_n_, next_a_); });
  const auto q1_next = q1_target_.q(), q2_next = q2_target_.q();
  y_.resize(B);
  for (nn::Index j = 0; j < B; ++j) {
    const float discount = nstep_ ? batch_.discounts(j) : static_cast<float>(c_.gamma);  // γ^m, or γ
    y_(j) = batch_.rewards(j) + discount * (1.0f - batch_.dones(j)) * std::min(q1_next(j), q2_next(j));
  }

  // ---- both critics regress onto y (one optimiser over both, as SB3) ---------------------
  double loss1 = 0, loss2 = 0;
  both([&] { loss1 = nn::critic_loss<float>(q1_, obs_n_, batch_.actions, y_); },
       [&] { loss2 = nn::critic_loss<float>(q2_, obs_n_, batch_.actions, y_); });
  const double critic_loss = loss1 + loss2;
  const double q_mean = q1_.q().cast<double>().mean();
  critic_opt_.step();

  // ---- delayed policy update and Polyak averaging of all three targets (easy to miss:
  //      the targets move only on these steps) ---------------------------------------------
  if (++updates_ % c_.policy_delay == 0) {
    last_actor_loss_ = nn::td3_actor_loss<float>(actor_, q1_, obs_n_);
    actor_opt_.step();
    nn::polyak_update(q1_.net(), q1_target_.net(), c_.tau);
    nn::polyak_update(q2_.net(), q2_target_.net(), c_.tau);
    nn::polyak_update(actor_, actor_target_, c_.tau);
  }
  record_losses({critic_loss, last_actor_loss_, q_mean});
}

// ---- checkpoints ----------------------------------------------------------------------------
// Every tensor of the agent's state, named, in file order: the one list save and load walk.
std::vector<nn::TensorView<float>> Td3Agent::checkpoint_tensors() {
  return nn::joined<float>({actor_.tensors("td3.actor."), actor_target_.tensors("td3.actor_target."), q1_.tensors("td3.q1."),
                      q2_.tensors("td3.q2."), q1_target_.tensors("td3.q1_target."), q2_target_.tensors("td3.q2_target."),
                      actor_opt_.state_tensors("td3.actor_opt."), critic_opt_.state_tensors("td3.critic_opt.")});
}

void Td3Agent::save(Archive& ar) {
  ar.put_tensors(checkpoint_tensors());
  replay_.save(ar, "td3.replay.");
  if (nstep_) nstep_->save(ar, "td3.nstep.");
  save_common(ar);
  ar.meta["td3"] = {{"rng", rng_state(rng_)}, {"steps", steps_}, {"updates", updates_},
                    {"actor_opt_t", actor_opt_.step_count()}, {"critic_opt_t", critic_opt_.step_count()},
                    {"last_actor_loss", last_actor_loss_}};
}

void Td3Agent::load(const Archive& ar) {
  ar.get_tensors(checkpoint_tensors());
  replay_.load(ar, "td3.replay.");
  if (nstep_) nstep_->load(ar, "td3.nstep.");
  load_common(ar);
  const auto& m = ar.meta.at("td3");
  set_rng_state(rng_, m.at("rng").get<std::string>(), ar.file());
  steps_ = m.at("steps").get<std::int64_t>();
  updates_ = m.at("updates").get<std::int64_t>();
  actor_opt_.set_step_count(m.at("actor_opt_t").get<std::int64_t>());
  critic_opt_.set_step_count(m.at("critic_opt_t").get<std::int64_t>());
  last_actor_loss_ = m.at("last_actor_loss").is_null() ? std::numeric_limits<double>::quiet_NaN()
                                                       : m.at("last_actor_loss").get<double>();
}

}  // namespace docksim::agents
