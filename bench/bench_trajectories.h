// Synthetic trajectories for the renderer and video benchmarks: the paper's scenario and four
// 150-row episodes (no simulation inside a benchmark).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "docksim/kinematics.h"
#include "docksim/scene_builder.h"

namespace docksim::bench {

inline const ScenarioDef& scenario() {
  static const ScenarioDef s = load_scenario(std::string(DOCKSIM_SOURCE_DIR) + "/scenarios/paper-2d.yaml");
  return s;
}

// One trajectory per quadrant, a quadratic Bezier from the spawn band into the funnel, 150 rows
// (the paper's episode length); no simulation in the benchmark.
inline std::vector<TrajectoryData> trajectories() {
  const ScenarioDef& s = scenario();
  std::vector<TrajectoryData> out;
  for (const auto& [sx, sy] : {std::pair{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}) {
    TrajectoryData t;
    const Eigen::Vector3d a(7.8 * sx, 7.8 * sy, 2), c(-5.5, 1.5 * sy, 2), b(-2.3, 0, 2);
    for (int k = 0; k < 150; ++k) {
      const double u = k / 149.0;
      const Eigen::Vector3d nose = (1 - u) * (1 - u) * a + 2 * u * (1 - u) * c + u * u * b;
      const Eigen::Vector3d d = 2 * (1 - u) * (c - a) + 2 * u * (b - c);
      const double psi = std::atan2(d.y(), d.x());
      t.t.push_back(0.5 * k);
      t.euler.emplace_back(0, 0, psi);
      t.p_W.push_back(nose - quat_from_euler(0, 0, psi) * s.vehicle.nose_B);
      t.nose_W.push_back(nose);
    }
    t.success = sx < 0 || sy > 0;
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace docksim::bench
