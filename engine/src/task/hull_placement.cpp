#include "docksim/hull_placement.h"

#include <algorithm>

#include "docksim/station_geometry.h"

namespace docksim {

HullPlacement::HullPlacement(const ScenarioDef& s) : frame_(station_frame(s.station)) {
  const HullDef& hull = s.vehicle.hull;
  radius_ = 0.5 * hull.diameter;
  half_axis_ = std::max(0.0, 0.5 * hull.length - radius_);
  center_B_ = hull.center_B;
  if (s.station_mesh_W && s.station.collisions) geometry_ = std::make_unique<StationGeometry>(*s.station_mesh_W, frame_);
}

HullPlacement::~HullPlacement() = default;
HullPlacement::HullPlacement(HullPlacement&&) noexcept = default;
HullPlacement& HullPlacement::operator=(HullPlacement&&) noexcept = default;

bool HullPlacement::overlaps_station(const Vec3& p_W, const Quat& q_WB) const {
  if (!geometry_) return false;
  const Vec3 c_W = p_W + q_WB * center_B_, e_W = q_WB * Vec3(half_axis_, 0.0, 0.0);
  return geometry_->capsule_overlaps(frame_.to_station(c_W - e_W), frame_.to_station(c_W + e_W), radius_);
}

}  // namespace docksim
