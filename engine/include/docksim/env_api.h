// docksim — the environment interface every stepping loop uses: Gymnasium semantics on docksim's
// types. reset(seed) -> StepResult (obs, info); step(action) -> StepResult (obs, reward,
// terminated, truncated, info). DockingEnv (env.h) is one; the agents' toy task (agents/toy_env.h)
// another; VecEnv (vec_env.h) steps N of them together, and the trainer trains on a VecEnv.
//
// Determinism contract (what bit-identical resume relies on): reset(seed) followed by the same
// actions gives the same observations, whatever the environment did before.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "docksim/contact_quality.h"
#include "docksim/reward.h"

namespace docksim {

struct Box {
  std::vector<float> low, high;
  std::vector<std::string> names;
  std::size_t size() const { return low.size(); }
  bool contains(std::span<const float> x) const;
};

// kSurfaced: part of the hull reached the free surface (free_surface.h; docksim models a submerged hull).
enum class EndReason { kNone, kDocked, kLeftWorkspace, kCollision, kDiverged, kTimeLimit, kSurfaced };
const char* to_string(EndReason r);

struct StepInfo {
  bool success = false;           // docked: the success test (station.h) passed at this step
  EndReason reason = EndReason::kNone;
  int steps = 0;                  // control steps in this episode
  double distance = 0.0;          // |nose - goal| [m] (x, y; and z in 6 DOF)
  bool inside_region = false;     // nose in the docking region (triangle / pyramid)
  bool inside_capture = false;    // nose in the capture volume (false if the scenario has none)
  int held_steps = 0;             // consecutive steps in the success pose, this one included
  double arrival_speed = 0.0;     // [m/s] nose speed at the first of them (NaN: not in the pose)
  ContactQuality contact;         // this episode's contacts so far (contact_quality.h)
  double thrust_impulse = 0.0;    // sum |thrust| dt over thrusters this episode [N s] (state.h)
  double thrust_energy = 0.0;     // work of the thrusts through the water this episode [J] (state.h)
  std::vector<RewardTerm> reward_terms;  // this step's components (sum = reward)
};

struct StepResult {
  std::vector<float> obs;
  double reward = 0.0;
  bool terminated = false;
  bool truncated = false;
  StepInfo info;
};

// The interface. Learning code uses only the spaces, obs, reward, terminated/truncated and
// info.success/steps (and the thrust figures), so the same agents train on any Env.
class Env {
 public:
  virtual ~Env() = default;
  virtual const Box& observation_space() const = 0;
  virtual const Box& action_space() const = 0;
  // New episode; with a seed the environment's RNG is re-seeded, without one it continues.
  virtual StepResult reset(std::optional<std::uint64_t> seed = std::nullopt) = 0;
  virtual StepResult step(std::span<const double> action) = 0;
  // A start-distance curriculum (the trainer's train.curriculum_steps): the following resets draw
  // their starts f times as far from the goal as the task defines (0 < f <= 1; 1: as defined).
  // Returns false if this environment has no start distance to scale (then only f = 1 is valid).
  virtual bool set_start_scale(double f) { return f == 1.0; }
};

using EnvFactory = std::function<std::unique_ptr<Env>()>;

}  // namespace docksim
