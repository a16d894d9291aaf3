// Small vehicles embedded as YAML for tests (MuJoCo style: the model next to the test).
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "docksim/vehicle.h"

namespace docksim::test {

inline std::string source_path(const std::string& rel) { return std::string(DOCKSIM_SOURCE_DIR) + "/" + rel; }

inline VehicleDef deepleng() { return load_vehicle(source_path("assets/vehicles/deepleng.yaml")); }

// Writes text to a fresh file under a temp dir of this process (ctest runs tests in parallel
// processes, which must not share file names) and returns its path.
inline std::string write_temp(const std::string& name, const std::string& text) {
  auto dir = std::filesystem::temp_directory_path() / "docksim_tests" / std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  auto p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

inline VehicleDef vehicle_from_yaml(const std::string& name, const std::string& yaml) {
  return load_vehicle(write_temp(name, yaml));
}

// A torpedo without damping: roll oscillates freely on its metacentric height.
inline const char* kUndampedTorpedo = R"(
name: undamped
mass: 50.0
inertia: {ixx: 2.0, iyy: 20.0, izz: 20.0}
center_of_gravity: [0, 0, 0.04]
center_of_buoyancy: [0, 0, -0.01]
volume: 0.05
neutrally_buoyant: true
added_mass: [5, 60, 60, 0.5, 10, 10]
linear_damping: [0, 0, 0, 0, 0, 0]
quadratic_damping: [0, 0, 0, 0, 0, 0]
hull: {length: 2.0, diameter: 0.2}
thrusters:
  - {name: surge, position: [-1, 0, 0], direction: [1, 0, 0], max_rpm: 100, thrust_coefficient: 0.001, max_thrust: 10}
)";

}  // namespace docksim::test
