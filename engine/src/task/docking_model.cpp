#include "docksim/docking_model.h"

#include <numbers>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "docksim/contact_quality.h"
#include "docksim/hull_placement.h"
#include "docksim/reward.h"
#include "docksim/sensor_def.h"

namespace docksim {

namespace {

constexpr float kPi = static_cast<float>(std::numbers::pi);
constexpr float kMaxSpeed = 5.0f, kMaxRate = 5.0f, kMargin = 2.0f;

void add(Box& b, const std::string& name, float lo, float hi) {
  b.names.push_back(name);
  b.low.push_back(lo);
  b.high.push_back(hi);
}

}  // namespace

DockingModel::DockingModel() = default;
DockingModel::~DockingModel() = default;

const HullPlacement& DockingModel::placement() const {
  std::call_once(placement_once_, [this] { placement_ = std::make_unique<HullPlacement>(*scenario); });
  return *placement_;
}

std::shared_ptr<const DockingModel> compile_docking_model(std::shared_ptr<const ScenarioDef> scenario) {
  auto m = std::make_shared<DockingModel>();
  m->scenario = std::move(scenario);
  const ScenarioDef& s = *m->scenario;
  m->physics = compile_scenario(s);
  m->frame = station_frame(s.station);
  const VehicleDef& v = m->physics->vehicle;
  const TaskDef& t = s.task;
  if (t.actuated.empty()) {
    for (std::size_t i = 0; i < v.thrusters.size(); ++i) m->actuated.push_back(i);
  } else {
    for (const auto& name : t.actuated)
      for (std::size_t i = 0; i < v.thrusters.size(); ++i)
        if (v.thrusters[i].name == name) m->actuated.push_back(i);
  }
  Box& obs = m->observation_space;
  const bool six = m->physics->sim.mode == Mode::kSixDof;
  const Vec3 goal = s.station.docking.goal_S;
  const char* axes[3] = {"x", "y", "z"};
  for (int i = 0; i < (six ? 3 : 2); ++i)
    add(obs, axes[i], static_cast<float>(t.workspace_min_S(i) - goal(i)) - kMargin,
        static_cast<float>(t.workspace_max_S(i) - goal(i)) + kMargin);
  if (six) {
    add(obs, "phi", -kPi, kPi);
    add(obs, "theta", -kPi / 2, kPi / 2);
  }
  add(obs, "psi", -kPi, kPi);
  for (const char* n : {"u", "v"}) add(obs, n, -kMaxSpeed, kMaxSpeed);
  if (six) {
    add(obs, "w", -kMaxSpeed, kMaxSpeed);
    add(obs, "p", -kMaxRate, kMaxRate);
    add(obs, "q", -kMaxRate, kMaxRate);
  }
  add(obs, "r", -kMaxRate, kMaxRate);
  for (std::size_t i : m->actuated) {
    add(obs, "n_" + v.thrusters[i].name, -1.0f, 1.0f);
    add(m->action_space, v.thrusters[i].name, -1.0f, 1.0f);
  }
  if (t.observe_sonar && s.sensors.empty())
    throw std::invalid_argument("task.observe_sonar is true but the scenario has no sensors");
  if (!s.sensors.empty()) {
    const OccupancyMap map = scenario_map(s);  // built once per loaded scenario, shared
    m->sonars.reserve(s.sensors.size());
    for (const SensorDef& d : s.sensors) m->sonars.emplace_back(d.sonar, map);
  }
  if (t.observe_sonar)
    for (const SensorDef& d : s.sensors) {
      for (int b = 0; b < d.sonar.beams; ++b)
        add(obs, d.name + "_beam" + beam_index_text(b, d.sonar.beams), 0.0f, 1.0f);
    }
  if (t.reward.type == RewardType::kContinuous && t.reward.w_thrust.size() != m->actuated.size() &&
      t.reward.w_thrust.size() != 1)
    throw LoadError({s.file, 0, 0}, "task.reward.w_thrust",
                    fmt::format("expected one weight per actuated thruster (got {}, expected {})",
                                t.reward.w_thrust.size(), m->actuated.size()));
  m->reward_terms = reward_terms(t.reward, m->physics->sim.mode);
  m->classifier = std::make_unique<const ContactClassifier>(s);
  return m;
}

}  // namespace docksim
