// docksim — the docking environment, with Gymnasium semantics.
//
//   reset(seed) -> (obs, info)      step(action) -> (obs, reward, terminated, truncated, info)
//
// Observation (float32), positions of the NOSE relative to the docking goal in the station
// frame S, angles relative to S, body velocities (SNAME), actuated rotor speeds / max_rpm:
//   planar: [x, y, psi, u, v, r, n_1..n_k]
//   6 DOF:  [x, y, z, phi, theta, psi, u, v, w, p, q, r, n_1..n_k]
// then, with task.observe_sonar, every sensor's ranges (scenario().sensors in order, beam 0
// first), normalised by its max_range: sonar0_beam00.. in [0, 1] (1 = no return).
// Every value is clipped to the declared bounds (positions to the workspace widened by 2 m,
// angles to [-pi, pi], speeds to +-5 m/s, rates to +-5 rad/s, rotor speeds to [-1, 1]).
// Sensors (when the scenario has any, observed or not) scan by ray casting in the scenario's
// occupancy map, built once per loaded scenario and shared by every environment made from it.
// They sample and hold: sensor k scans at the first observation at or after each of its sample
// times j / update_rate_hz (j = 0, 1, ...; observations come every control step, so a sensor
// faster than the control rate scans at every step, a slower one holds its ranges between
// scans). Range noise comes from a stream seeded per episode from the episode's seed (reset:
// the seed drawn for the episode; reset_to: current_seed), so a seed fixes the noisy ranges.
// Action: one value per actuated thruster (task.actuated, default all), in [-1, 1]; values
// outside are clipped, non-finite values throw std::invalid_argument.
// Docked: the scenario's success test (station.h: the nose in the capture volume, or the paper's
// box, with heading and pitch tolerances, a hold time and an optional arrival-speed limit).
// terminated: docked, left the workspace, contact (if task.terminate_on_collision), diverged.
// truncated: the step limit (task.max_steps) without termination.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "docksim/contact_quality.h"
#include "docksim/docking_model.h"
#include "docksim/env_api.h"
#include "docksim/random.h"
#include "docksim/reward.h"
#include "docksim/scenario.h"
#include "docksim/simulator.h"

namespace docksim {

// A sensor's latest scan (held until its next one).
struct SonarScan {
  double t = -1.0;                // [s] time of the scan (-1: none yet)
  Vec3 p_W = Vec3::Zero();        // [m] body origin at the scan, world (NED)
  Quat q_WB = Quat::Identity();   // body attitude at the scan
  std::vector<double> ranges;     // [m] one per beam; max_range means no return
};

class EnvSensors;      // engine/src/task/env_sensors.h
class SuccessTracker;  // engine/src/task/success_tracker.h

// The docking task as an Env (env_api.h: Box, StepInfo, StepResult, EndReason).
class DockingEnv final : public Env {
 public:
  // An environment of a compiled task (docking_model.h), shared with every other made from it.
  explicit DockingEnv(std::shared_ptr<const DockingModel> model);
  // Compiles the scenario's task for this environment alone (the occupancy map, if the scenario
  // has sensors, is still built once per loaded scenario); docking_env_factory compiles once.
  explicit DockingEnv(std::shared_ptr<const ScenarioDef> scenario);
  ~DockingEnv();
  DockingEnv(DockingEnv&&) noexcept;
  DockingEnv& operator=(DockingEnv&&) noexcept;

  const Box& observation_space() const override { return m_->observation_space; }
  const Box& action_space() const override { return m_->action_space; }

  // New episode. With a seed the environment's RNG is re-seeded (Gymnasium semantics); without
  // one it continues, so episode k of a run is fixed by the first seed.
  StepResult reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  // reset() with a given start (body origin in S, yaw in S): for tests and replays; a start
  // that puts the hull into the station's walls throws std::invalid_argument (hull_placement.h;
  // reset()'s spawns are kept clear of the station by the scenario reader).
  StepResult reset_to(const Vec3& p_S, double yaw_S, std::uint64_t current_seed = 0);
  StepResult step(std::span<const double> action) override;
  // Starts drawn by reset() at f times the spawn's offset from the goal (its bearing and heading
  // kept; a start whose hull then cuts the station or a map solid is drawn again); f in (0, 1].
  bool set_start_scale(double f) override;

  const State& state() const { return state_; }
  const Model& model() const { return *model_; }
  const ScenarioDef& scenario() const { return *m_->scenario; }
  const DockingModel& docking_model() const { return *m_; }
  // Indices of the actuated thrusters in the vehicle's thruster list, in action order.
  const std::vector<std::size_t>& actuated() const { return m_->actuated; }
  // Nose position relative to the goal in the station frame, and yaw/pitch relative to S.
  Vec3 nose_rel_S() const;
  // Where on the station contacts happen (contact_quality.h).
  const ContactClassifier& contact_classifier() const { return *m_->classifier; }

  // Range sensors, scenario().sensors in order (none: sensor_count() == 0).
  std::size_t sensor_count() const;
  const Sonar& sonar(std::size_t k) const;
  const SonarScan& sonar_scan(std::size_t k) const;

 private:
  StepResult observe(double reward, bool terminated, bool truncated);
  StepResult start(const Vec3& p_S, double yaw_S, std::uint64_t current_seed);
  Quat spawn_attitude(double yaw_S) const;  // q_WB of a start with yaw_S in the station frame

  std::shared_ptr<const DockingModel> m_;  // everything constant (shared)
  std::shared_ptr<const Model> model_;     // m_->physics
  std::unique_ptr<Simulator> sim_;
  State state_;
  Rng rng_;
  double start_scale_ = 1.0;         // set_start_scale
  std::vector<double> commands_;     // full thruster command vector
  std::vector<double> n_norm_, thrust_act_;
  StepInfo info_;
  std::unique_ptr<SuccessTracker> success_;
  std::unique_ptr<EnvSensors> sensors_;  // the held scans of m_->sonars; null without sensors
};

// Draws a start (body origin in S, yaw in S) from the task's spawn distribution.
struct Spawn {
  Vec3 p_S;
  double yaw_S;
};
Spawn draw_spawn(const SpawnDef& def, const Vec3& goal_S, Mode mode, Rng& rng);
// The world pose eta = [x y z roll pitch yaw] (NED) of a start: body origin p_S and heading yaw_S
// in the station frame, level in S (DockingEnv's starts and `docksim simulate`'s first spawn).
Vec6 spawn_pose_W(const StationFrame& frame, const Vec3& p_S, double yaw_S);

// Makes docking environments of one scenario, its task compiled once here and shared by all
// (VecEnv, the trainer): throws as compile_docking_model does.
inline EnvFactory docking_env_factory(std::shared_ptr<const ScenarioDef> scenario) {
  return [model = compile_docking_model(std::move(scenario))] { return std::make_unique<DockingEnv>(model); };
}

}  // namespace docksim
