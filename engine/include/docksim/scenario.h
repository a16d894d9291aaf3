// docksim — a scenario file: one run's vehicle, station, water, current, task and outputs.
// The format (every key, unit, default) is documented in scenarios/README.md.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "docksim/current.h"
#include "docksim/model.h"
#include "docksim/station.h"
#include "docksim/task.h"
#include "docksim/vehicle.h"

namespace docksim {

struct OutputsDef {
  std::string dir;                  // default run directory (relative to the working directory)
};

struct ScenarioDef {
  std::string file;                 // absolute path of the scenario file
  std::string name;
  std::string description;
  std::uint64_t seed = 0;
  SimDef sim;                       // mode, physics/control steps, water density
  CurrentDef current;
  std::string vehicle_file;         // resolved path
  VehicleDef vehicle;
  StationDef station;
  std::optional<TriangleMesh> station_mesh_W;  // the station mesh, loaded and in the world frame
  TaskDef task;
  OutputsDef outputs;
  std::vector<std::string> warnings;  // non-fatal findings (vehicle, geometry)
};

// Reads and checks a scenario file, the vehicle it names and the station mesh (loaded to check
// it). Throws LoadError "file:line:col: key.path: problem (got X, expected Y)".
ScenarioDef load_scenario(const std::string& path);

// True if the YAML file at path looks like a scenario (has a `vehicle` key) rather than a
// vehicle file. Throws LoadError if it cannot be read.
bool is_scenario_file(const std::string& path);

// The Model a scenario compiles to.
std::shared_ptr<const Model> compile_scenario(const ScenarioDef& s);

}  // namespace docksim
