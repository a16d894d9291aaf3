#include "docksim/agents/toy_env.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace docksim::agents {

PointReachEnv::PointReachEnv(const PointReachDef& def) : def_(def), rng_(derive_seed(0, SeedStream::kToyEnv)), p_(def.dim, 0.0) {
  if (def.dim < 1 || def.dim > 2) throw std::invalid_argument("PointReachEnv: dim must be 1 or 2");
  const char* names[2] = {"x", "y"};
  for (int i = 0; i < def.dim; ++i) {
    obs_space_.names.push_back(names[i]);
    obs_space_.low.push_back(static_cast<float>(-def.bound));
    obs_space_.high.push_back(static_cast<float>(def.bound));
    act_space_.names.push_back(std::string("a_") + names[i]);
    act_space_.low.push_back(-1.0f);
    act_space_.high.push_back(1.0f);
  }
}

StepResult PointReachEnv::reset(std::optional<std::uint64_t> seed) {
  if (seed) rng_.seed(derive_seed(*seed, SeedStream::kToyEnv));
  const double r = uniform(rng_, def_.start_min, def_.start_max);
  const double theta = uniform(rng_, 0.0, 2.0 * std::numbers::pi);
  if (def_.dim == 1) p_[0] = theta < std::numbers::pi ? r : -r;
  else p_ = {r * std::cos(theta), r * std::sin(theta)};
  steps_ = 0;
  energy_ = 0.0;
  reason_ = EndReason::kNone;
  return observe(0.0, false, false);
}

StepResult PointReachEnv::step(std::span<const double> action) {
  if (action.size() != p_.size()) throw std::invalid_argument("PointReachEnv: wrong action size");
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (!std::isfinite(action[i])) throw std::invalid_argument("PointReachEnv: non-finite action");
    const double a = std::clamp(action[i], -1.0, 1.0);
    p_[i] += def_.step_size * a;
    energy_ += std::abs(a);
  }
  ++steps_;
  double d = 0;
  bool out = false;
  for (double x : p_) {
    d += x * x;
    out = out || std::abs(x) > def_.bound;
  }
  d = std::sqrt(d);
  double reward = -d;
  reason_ = EndReason::kNone;
  if (d < def_.goal_radius) {
    reason_ = EndReason::kDocked;
    reward += def_.goal_bonus;
  } else if (out) {
    reason_ = EndReason::kLeftWorkspace;
    reward = -def_.out_penalty;
  }
  const bool terminated = reason_ != EndReason::kNone;
  const bool truncated = !terminated && steps_ >= def_.max_steps;
  if (truncated) reason_ = EndReason::kTimeLimit;
  return observe(reward, terminated, truncated);
}

StepResult PointReachEnv::observe(double reward, bool terminated, bool truncated) const {
  StepResult r;
  double d = 0;
  for (double x : p_) {
    r.obs.push_back(static_cast<float>(std::clamp(x, -def_.bound, def_.bound)));
    d += x * x;
  }
  r.reward = reward;
  r.terminated = terminated;
  r.truncated = truncated;
  r.info.success = reason_ == EndReason::kDocked;
  r.info.reason = reason_;
  r.info.steps = steps_;
  r.info.distance = std::sqrt(d);
  r.info.inside_region = r.info.distance < def_.goal_radius;
  r.info.thrust_impulse = energy_;
  return r;
}

}  // namespace docksim::agents
