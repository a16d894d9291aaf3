// docksim — DockingModel: everything constant about a docking task, compiled once from a scenario
// and shared read-only by every DockingEnv made from it (MuJoCo's mjModel, at the task's level):
// the scenario's definitions as read (task, station, sensors, map: `scenario`), the compiled
// physics Model, the station frame, the actuated thrusters, the observation and action spaces,
// the reward's terms, the contact classifier, the start tests and the resolved sensors (one Sonar
// per sensor on the scenario's shared occupancy map). A DockingEnv holds only what changes in an
// episode: its simulator and state, RNG, held scans and success counter.
//
// Why beside Model (model.h) rather than inside it: Model sits below physics and the simulator,
// which need the vehicle, current, time steps and collision meshes only; the task, sensors and
// map are defined above them (task.h, sensor_def.h, occupancy_map.h), so the task-level model
// holds the physics one. Thread safety: every member is immutable after compile_docking_model
// except the start tests, built on first use under a once-flag.
#pragma once

#include <memory>
#include <mutex>
#include <vector>

#include "docksim/env_api.h"
#include "docksim/model.h"
#include "docksim/scenario.h"
#include "docksim/sonar.h"
#include "docksim/station.h"

namespace docksim {

class ContactClassifier;  // contact_quality.h
class HullPlacement;      // hull_placement.h

struct DockingModel {
  std::shared_ptr<const ScenarioDef> scenario;  // the definitions as read and checked
  std::shared_ptr<const Model> physics;         // compile_scenario(*scenario)
  StationFrame frame;                           // station_frame(scenario->station)
  std::vector<std::size_t> actuated;            // task.actuated as thruster indices, in action order
  Box observation_space, action_space;          // env.h documents them
  std::vector<RewardTerm> reward_terms;         // the reward's components, values 0
  std::unique_ptr<const ContactClassifier> classifier;
  std::vector<Sonar> sonars;                    // scenario->sensors in order

  DockingModel();
  ~DockingModel();
  DockingModel(const DockingModel&) = delete;
  DockingModel& operator=(const DockingModel&) = delete;

  // The tests of start poses against the station, map obstacles and seabed (hull_placement.h):
  // built on first use (a run without map solids and given starts never needs them).
  const HullPlacement& placement() const;

 private:
  mutable std::once_flag placement_once_;
  mutable std::unique_ptr<HullPlacement> placement_;
};

// Compiles a scenario's task (throws std::invalid_argument or LoadError naming the key for a
// task the scenario cannot run: observe_sonar without sensors, a w_thrust list of another length).
std::shared_ptr<const DockingModel> compile_docking_model(std::shared_ptr<const ScenarioDef> scenario);

}  // namespace docksim
