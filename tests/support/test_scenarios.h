// Scenarios embedded as YAML for tests; paths point into the source tree.
#pragma once

#include <string>

#include "docksim/scenario.h"
#include "test_vehicles.h"

namespace docksim::test {

// A planar scenario around the shipped funnel; `extra` is appended (later keys must be new).
inline std::string scenario_yaml(const std::string& task = "", const std::string& station_extra = "",
                                 const std::string& mode = "planar") {
  return "name: t\nmode: " + mode + "\nseed: 3\n" +
         "time: {control_step: 0.5, physics_step: 0.01, max_steps: 150}\n"
         "vehicle: " + source_path("assets/vehicles/deepleng.yaml") + "\n"
         "station:\n"
         "  pose: {position: [0, 0, 2], yaw: 0}\n"
         "  mesh: {file: " + source_path("assets/stations/funnel_station.obj") + "}\n" + station_extra +
         "task:\n" + (task.empty() ? "  workspace: {x: [-9, 9], y: [-9, 9], z: [-3, 3]}\n" : task);
}

inline ScenarioDef scenario_from_yaml(const std::string& name, const std::string& yaml) {
  return load_scenario(write_temp(name, yaml));
}

}  // namespace docksim::test
