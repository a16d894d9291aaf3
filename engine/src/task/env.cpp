#include "docksim/env.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "docksim/free_surface.h"
#include "docksim/hull_placement.h"
#include "docksim/kinematics.h"
#include "task/env_sensors.h"
#include "task/success_tracker.h"

namespace docksim {

const char* to_string(EndReason r) {
  switch (r) {
    case EndReason::kNone: return "";
    case EndReason::kDocked: return "docked";
    case EndReason::kLeftWorkspace: return "left_workspace";
    case EndReason::kCollision: return "collision";
    case EndReason::kDiverged: return "diverged";
    case EndReason::kTimeLimit: return "time_limit";
    case EndReason::kSurfaced: return "surfaced";
  }
  return "?";
}

bool Box::contains(std::span<const float> x) const {
  if (x.size() != low.size()) return false;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!(x[i] >= low[i] && x[i] <= high[i])) return false;
  return true;
}

namespace {

constexpr float kPi = static_cast<float>(std::numbers::pi);
constexpr float kMaxSpeed = 5.0f, kMaxRate = 5.0f, kMargin = 2.0f;

void add(Box& b, const std::string& name, float lo, float hi) {
  b.names.push_back(name);
  b.low.push_back(lo);
  b.high.push_back(hi);
}

}  // namespace

DockingEnv::DockingEnv(std::shared_ptr<const ScenarioDef> scenario)
    : scenario_(std::move(scenario)), model_(compile_scenario(*scenario_)),
      sim_(std::make_unique<Simulator>(model_)), frame_(station_frame(scenario_->station)) {
  const VehicleDef& v = model_->vehicle;
  const TaskDef& t = scenario_->task;
  if (t.actuated.empty()) {
    for (std::size_t i = 0; i < v.thrusters.size(); ++i) actuated_.push_back(i);
  } else {
    for (const auto& name : t.actuated)
      for (std::size_t i = 0; i < v.thrusters.size(); ++i)
        if (v.thrusters[i].name == name) actuated_.push_back(i);
  }
  const bool six = model_->sim.mode == Mode::kSixDof;
  const Vec3 goal = scenario_->station.docking.goal_S;
  const char* axes[3] = {"x", "y", "z"};
  for (int i = 0; i < (six ? 3 : 2); ++i)
    add(obs_space_, axes[i], static_cast<float>(t.workspace_min_S(i) - goal(i)) - kMargin,
        static_cast<float>(t.workspace_max_S(i) - goal(i)) + kMargin);
  if (six) {
    add(obs_space_, "phi", -kPi, kPi);
    add(obs_space_, "theta", -kPi / 2, kPi / 2);
  }
  add(obs_space_, "psi", -kPi, kPi);
  for (const char* n : {"u", "v"}) add(obs_space_, n, -kMaxSpeed, kMaxSpeed);
  if (six) {
    add(obs_space_, "w", -kMaxSpeed, kMaxSpeed);
    add(obs_space_, "p", -kMaxRate, kMaxRate);
    add(obs_space_, "q", -kMaxRate, kMaxRate);
  }
  add(obs_space_, "r", -kMaxRate, kMaxRate);
  for (std::size_t i : actuated_) {
    add(obs_space_, "n_" + v.thrusters[i].name, -1.0f, 1.0f);
    add(act_space_, v.thrusters[i].name, -1.0f, 1.0f);
  }
  if (t.observe_sonar && scenario_->sensors.empty())
    throw std::invalid_argument("task.observe_sonar is true but the scenario has no sensors");
  if (!scenario_->sensors.empty()) sensors_ = std::make_unique<EnvSensors>(*scenario_);
  if (t.observe_sonar)
    for (const SensorDef& d : scenario_->sensors) {
      for (int b = 0; b < d.sonar.beams; ++b)
        add(obs_space_, d.name + "_beam" + beam_index_text(b, d.sonar.beams), 0.0f, 1.0f);
    }
  if (t.reward.type == RewardType::kContinuous && t.reward.w_thrust.size() != actuated_.size() &&
      t.reward.w_thrust.size() != 1)
    throw LoadError({scenario_->file, 0, 0}, "task.reward.w_thrust",
                    fmt::format("expected one weight per actuated thruster (got {}, expected {})",
                                t.reward.w_thrust.size(), actuated_.size()));
  commands_.assign(v.thrusters.size(), 0.0);
  n_norm_.assign(actuated_.size(), 0.0);
  thrust_act_.assign(actuated_.size(), 0.0);
  info_.reward_terms = reward_terms(t.reward, model_->sim.mode);
  success_ = std::make_unique<SuccessTracker>();
  classifier_ = std::make_unique<ContactClassifier>(*scenario_);
  rng_.seed(derive_seed(scenario_->seed, SeedStream::kSpawns));
}

DockingEnv::~DockingEnv() = default;
DockingEnv::DockingEnv(DockingEnv&&) noexcept = default;
DockingEnv& DockingEnv::operator=(DockingEnv&&) noexcept = default;

std::size_t DockingEnv::sensor_count() const { return sensors_ ? sensors_->size() : 0; }

const Sonar& DockingEnv::sonar(std::size_t k) const {
  DOCKSIM_DEMAND(k < sensor_count());
  return sensors_->sonar(k);
}

const SonarScan& DockingEnv::sonar_scan(std::size_t k) const {
  DOCKSIM_DEMAND(k < sensor_count());
  return sensors_->scan(k);
}

Vec3 DockingEnv::nose_rel_S() const {
  const Vec3 nose_W = state_.body.p_W + state_.body.q_WB * model_->vehicle.nose_B;
  return frame_.to_station(nose_W) - scenario_->station.docking.goal_S;
}

StepResult DockingEnv::reset(std::optional<std::uint64_t> seed) {
  if (seed) rng_.seed(derive_seed(*seed, SeedStream::kSpawns));
  // (The scenario reader keeps every spawn region at least half a hull length plus its radius
  // from the station's bounds, so a drawn start never cuts into the station.) A start whose hull
  // cuts a map obstacle or the seabed is drawn again: spawns are uniform over the free part of
  // the region (no draw is repeated in a map without solids, so those runs are unchanged).
  Spawn sp = draw_spawn(scenario_->task.spawn, scenario_->station.docking.goal_S, model_->sim.mode, rng_);
  if (HullPlacement::has_map_solids(*scenario_)) {
    if (!placement_) placement_ = std::make_unique<HullPlacement>(*scenario_);
    constexpr int kMaxDraws = 1000;
    for (int draws = 1; placement_->map_solid_at(frame_.to_world(sp.p_S), spawn_attitude(sp.yaw_S)); ++draws) {
      if (draws == kMaxDraws)
        throw std::invalid_argument(fmt::format(
            "{}: task.spawn: {} starts drawn from the spawn region in a row put the vehicle's hull into a map "
            "obstacle or the seabed (the last at ({:g}, {:g}, {:g}) m in the station frame, in {}): move the "
            "region into free water", scenario_->file, kMaxDraws, sp.p_S.x(), sp.p_S.y(), sp.p_S.z(),
            placement_->solid_at(frame_.to_world(sp.p_S), spawn_attitude(sp.yaw_S)).value_or("a solid")));
      sp = draw_spawn(scenario_->task.spawn, scenario_->station.docking.goal_S, model_->sim.mode, rng_);
    }
  }
  return start(sp.p_S, sp.yaw_S, rng_());
}

Quat DockingEnv::spawn_attitude(double yaw_S) const {
  return Quat(frame_.R_WS * quat_from_euler(0, 0, yaw_S).toRotationMatrix());
}

StepResult DockingEnv::reset_to(const Vec3& p_S, double yaw_S, std::uint64_t current_seed) {
  // Built on the first given start (its own copy of the station's triangles): reset() never needs it.
  if (!placement_) placement_ = std::make_unique<HullPlacement>(*scenario_);
  const Quat q_WB = spawn_attitude(yaw_S);
  const Vec3 p_W = frame_.to_world(p_S);
  if (const auto solid = placement_->solid_at(p_W, q_WB))
    throw std::invalid_argument(fmt::format("the start ({:g}, {:g}, {:g}) m, yaw {:g} rad in the station frame puts the "
                                            "vehicle's hull into {} (expected a pose in free water)",
                                            p_S.x(), p_S.y(), p_S.z(), yaw_S, *solid));
  if (hull_breaks_surface(model_->vehicle.hull, p_W, q_WB))
    throw std::invalid_argument(fmt::format("the start ({:g}, {:g}, {:g}) m in the station frame puts part of the "
                                            "vehicle's hull out of the water (its top at world depth {:.3g} m; expected "
                                            "the whole hull below the surface, depth > 0)",
                                            p_S.x(), p_S.y(), p_S.z(), hull_top_z(model_->vehicle.hull, p_W, q_WB)));
  return start(p_S, yaw_S, current_seed);
}

StepResult DockingEnv::start(const Vec3& p_S, double yaw_S, std::uint64_t current_seed) {
  state_ = sim_->reset(spawn_pose_W(frame_, p_S, yaw_S), Vec6::Zero(), current_seed);
  success_->reset();
  info_.contact = ContactQuality{};
  info_.reason = EndReason::kNone;  // (not by step == 0 in observe: a first step can diverge)
  for (auto& term : info_.reward_terms) term.value = 0.0;
  if (sensors_) sensors_->reset(derive_seed(current_seed, SeedStream::kRangeNoise));
  return observe(0.0, false, false);
}

StepResult DockingEnv::step(std::span<const double> action) {
  if (action.size() != actuated_.size())
    throw std::invalid_argument(fmt::format("expected an action of {} values (got {})", actuated_.size(), action.size()));
  for (std::size_t i = 0; i < action.size(); ++i) {
    if (!std::isfinite(action[i]))
      throw std::invalid_argument(fmt::format("action[{}] ('{}') is not finite (got {})", i,
                                              act_space_.names[i], action[i]));
    commands_[actuated_[i]] = std::clamp(action[i], -1.0, 1.0);
  }
  const double phi = shaping_potential(scenario_->task.reward.shaping, nose_rel_S(), model_->sim.mode);
  sim_->step(state_, commands_);
  accumulate(info_.contact, state_, *classifier_);

  const TaskDef& t = scenario_->task;
  const Mode mode = model_->sim.mode;
  const DockingDef& dock = scenario_->station.docking;
  const Vec3 rel = nose_rel_S();
  const Vec3 goal = dock.goal_S;
  const Vec3 e = euler_from_quat(Quat(frame_.R_WS.transpose() * state_.body.q_WB.toRotationMatrix()));
  const bool inside = in_docking_region(dock, rel + goal, mode);
  const Vec6 n = nu(*model_, state_);
  const double nose_speed = (n.head<3>() + n.tail<3>().cross(model_->vehicle.nose_B)).norm();
  const bool success = success_->update(dock.success, in_success_pose(dock, rel + goal, e(2), e(1), mode), nose_speed);
  bool left = false;
  for (int i = 0; i < (mode == Mode::kSixDof ? 3 : 2); ++i) {
    const double x = rel(i) + goal(i);
    left = left || x < t.workspace_min_S(i) || x > t.workspace_max_S(i);
  }
  // docksim models a fully submerged hull: an episode ends where the hull reaches the surface.
  const bool surfaced = hull_breaks_surface(model_->vehicle.hull, state_.body.p_W, state_.body.q_WB);
  const bool diverged = state_.status != SimStatus::kOk;
  const bool collided = t.terminate_on_collision && !state_.contact_events.empty();

  info_.reason = EndReason::kNone;
  if (diverged) info_.reason = EndReason::kDiverged;
  else if (success) info_.reason = EndReason::kDocked;
  else if (left) info_.reason = EndReason::kLeftWorkspace;
  else if (surfaced) info_.reason = EndReason::kSurfaced;
  else if (collided) info_.reason = EndReason::kCollision;
  const bool terminated = info_.reason != EndReason::kNone;
  const bool truncated = !terminated && state_.step >= t.max_steps;
  if (truncated) info_.reason = EndReason::kTimeLimit;

  for (std::size_t i = 0; i < actuated_.size(); ++i) {
    const ThrusterDef& th = model_->vehicle.thrusters[actuated_[i]];
    n_norm_[i] = state_.rpm[actuated_[i]] / th.max_rpm;
    thrust_act_[i] = state_.thrust[actuated_[i]];
  }
  RewardInputs in;
  in.nose_rel_S = rel;
  in.yaw = e(2);
  in.pitch = e(1);
  in.nu = nu(*model_, state_);
  in.n_norm = n_norm_;
  in.thrust = thrust_act_;
  in.inside_region = inside;
  in.success = success && !diverged;
  in.left_workspace = (left || surfaced) && !success && !diverged;  // surfacing is leaving the modelled world
  in.mode = mode;
  in.shaping = shaping_reward(t.reward.shaping, phi, shaping_potential(t.reward.shaping, rel, mode), terminated);
  const double r = diverged ? 0.0 : reward(t.reward, in, info_.reward_terms);
  if (diverged)
    for (auto& term : info_.reward_terms) term.value = 0.0;
  return observe(r, terminated, truncated);
}

StepResult DockingEnv::observe(double reward_value, bool terminated, bool truncated) {
  const Mode mode = model_->sim.mode;
  const bool six = mode == Mode::kSixDof;
  const Vec3 rel = nose_rel_S();
  const Vec3 e = euler_from_quat(Quat(frame_.R_WS.transpose() * state_.body.q_WB.toRotationMatrix()));
  const Vec6 n = nu(*model_, state_);
  StepResult out;
  out.obs.reserve(obs_space_.size());
  out.obs.push_back(static_cast<float>(rel.x()));
  out.obs.push_back(static_cast<float>(rel.y()));
  if (six) {
    out.obs.push_back(static_cast<float>(rel.z()));
    out.obs.push_back(static_cast<float>(e(0)));
    out.obs.push_back(static_cast<float>(e(1)));
  }
  out.obs.push_back(static_cast<float>(e(2)));
  out.obs.push_back(static_cast<float>(n(0)));
  out.obs.push_back(static_cast<float>(n(1)));
  if (six) {
    out.obs.push_back(static_cast<float>(n(2)));
    out.obs.push_back(static_cast<float>(n(3)));
    out.obs.push_back(static_cast<float>(n(4)));
  }
  out.obs.push_back(static_cast<float>(n(5)));
  for (std::size_t i : actuated_)
    out.obs.push_back(static_cast<float>(state_.rpm[i] / model_->vehicle.thrusters[i].max_rpm));
  if (sensors_) {
    sensors_->update(state_);
    if (scenario_->task.observe_sonar) sensors_->append_normalised(out.obs);
  }
  for (std::size_t i = 0; i < out.obs.size(); ++i) out.obs[i] = std::clamp(out.obs[i], obs_space_.low[i], obs_space_.high[i]);

  // A diverged step leaves the state at its start (simulator.h): the episode still took it.
  info_.steps = static_cast<int>(state_.step) + (state_.status != SimStatus::kOk ? 1 : 0);
  info_.distance = six ? rel.norm() : std::hypot(rel.x(), rel.y());
  const DockingDef& dock = scenario_->station.docking;
  info_.inside_region = in_docking_region(dock, rel + dock.goal_S, mode);
  info_.inside_capture = dock.capture.contains(rel + dock.goal_S, mode);
  info_.held_steps = success_->held();
  info_.arrival_speed = success_->arrival_speed();
  info_.success = info_.reason == EndReason::kDocked;
  info_.thrust_impulse = state_.thrust_impulse;
  info_.thrust_energy = state_.thrust_energy;
  out.reward = reward_value;
  out.terminated = terminated;
  out.truncated = truncated;
  out.info = info_;
  return out;
}

}  // namespace docksim
