// docksim — may the vehicle's hull be placed here? A start pose (docksim simulate --start, a
// spawn) that puts the hull into the station's walls would begin with the body inside a solid
// and Bullet would push it out or through (a hull started inside the back plate drove straight
// through it): such poses are refused (docksim simulate --start, DockingEnv::reset_to). Spawn
// regions are kept further away by the scenario reader (half a hull length plus its radius from
// the station's bounds).
// The hull is the capsule of vehicle.h's HullDef along body x; the test is exact against the
// station mesh's triangles (station_geometry.h), plus "inside the material" for closed meshes.
#pragma once

#include <memory>

#include "docksim/scenario.h"
#include "docksim/types.h"

namespace docksim {

class StationGeometry;

class HullPlacement {
 public:
  // Nothing to test (every pose allowed) if the scenario's station has no mesh or no collisions.
  explicit HullPlacement(const ScenarioDef& s);
  ~HullPlacement();
  HullPlacement(HullPlacement&&) noexcept;
  HullPlacement& operator=(HullPlacement&&) noexcept;

  // True if the hull with its body origin at p_W and attitude q_WB cuts into the station.
  bool overlaps_station(const Vec3& p_W, const Quat& q_WB) const;

 private:
  std::unique_ptr<StationGeometry> geometry_;
  StationFrame frame_;
  Vec3 center_B_ = Vec3::Zero();
  double half_axis_ = 0.0, radius_ = 0.0;
};

}  // namespace docksim
