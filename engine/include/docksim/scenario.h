// docksim — a scenario file: one run's vehicle, station, water, current, task and outputs.
// The format (every key, unit, default) is documented in scenarios/README.md.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "docksim/current.h"
#include "docksim/model.h"
#include "docksim/occupancy_map.h"
#include "docksim/sensor_def.h"
#include "docksim/station.h"
#include "docksim/task.h"
#include "docksim/vehicle.h"

namespace docksim {

struct OutputsDef {
  std::string dir;                  // default run directory (relative to the working directory)
};

// Occupancy maps built from scenarios (engine/src/scenario/scenario_map.cpp).
class MapCache;
std::shared_ptr<MapCache> make_map_cache();

// A scenario's `coefficients:` (scenarios/README.md "Coefficients"): scale factors on the vehicle
// file's added mass and damping, each drawn uniformly from [min, max] per episode (domain
// randomisation; min == max: fixed). The Model keeps the vehicle file's coefficients, so the
// controllers built on it (baseline, observer) do not know the episode's.
struct CoefficientsDef {
  std::pair<double, double> added_mass{1.0, 1.0};
  std::pair<double, double> damping{1.0, 1.0};
  bool scaled() const { return added_mass != std::pair{1.0, 1.0} || damping != std::pair{1.0, 1.0}; }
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
  CoefficientsDef coefficients;     // per-episode scale factors on its added mass and damping
  StationDef station;
  std::optional<TriangleMesh> station_mesh_W;  // the station mesh, loaded and in the world frame
  TaskDef task;
  OutputsDef outputs;
  std::vector<std::string> warnings;  // non-fatal findings (vehicle, geometry)

  // Sensing (scenarios/README.md, "Occupancy map and sonar").
  MapSceneDef map_scene;            // what the occupancy map holds, world frame: the station mesh
                                    // (always), seabed, obstacles; bounds and resolution resolved
  std::vector<TriangleMesh> obstacle_meshes_W;  // map.obstacles as triangle meshes, world frame
                                    // (boxes and cylinders triangulated), in the file's order
  std::optional<TriangleMesh> seabed_mesh_W;  // the seabed as a collision mesh, world frame (a
                                    // flat seabed: a rectangle 100 m beyond the map bounds)
  bool map_collisions = true;       // map.collisions: obstacles and seabed are static collision bodies
  std::vector<SensorDef> sensors;   // the vehicle file's sensors, then the scenario's; a scenario
                                    // sensor named like a vehicle sensor replaces it in place
  std::shared_ptr<MapCache> map_cache = make_map_cache();  // shared by copies: see scenario_map
};

// Reads and checks a scenario file, the vehicle it names and the station mesh (loaded to check
// it). Throws LoadError "file:line:col: key.path: problem (got X, expected Y)".
ScenarioDef load_scenario(const std::string& path);

// One change to a scenario file made before it is read and checked: a dotted key path
// ("time.max_steps", "task.spawn.type"; an integer picks a list element: "sensors.0.max_range")
// and the new value as YAML text ("200", "[0.3, 0, 0]", "fixed"). Missing maps on the path are
// created. Every override is applied in order, then the file is checked as load_scenario does,
// so a bad value gets the usual LoadError, at the line of the key it replaced and naming the
// override (engine/src/scenario/scenario_overrides.cpp).
struct ScenarioOverride {
  std::string key;
  std::string value;
};
ScenarioDef load_scenario(const std::string& path, const std::vector<ScenarioOverride>& overrides);

// Where two scenario files differ: the dotted key paths ("name", "task.reward.shaping") at which
// their YAML differs, maps compared key by key (a key in one file only is a difference), anything
// else by its text; comments, formatting and key order are not differences. Relative file paths
// are compared as written: meaningful for two files in one directory. The vehicle, mesh and map
// files the scenarios name are not opened. Empty: the same YAML. Throws LoadError if a file cannot
// be read or parsed.
std::vector<std::string> scenario_differences(const std::string& a, const std::string& b);

// True if the YAML file at path looks like a scenario (has a `vehicle` key) rather than a
// vehicle file. Throws LoadError if it cannot be read.
bool is_scenario_file(const std::string& path);

// The static collision meshes of a scenario, in the world frame: the station mesh (if
// station.collisions), then the obstacles and the seabed (if map.collisions).
std::vector<TriangleMesh> collision_meshes(const ScenarioDef& s);
// The Model a scenario compiles to, with collision_meshes(s).
std::shared_ptr<const Model> compile_scenario(const ScenarioDef& s);

// The occupancy map of s.map_scene. Built on the first call (0.05-1 s for the shipped scenarios)
// and kept in s.map_cache, which every copy of s shares: all environments made from one loaded
// scenario use one map, built once, never inside a step. Thread-safe (a second caller waits for
// the build). The cache is keyed by the content of map_scene, so a copy whose map_scene was
// edited gets its own map. Throws std::invalid_argument or LoadError (OccupancyMap's checks).
OccupancyMap scenario_map(const ScenarioDef& s);

}  // namespace docksim
