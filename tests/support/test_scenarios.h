// Scenarios embedded as YAML for tests; paths point into the source tree.
#pragma once

#include <string>

#include "docksim/scenario.h"
#include "test_vehicles.h"

namespace docksim::test {

// The shipped funnel's capture volume (its bore), as the shipped scenarios declare it.
inline constexpr const char* kBoreCapture =
    "  docking: {capture_volume: {shape: cylinder, radius: 0.16, x_range: [-1.8, 0.0]}}\n";

// A planar scenario around the shipped funnel; `extra` is appended (later keys must be new).
// station_extra replaces the default docking section (kBoreCapture).
inline std::string scenario_yaml(const std::string& task = "", const std::string& station_extra = "",
                                 const std::string& mode = "planar") {
  return "name: t\nmode: " + mode + "\nseed: 3\n" +
         "time: {control_step: 0.5, physics_step: 0.01, max_steps: 150}\n"
         "vehicle: " + source_path("assets/vehicles/deepleng.yaml") + "\n"
         "station:\n"
         "  pose: {position: [0, 0, 2], yaw: 0}\n"
         "  mesh: {file: " + source_path("assets/stations/funnel_station.obj") + "}\n" +
         (station_extra.empty() ? std::string(kBoreCapture) : station_extra) +
         "task:\n" + (task.empty() ? "  workspace: {x: [-9, 9], y: [-9, 9], z: [-3, 3]}\n" : task);
}

inline ScenarioDef scenario_from_yaml(const std::string& name, const std::string& yaml) {
  return load_scenario(write_temp(name, yaml));
}

}  // namespace docksim::test
