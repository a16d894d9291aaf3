#include "docksim/env.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "docksim/free_surface.h"
#include "docksim/hull_placement.h"
#include "docksim/kinematics.h"
#include "docksim/random.h"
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

DockingEnv::DockingEnv(std::shared_ptr<const ScenarioDef> scenario)
    : DockingEnv(compile_docking_model(std::move(scenario))) {}

DockingEnv::DockingEnv(std::shared_ptr<const DockingModel> model)
    : m_(std::move(model)), model_(m_->physics), sim_(std::make_unique<Simulator>(model_)) {
  commands_.assign(model_->vehicle.thrusters.size(), 0.0);
  n_norm_.assign(m_->actuated.size(), 0.0);
  thrust_act_.assign(m_->actuated.size(), 0.0);
  info_.reward_terms = m_->reward_terms;
  success_ = std::make_unique<SuccessTracker>();
  if (!m_->sonars.empty()) sensors_ = std::make_unique<EnvSensors>(m_->sonars);
  rng_.seed(derive_seed(m_->scenario->seed, SeedStream::kSpawns));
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
  return m_->frame.to_station(nose_W) - m_->scenario->station.docking.goal_S;
}

StepResult DockingEnv::reset(std::optional<std::uint64_t> seed) {
  if (seed) rng_.seed(derive_seed(*seed, SeedStream::kSpawns));
  // (The scenario reader keeps every spawn region at least half a hull length plus its radius
  // from the station's bounds, so a drawn start never cuts into the station.) A start whose hull
  // cuts a map obstacle or the seabed is drawn again: spawns are uniform over the free part of
  // the region (no draw is repeated in a map without solids, so those runs are unchanged).
  // A curriculum's start scale (set_start_scale) moves the start toward the goal along its bearing;
  // such a start may cut the station, so it is tested against every solid, not only the map's.
  const Vec3& goal = m_->scenario->station.docking.goal_S;
  const bool scaled = start_scale_ != 1.0;
  auto draw = [&] {
    Spawn s = draw_spawn(m_->scenario->task.spawn, goal, model_->sim.mode, rng_);
    if (scaled) s.p_S = goal + start_scale_ * (s.p_S - goal);
    return s;
  };
  Spawn sp = draw();
  if (scaled || HullPlacement::has_map_solids(*m_->scenario)) {
    const HullPlacement& placement = m_->placement();
    auto blocked = [&](const Spawn& s) {
      const Vec3 p_W = m_->frame.to_world(s.p_S);
      const Quat q_WB = spawn_attitude(s.yaw_S);
      return scaled ? placement.solid_at(p_W, q_WB).has_value() : placement.map_solid_at(p_W, q_WB);
    };
    constexpr int kMaxDraws = 1000;
    for (int draws = 1; blocked(sp); ++draws) {
      if (draws == kMaxDraws)
        throw std::invalid_argument(fmt::format(
            "{}: task.spawn: {} starts drawn from the spawn region{} in a row put the vehicle's hull into {} (the "
            "last at ({:g}, {:g}, {:g}) m in the station frame, in {}): {}", m_->scenario->file, kMaxDraws,
            scaled ? fmt::format(" at {:g} of its distance from the goal (a start-distance curriculum)", start_scale_) : "",
            scaled ? "a solid" : "a map obstacle or the seabed", sp.p_S.x(), sp.p_S.y(), sp.p_S.z(),
            placement.solid_at(m_->frame.to_world(sp.p_S), spawn_attitude(sp.yaw_S)).value_or("a solid"),
            scaled ? "start the curriculum farther out (train.curriculum_start)" : "move the region into free water"));
      sp = draw();
    }
  }
  return start(sp.p_S, sp.yaw_S, rng_());
}

bool DockingEnv::set_start_scale(double f) {
  if (!(f > 0.0 && f <= 1.0))
    throw std::invalid_argument(fmt::format("start scale must be in (0, 1] (got {:g})", f));
  start_scale_ = f;
  return true;
}

Quat DockingEnv::spawn_attitude(double yaw_S) const {
  return Quat(m_->frame.R_WS * quat_from_euler(0, 0, yaw_S).toRotationMatrix());
}

StepResult DockingEnv::reset_to(const Vec3& p_S, double yaw_S, std::uint64_t current_seed) {
  // (The model builds its start tests on the first given start: reset() never needs them.)
  const HullPlacement& placement = m_->placement();
  const Quat q_WB = spawn_attitude(yaw_S);
  const Vec3 p_W = m_->frame.to_world(p_S);
  if (const auto solid = placement.solid_at(p_W, q_WB))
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
  // The episode's coefficients from their own stream of the episode seed: the starts, the current
  // and the noise are those of the same scenario without `coefficients:`.
  const CoefficientsDef& c = m_->scenario->coefficients;
  CoefficientScale scale;
  if (c.scaled()) {
    Rng rng(derive_seed(current_seed, SeedStream::kCoefficients));
    auto draw = [&](const std::pair<double, double>& r) { return r.first == r.second ? r.first : uniform(rng, r.first, r.second); };
    scale.added_mass = draw(c.added_mass);
    scale.damping = draw(c.damping);
  }
  state_ = sim_->reset(spawn_pose_W(m_->frame, p_S, yaw_S), Vec6::Zero(), current_seed, scale);
  success_->reset();
  info_.contact = ContactQuality{};
  info_.reason = EndReason::kNone;  // (not by step == 0 in observe: a first step can diverge)
  for (auto& term : info_.reward_terms) term.value = 0.0;
  if (sensors_) sensors_->reset(derive_seed(current_seed, SeedStream::kRangeNoise));
  return observe(0.0, false, false);
}

StepResult DockingEnv::step(std::span<const double> action) {
  if (action.size() != m_->actuated.size())
    throw std::invalid_argument(fmt::format("expected an action of {} values (got {})", m_->actuated.size(), action.size()));
  for (std::size_t i = 0; i < action.size(); ++i) {
    if (!std::isfinite(action[i]))
      throw std::invalid_argument(fmt::format("action[{}] ('{}') is not finite (got {})", i,
                                              m_->action_space.names[i], action[i]));
    commands_[m_->actuated[i]] = std::clamp(action[i], -1.0, 1.0);
  }
  const double phi = shaping_potential(m_->scenario->task.reward.shaping, nose_rel_S(), model_->sim.mode);
  sim_->step(state_, commands_);
  accumulate(info_.contact, state_, *m_->classifier);

  const TaskDef& t = m_->scenario->task;
  const Mode mode = model_->sim.mode;
  const DockingDef& dock = m_->scenario->station.docking;
  const Vec3 rel = nose_rel_S();
  const Vec3 goal = dock.goal_S;
  const Vec3 e = euler_from_quat(Quat(m_->frame.R_WS.transpose() * state_.body.q_WB.toRotationMatrix()));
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

  for (std::size_t i = 0; i < m_->actuated.size(); ++i) {
    const ThrusterDef& th = model_->vehicle.thrusters[m_->actuated[i]];
    n_norm_[i] = state_.rpm[m_->actuated[i]] / th.max_rpm;
    thrust_act_[i] = state_.thrust[m_->actuated[i]];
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
  const Vec3 e = euler_from_quat(Quat(m_->frame.R_WS.transpose() * state_.body.q_WB.toRotationMatrix()));
  const Vec6 n = nu(*model_, state_);
  StepResult out;
  out.obs.reserve(m_->observation_space.size());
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
  for (std::size_t i : m_->actuated)
    out.obs.push_back(static_cast<float>(state_.rpm[i] / model_->vehicle.thrusters[i].max_rpm));
  if (sensors_) {
    sensors_->update(state_);
    if (m_->scenario->task.observe_sonar) sensors_->append_normalised(out.obs);
  }
  for (std::size_t i = 0; i < out.obs.size(); ++i) out.obs[i] = std::clamp(out.obs[i], m_->observation_space.low[i], m_->observation_space.high[i]);

  // A diverged step leaves the state at its start (simulator.h): the episode still took it.
  info_.steps = static_cast<int>(state_.step) + (state_.status != SimStatus::kOk ? 1 : 0);
  info_.distance = six ? rel.norm() : std::hypot(rel.x(), rel.y());
  const DockingDef& dock = m_->scenario->station.docking;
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
