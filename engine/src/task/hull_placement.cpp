#include "docksim/hull_placement.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "docksim/station_geometry.h"

namespace docksim {

struct HullPlacement::Solid {
  std::string what;
  std::unique_ptr<StationGeometry> geometry;
  bool closed = true;  // "inside the material" is meaningful (a closed surface)
};

HullPlacement::HullPlacement(const ScenarioDef& s) : frame_(station_frame(s.station)) {
  const HullDef& hull = s.vehicle.hull;
  radius_ = 0.5 * hull.diameter;
  half_axis_ = std::max(0.0, 0.5 * hull.length - radius_);
  center_B_ = hull.center_B;
  if (s.station_mesh_W && s.station.collisions) {
    solids_.push_back({"the station's walls", std::make_unique<StationGeometry>(*s.station_mesh_W, frame_), true});
    has_station_ = true;
  }
  if (!has_map_solids(s)) return;
  for (std::size_t k = 0; k < s.obstacle_meshes_W.size(); ++k)
    solids_.push_back({fmt::format("map obstacle {} (map.obstacles[{}])", k, k),
                       std::make_unique<StationGeometry>(s.obstacle_meshes_W[k], frame_), true});
  if (s.seabed_mesh_W) {
    solids_.push_back({"the seabed", std::make_unique<StationGeometry>(*s.seabed_mesh_W, frame_), false});
    seabed_depth_ = s.map_scene.seabed_depth;
  }
}

HullPlacement::~HullPlacement() = default;
HullPlacement::HullPlacement(HullPlacement&&) noexcept = default;
HullPlacement& HullPlacement::operator=(HullPlacement&&) noexcept = default;

bool HullPlacement::cuts(const Solid& s, const Vec3& p_W, const Quat& q_WB) const {
  const Vec3 c_W = p_W + q_WB * center_B_, e_W = q_WB * Vec3(half_axis_, 0.0, 0.0);
  if (!s.closed) {  // the seabed: its triangles, and for a flat one the whole half-space below
    if (seabed_depth_ && std::abs(e_W.z()) + radius_ + c_W.z() >= *seabed_depth_) return true;
    return s.geometry->capsule_cuts(frame_.to_station(c_W - e_W), frame_.to_station(c_W + e_W), radius_);
  }
  return s.geometry->capsule_overlaps(frame_.to_station(c_W - e_W), frame_.to_station(c_W + e_W), radius_);
}

std::optional<std::string> HullPlacement::solid_at(const Vec3& p_W, const Quat& q_WB) const {
  for (const Solid& s : solids_)
    if (cuts(s, p_W, q_WB)) return s.what;
  return std::nullopt;
}

bool HullPlacement::overlaps_station(const Vec3& p_W, const Quat& q_WB) const {
  return has_station_ && cuts(solids_.front(), p_W, q_WB);
}

bool HullPlacement::has_map_solids(const ScenarioDef& s) {
  return s.map_collisions && (!s.obstacle_meshes_W.empty() || s.seabed_mesh_W);
}

bool HullPlacement::map_solid_at(const Vec3& p_W, const Quat& q_WB) const {
  for (std::size_t i = has_station_ ? 1 : 0; i < solids_.size(); ++i)
    if (cuts(solids_[i], p_W, q_WB)) return true;
  return false;
}

}  // namespace docksim
