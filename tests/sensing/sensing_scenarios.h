// Scenario files with a `map` and `sensors`, embedded as YAML for the sensing integration tests.
#pragma once

#include <memory>
#include <string>

#include "docksim/error.h"
#include "docksim/scenario.h"
#include "support/test_scenarios.h"

namespace docksim::test {

// The funnel at (0, 0, 2), workspace +-9 m (z +-3 in S), a fixed start at `start` (in S) heading
// +x. `task_extra` lines go into `task:`; `rest` (map, sensors) follows at the root.
inline std::string sensing_yaml(const std::string& rest, const std::string& mode = "planar",
                                const std::string& start = "[-7, 0, 0]", const std::string& task_extra = "") {
  return "name: t\nmode: " + mode + "\nseed: 3\n"
         "time: {control_step: 0.5, physics_step: 0.01, max_steps: 150}\n"
         "vehicle: " + source_path("assets/vehicles/deepleng.yaml") + "\n"
         "station:\n"
         "  pose: {position: [0, 0, 2], yaw: 0}\n"
         "  mesh: {file: " + source_path("assets/stations/funnel_station.obj") + "}\n" + kBoreCapture +
         "task:\n"
         "  workspace: {x: [-9, 9], y: [-9, 9], z: [-3, 3]}\n"
         "  spawn: {type: fixed, position: " + start + ", yaw: 0}\n"
         "  reward: {w_thrust: [2.0]}\n" + task_extra + rest;
}

inline std::shared_ptr<const ScenarioDef> sensing_scenario(const std::string& name, const std::string& yaml) {
  return std::make_shared<const ScenarioDef>(scenario_from_yaml(name, yaml));
}

// "line:col" of the first occurrence of needle in text (1-based), pointing at needle[offset].
inline std::string where_in(const std::string& text, const std::string& needle, std::size_t offset = 0) {
  const std::size_t p = text.find(needle);
  if (p == std::string::npos) return "(not found: " + needle + ")";
  const std::size_t at = p + offset;
  const std::size_t line_start = text.rfind('\n', at == 0 ? 0 : at - 1);
  int line = 1;
  for (std::size_t i = 0; i < at; ++i) line += text[i] == '\n';
  const std::size_t col = at - (line_start == std::string::npos ? 0 : line_start + 1) + 1;
  return std::to_string(line) + ":" + std::to_string(col);
}

inline std::string load_error(const std::string& name, const std::string& yaml) {
  try {
    scenario_from_yaml(name, yaml);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace docksim::test
