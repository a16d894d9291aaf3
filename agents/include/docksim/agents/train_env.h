// docksim agents — the environment interface the learning algorithms and the trainer see.
// Gymnasium semantics with docksim's types (env.h): reset(seed) -> StepResult (obs, info),
// step(action) -> StepResult (obs, reward, terminated, truncated, info). Agents use only the
// spaces, obs, reward, terminated/truncated and info.success/steps/energy, so the same code
// trains on the docking task (2D or 3D) and on the toy point-mass task (toy_env.h).
//
// Determinism contract (what bit-identical resume relies on): reset(seed) followed by the same
// actions gives the same observations, whatever the environment did before. The trainer seeds
// every training episode, and restores a checkpoint taken mid-episode by replaying the
// episode's actions from its seeded reset.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>

#include "docksim/env.h"

namespace docksim::agents {

class TrainEnv {
 public:
  virtual ~TrainEnv() = default;
  virtual const Box& observation_space() const = 0;
  virtual const Box& action_space() const = 0;  // [-1, 1] in every dimension (checked by the trainer)
  // New episode; with a seed the environment's RNG is re-seeded, without one it continues.
  virtual StepResult reset(std::optional<std::uint64_t> seed) = 0;
  // Actions outside the action space are clipped by the environment.
  virtual StepResult step(std::span<const double> action) = 0;
};

using EnvFactory = std::function<std::unique_ptr<TrainEnv>()>;

// The docking environment as a TrainEnv.
class DockingTrainEnv final : public TrainEnv {
 public:
  explicit DockingTrainEnv(std::shared_ptr<const ScenarioDef> scenario) : env_(std::move(scenario)) {}
  const Box& observation_space() const override { return env_.observation_space(); }
  const Box& action_space() const override { return env_.action_space(); }
  StepResult reset(std::optional<std::uint64_t> seed) override { return env_.reset(seed); }
  StepResult step(std::span<const double> action) override { return env_.step(action); }
  DockingEnv& env() { return env_; }

 private:
  DockingEnv env_;
};

inline EnvFactory docking_env_factory(std::shared_ptr<const ScenarioDef> scenario) {
  return [scenario] { return std::make_unique<DockingTrainEnv>(scenario); };
}

}  // namespace docksim::agents
