#include <cmath>
#include <numbers>

#include "docksim/env.h"
#include "docksim/kinematics.h"

namespace docksim {

Vec6 spawn_pose_W(const StationFrame& frame, const Vec3& p_S, double yaw_S) {
  const Mat3 R_WB = frame.R_WS * quat_from_euler(0, 0, yaw_S).toRotationMatrix();
  Vec6 eta;
  eta << frame.to_world(p_S), euler_from_quat(Quat(R_WB));
  return eta;
}

Spawn draw_spawn(const SpawnDef& def, const Vec3& goal_S, Mode mode, Rng& rng) {
  Spawn s;
  switch (def.type) {
    case SpawnType::kFixed:
      s.p_S = def.position_S;
      s.yaw_S = def.yaw + def.yaw_noise * standard_normal(rng);
      return s;
    case SpawnType::kBand: {
      const double ax = uniform(rng, def.band_min, def.band_max), ay = uniform(rng, def.band_min, def.band_max);
      const double sx = uniform01(rng) < 0.5 ? -1.0 : 1.0, sy = uniform01(rng) < 0.5 ? -1.0 : 1.0;
      s.p_S = Vec3(goal_S.x() + sx * ax, goal_S.y() + sy * ay, goal_S.z());
      break;
    }
    case SpawnType::kUniformRing: {
      const double u = uniform01(rng);  // area-uniform radius
      const double r = std::sqrt(def.ring_min * def.ring_min + u * (def.ring_max * def.ring_max - def.ring_min * def.ring_min));
      const double th = uniform(rng, -std::numbers::pi, std::numbers::pi);
      s.p_S = Vec3(goal_S.x() + r * std::cos(th), goal_S.y() + r * std::sin(th), goal_S.z());
      break;
    }
  }
  if (mode == Mode::kSixDof) s.p_S.z() += uniform(rng, def.depth_min, def.depth_max);
  const Vec3 to_goal = goal_S - s.p_S;
  s.yaw_S = std::atan2(to_goal.y(), to_goal.x()) + def.yaw_noise * standard_normal(rng);
  return s;
}

}  // namespace docksim
