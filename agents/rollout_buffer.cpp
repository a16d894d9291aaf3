#include "docksim/agents/rollout_buffer.h"

#include "docksim/error.h"

namespace docksim::agents {

RolloutBuffer::RolloutBuffer(std::int64_t n_steps, std::int64_t n_envs, nn::Index obs_size, nn::Index action_size)
    : obs(obs_size, n_steps * n_envs), actions(action_size, n_steps * n_envs), logp(n_steps * n_envs),
      values(n_steps * n_envs), rewards(n_steps * n_envs), dones(n_steps * n_envs), advantages(n_steps * n_envs),
      returns(n_steps * n_envs), n_steps_(n_steps), n_envs_(n_envs) {
  obs.setZero(); actions.setZero(); logp.setZero(); values.setZero(); rewards.setZero(); dones.setZero();
  advantages.setZero(); returns.setZero();
}

void RolloutBuffer::add(const nn::Matrix& o, const nn::Matrix& a, const nn::RowVector& lp, const nn::RowVector& v,
                        const std::vector<double>& r, const std::vector<std::uint8_t>& done) {
  const nn::Index c = pos_ * n_envs_;
  obs.middleCols(c, n_envs_) = o;
  actions.middleCols(c, n_envs_) = a;
  logp.segment(c, n_envs_) = lp;
  values.segment(c, n_envs_) = v;
  for (nn::Index i = 0; i < n_envs_; ++i) {
    rewards(c + i) = static_cast<float>(r[static_cast<std::size_t>(i)]);
    dones(c + i) = done[static_cast<std::size_t>(i)] ? 1.0f : 0.0f;
  }
  ++pos_;
}

void RolloutBuffer::compute_gae(const nn::RowVector& last_values, double gamma, double lambda) {
  for (nn::Index i = 0; i < n_envs_; ++i) {
    double last_gae = 0.0;
    for (std::int64_t t = n_steps_ - 1; t >= 0; --t) {
      const nn::Index k = t * n_envs_ + i;
      const double next_value = t == n_steps_ - 1 ? last_values(i) : values(k + n_envs_);
      const double nonterminal = 1.0 - dones(k);
      const double delta = rewards(k) + gamma * next_value * nonterminal - values(k);
      last_gae = delta + gamma * lambda * nonterminal * last_gae;
      advantages(k) = static_cast<float>(last_gae);
      returns(k) = static_cast<float>(last_gae + values(k));
    }
  }
}

std::vector<std::int64_t> RolloutBuffer::permutation(nn::Rng& rng) const {
  std::vector<std::int64_t> p(static_cast<std::size_t>(size()));
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = static_cast<std::int64_t>(i);
  for (std::size_t i = p.size(); i > 1; --i) {
    const auto j = std::min<std::size_t>(static_cast<std::size_t>(nn::uniform01(rng) * static_cast<double>(i)), i - 1);
    std::swap(p[i - 1], p[j]);
  }
  return p;
}

void RolloutBuffer::save(Archive& ar, const std::string& prefix) const {
  ar.put_matrix(prefix + "obs", obs);
  ar.put_matrix(prefix + "actions", actions);
  ar.put_matrix(prefix + "logp", logp);
  ar.put_matrix(prefix + "values", values);
  ar.put_matrix(prefix + "rewards", rewards);
  ar.put_matrix(prefix + "dones", dones);
  ar.meta["rollout"] = {{"pos", pos_}, {"n_steps", n_steps_}, {"n_envs", n_envs_}};
}

void RolloutBuffer::load(const Archive& ar, const std::string& prefix) {
  const auto& m = ar.meta.at("rollout");
  if (m.at("n_steps").get<std::int64_t>() != n_steps_ || m.at("n_envs").get<std::int64_t>() != n_envs_)
    throw LoadError({ar.file(), 0, 0}, "rollout", "rollout size differs from the configuration");
  pos_ = m.at("pos").get<std::int64_t>();
  auto get = [&](const std::string& n, auto& dst) {
    const nn::Matrix v = ar.get_matrix(prefix + n);
    if (v.rows() != dst.rows() || v.cols() != dst.cols())
      throw LoadError({ar.file(), 0, 0}, prefix + n, "rollout array shape differs from the configuration");
    dst = v;
  };
  get("obs", obs); get("actions", actions); get("logp", logp); get("values", values); get("rewards", rewards);
  get("dones", dones);
}

}  // namespace docksim::agents
