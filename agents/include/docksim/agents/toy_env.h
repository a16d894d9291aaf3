// docksim agents — a tiny seeded task for fast learning tests: reach the origin with a point.
//   state p ∈ R^d (d = 1 or 2), action a ∈ [-1, 1]^d, p ← p + step_size · a
//   start: |p| uniform in [start_min, start_max], direction uniform (d = 1: either sign)
//   reward: -|p| per step; reaching |p| < goal_radius terminates with +goal_bonus (success);
//   leaving |p_i| > bound terminates with -out_penalty; max_steps truncates.
// Observation [p_1..p_d] in [-bound, bound]. The shape of the docking task (dense distance
// penalty, a terminal bonus, a workspace violation) at a thousandth of its cost.
#pragma once

#include "docksim/random.h"
#include "docksim/env_api.h"

namespace docksim::agents {

struct PointReachDef {
  int dim = 2;
  double step_size = 0.1;      // displacement per step at |a| = 1
  double start_min = 0.5, start_max = 1.0;
  double goal_radius = 0.1;
  double bound = 1.5;
  double goal_bonus = 10.0;
  double out_penalty = 10.0;
  int max_steps = 50;
};

class PointReachEnv final : public Env {
 public:
  explicit PointReachEnv(const PointReachDef& def = {});
  const Box& observation_space() const override { return obs_space_; }
  const Box& action_space() const override { return act_space_; }
  StepResult reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  StepResult step(std::span<const double> action) override;

 private:
  StepResult observe(double reward, bool terminated, bool truncated) const;

  PointReachDef def_;
  Box obs_space_, act_space_;
  Rng rng_;
  std::vector<double> p_;
  int steps_ = 0;
  double energy_ = 0.0;  // sum |a| over steps (the toy's "thrust impulse")
  EndReason reason_ = EndReason::kNone;
};

inline EnvFactory point_reach_factory(const PointReachDef& def = {}) {
  return [def] { return std::make_unique<PointReachEnv>(def); };
}

}  // namespace docksim::agents
