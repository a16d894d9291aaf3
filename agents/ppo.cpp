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
#include "docksim/agents/ppo.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "docksim/agents/nn/grad_clip.h"
#include "docksim/agents/nn/init.h"
#include "docksim/agents/nn/losses.h"

namespace docksim::agents {

std::string ppo_config_problem(const PpoConfig& c, bool runs) {
  if (std::string p = activation_problem("ppo.activation", c.activation); !p.empty()) return p;
  if (runs && c.batch_size > c.n_steps * c.num_envs)
    return fmt::format("ppo.batch_size: larger than a rollout (got {}, expected <= ppo.n_steps x ppo.num_envs = {})",
                       c.batch_size, c.n_steps * c.num_envs);
  return "";
}

std::string ppo_split_for_ranks(PpoConfig& c, int ranks) {
  if (c.n_steps % ranks != 0 || c.batch_size % ranks != 0)
    return fmt::format("ppo.n_steps ({}) and ppo.batch_size ({}) must be divisible by the number of MPI ranks ({}): "
                       "each rank collects n_steps / ranks steps per environment and takes batch_size / ranks samples "
                       "of each minibatch", c.n_steps, c.batch_size, ranks);
  c.n_steps /= ranks;
  c.batch_size /= ranks;
  return "";
}

ConfigFields ppo_fields(PpoConfig& c, const std::string& p) {
  return {
      {p + "hidden_sizes", &c.hidden_sizes, "hidden layers of the policy mean and value networks (paper)", between(1, 65536)},
      {p + "activation", &c.activation, "hidden activation: relu or tanh (paper: relu; SB3: tanh)"},
      {p + "learning_rate", &c.learning_rate, "Adam step size (SB3)", between(0, 1, true)},
      {p + "n_steps", &c.n_steps, "steps per environment per rollout (SB3)", between(1, 1e7)},
      {p + "num_envs", &c.num_envs, "environments stepped together", between(1, 1024)},
      {p + "batch_size", &c.batch_size, "minibatch size (SB3)", between(1, 1e6)},
      {p + "n_epochs", &c.n_epochs, "passes over each rollout (SB3)", between(1, 1e4)},
      {p + "gamma", &c.gamma, "discount factor (SB3)", between(0, 1, true)},
      {p + "gae_lambda", &c.gae_lambda, "GAE lambda (SB3)", between(0, 1)},
      {p + "clip_range", &c.clip_range, "surrogate clip epsilon (SB3)", positive()},
      {p + "clip_range_vf", &c.clip_range_vf, "value clipping range, 0 = off (SB3)", at_least(0)},
      {p + "ent_coef", &c.ent_coef, "entropy bonus coefficient (SB3)", at_least(0)},
      {p + "vf_coef", &c.vf_coef, "value-loss coefficient (SB3)", at_least(0)},
      {p + "max_grad_norm", &c.max_grad_norm, "global gradient-norm clip (SB3)", positive()},
      {p + "normalize_advantage", &c.normalize_advantage, "normalise advantages per minibatch (SB3)"},
      {p + "target_kl", &c.target_kl, "early stop when approx KL > 1.5 x this, 0 = off (SB3)", at_least(0)},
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
  if (dp_) sync_statistics();  // every rank's observation and return statistics, merged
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
    if (dp_ && c_.normalize_advantage) advantage_stats_across_ranks(perm);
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
      if (c_.normalize_advantage && dp_) {
        const std::size_t b = static_cast<std::size_t>(start / c_.batch_size);
        mb_adv_ = ((mb_adv_.cast<double>().array() - mb_mean_[b]) / (mb_std_[b] + 1e-8)).cast<float>().matrix();
      } else if (c_.normalize_advantage && B > 1) {  // torch's unbiased std, + 1e-8 (SB3)
        const double mean = mb_adv_.cast<double>().mean();
        const double var = (mb_adv_.cast<double>().array() - mean).square().sum() / static_cast<double>(B - 1);
        mb_adv_ = ((mb_adv_.cast<double>().array() - mean) / (std::sqrt(var) + 1e-8)).cast<float>().matrix();
      }
      // ---- losses: clipped surrogate - entropy bonus, weighted value loss ---------------
      const nn::PpoPolicyLoss p = nn::ppo_policy_loss<float>(policy_, mb_obs_, mb_act_, mb_logp_, mb_adv_,
                                                              c_.clip_range, c_.ent_coef);
      const double v = nn::value_net_loss<float>(value_, mb_obs_, mb_ret_, mb_val_, c_.clip_range_vf, c_.vf_coef);
      if (dp_) average_gradients();  // every rank steps with the same gradient (Spinning Up)
      nn::clip_grad_norm(blocks_, c_.max_grad_norm);
      opt_.step();
      pl += p.surrogate; vl += v / c_.vf_coef; ent += p.entropy; kl += p.stats.approx_kl; cf += p.stats.clip_fraction;
      epoch_kl += p.stats.approx_kl;
      ++batches;
      ++epoch_batches;
    }
    if (c_.target_kl > 0) {
      double mean_kl = epoch_kl / epoch_batches;
      if (dp_) {  // every rank stops after the same epoch (Spinning Up: mpi_avg of the KL)
        std::array<double, 1> kl_sum = {mean_kl};
        dp_->allreduce_sum(kl_sum);
        mean_kl = kl_sum[0] / dp_->size();
      }
      if (mean_kl > 1.5 * c_.target_kl) stop = true;
    }
  }
  // ---- diagnostics: explained variance of V_old for the GAE returns (SB3) ------------------
  const auto ret = rollout_.returns.cast<double>().array();
  const auto val = rollout_.values.cast<double>().array();
  const double var_ret = (ret - ret.mean()).square().mean();
  const double var_res = ((ret - val) - (ret - val).mean()).square().mean();
  const double ev = var_ret > 0 ? 1.0 - var_res / var_ret : std::nan("");
  const double nb = static_cast<double>(batches);
  std::array<double, 7> losses = {pl / nb, vl / nb, ent / nb, kl / nb, cf / nb, ev,
                                  policy_.log_std().cast<double>().array().exp().mean()};
  if (dp_) {  // the means over the ranks (the same on every rank)
    dp_->allreduce_sum(losses);
    for (double& x : losses) x /= dp_->size();
    check_parameters_identical();
  }
  ++updates_;
  record_losses({losses[0], losses[1], losses[2], losses[3], losses[4], losses[5], losses[6]});
}

// ---- data parallel ---------------------------------------------------------------------------
void PpoAgent::set_data_parallel(DataParallel* dp) {
  dp_ = dp;
  norm_.set_shared(true);  // merged at each rollout's end (sync_statistics)
  reward_scaler_.set_shared(true);
  for (const auto& b : blocks_) dp->broadcast({b.value, static_cast<std::size_t>(b.size)}, 0);  // sync_params
}

// What each rank has seen since the last merge (observations, discounted returns), merged into
// the statistics of the last merge in rank order: the same statistics on every rank again.
void PpoAgent::sync_statistics() {
  if (!dp_) return;
  const RunningMeanStd& po = norm_.pending();
  const RunningMeanStd& pr = reward_scaler_.pending();
  const std::size_t D = po.mean.size(), per_rank = 2 * D + 4;
  std::vector<double> mine(per_rank), all(per_rank * static_cast<std::size_t>(dp_->size()));
  mine[0] = po.count;
  std::copy(po.mean.begin(), po.mean.end(), mine.begin() + 1);
  std::copy(po.var.begin(), po.var.end(), mine.begin() + 1 + static_cast<std::ptrdiff_t>(D));
  mine[2 * D + 1] = pr.count;
  mine[2 * D + 2] = pr.mean[0];
  mine[2 * D + 3] = pr.var[0];
  dp_->allgather(mine, all);
  std::vector<RunningMeanStd> obs, ret;
  for (int k = 0; k < dp_->size(); ++k) {
    const double* p = all.data() + per_rank * static_cast<std::size_t>(k);
    RunningMeanStd o = RunningMeanStd::empty(D), r = RunningMeanStd::empty(1);
    o.count = p[0];
    std::copy(p + 1, p + 1 + D, o.mean.begin());
    std::copy(p + 1 + D, p + 1 + 2 * D, o.var.begin());
    r.count = p[2 * D + 1];
    r.mean[0] = p[2 * D + 2];
    r.var[0] = p[2 * D + 3];
    obs.push_back(o);
    ret.push_back(r);
  }
  norm_.merge_ranks(obs);
  reward_scaler_.merge_ranks(ret);
}

// The advantages' mean and unbiased std of every minibatch of this epoch over the ranks' minibatches
// together (one allreduce per epoch): the normalisation one process would apply to them all.
void PpoAgent::advantage_stats_across_ranks(const std::vector<std::int64_t>& perm) {
  const std::int64_t n = rollout_.size();
  const auto batches = static_cast<std::size_t>((n + c_.batch_size - 1) / c_.batch_size);
  std::vector<double> s(3 * batches, 0.0);
  for (std::int64_t j = 0; j < n; ++j) {
    const auto b = static_cast<std::size_t>(j / c_.batch_size);
    const double a = rollout_.advantages(perm[static_cast<std::size_t>(j)]);
    s[3 * b] += a;
    s[3 * b + 1] += a * a;
    s[3 * b + 2] += 1;
  }
  dp_->allreduce_sum(s);
  mb_mean_.assign(batches, 0.0);
  mb_std_.assign(batches, 0.0);
  for (std::size_t b = 0; b < batches; ++b) {
    const double cnt = s[3 * b + 2], mean = s[3 * b] / cnt;
    const double var = cnt > 1 ? std::max(0.0, (s[3 * b + 1] - cnt * mean * mean) / (cnt - 1)) : 0.0;
    mb_mean_[b] = mean;
    mb_std_[b] = std::sqrt(var);
  }
}

void PpoAgent::average_gradients() {
  std::size_t n = 0;
  for (const auto& b : blocks_) n += static_cast<std::size_t>(b.size);
  grad_buf_.resize(n);
  std::size_t at = 0;
  for (const auto& b : blocks_) {
    std::copy(b.grad, b.grad + b.size, grad_buf_.begin() + static_cast<std::ptrdiff_t>(at));
    at += static_cast<std::size_t>(b.size);
  }
  dp_->allreduce_sum(grad_buf_);
  const float k = static_cast<float>(dp_->size());
  at = 0;
  for (const auto& b : blocks_)
    for (nn::Index i = 0; i < b.size; ++i) b.grad[i] = grad_buf_[at++] / k;
}

void PpoAgent::check_parameters_identical() {
  std::uint64_t h = fingerprint({});
  for (const auto& b : blocks_)
    h = fingerprint({reinterpret_cast<const std::uint8_t*>(b.value), static_cast<std::size_t>(b.size) * sizeof(float)}, h);
  std::vector<std::uint64_t> all(static_cast<std::size_t>(dp_->size()));
  dp_->allgather(std::span<const std::uint64_t>(&h, 1), all);
  for (std::size_t r = 1; r < all.size(); ++r)
    if (all[r] != all[0])
      throw std::runtime_error(fmt::format("data-parallel PPO: after update {} the parameters of rank {} differ from "
                                           "rank 0's (fingerprint {:016x}, rank 0 {:016x})",
                                           updates_ + 1, r, all[r], all[0]));
}

// ---- checkpoints ----------------------------------------------------------------------------
// Every tensor of the networks and the optimiser, named, in file order: the one list save and load walk.
std::vector<nn::TensorView<float>> PpoAgent::checkpoint_tensors() {
  return nn::joined<float>({policy_.tensors("ppo.policy."), value_.tensors("ppo.value."), opt_.state_tensors("ppo.opt.")});
}

void PpoAgent::save(Archive& ar) {
  ar.put_tensors(checkpoint_tensors());
  rollout_.save(ar, "ppo.rollout.");
  ar.put_f64("ppo.reward_returns", reward_scaler_.returns());
  ar.put_f64("ppo.reward_mean", reward_scaler_.stats().mean);
  ar.put_f64("ppo.reward_var", reward_scaler_.stats().var);
  save_common(ar);
  ar.meta["ppo"] = {{"rng", rng_state(rng_)}, {"opt_t", opt_.step_count()},
                    {"reward_count", reward_scaler_.stats().count}};
  if (dp_) {  // the statistics of the last merge and this rank's since (data parallel)
    for (auto [name, r] : {std::pair{"obs_pending", &norm_.pending()}, {"obs_base", &norm_.base()},
                           {"reward_pending", &reward_scaler_.pending()}, {"reward_base", &reward_scaler_.base()}}) {
      ar.put_f64(fmt::format("ppo.{}_mean", name), r->mean);
      ar.put_f64(fmt::format("ppo.{}_var", name), r->var);
      ar.meta["ppo"][fmt::format("{}_count", name)] = r->count;
    }
  }
}

void PpoAgent::load(const Archive& ar) {
  ar.get_tensors(checkpoint_tensors());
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
  if (dp_) {
    for (auto [name, r] : {std::pair{"obs_pending", &norm_.pending()}, {"obs_base", &norm_.base()},
                           {"reward_pending", &reward_scaler_.pending()}, {"reward_base", &reward_scaler_.base()}}) {
      r->mean = ar.get_f64(fmt::format("ppo.{}_mean", name), r->mean.size());
      r->var = ar.get_f64(fmt::format("ppo.{}_var", name), r->var.size());
      r->count = m.at(fmt::format("{}_count", name)).get<double>();
    }
  }
}

}  // namespace docksim::agents
