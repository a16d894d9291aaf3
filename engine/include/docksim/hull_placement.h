// docksim — may the vehicle's hull be placed here? A start pose (docksim simulate --start, a
// spawn) that puts the hull into a solid — the station's walls, a map obstacle, the seabed —
// would begin with the body inside it and Bullet would push it out or through (a hull started
// inside the back plate drove straight through it): such poses are refused (docksim simulate
// --start, DockingEnv::reset_to), and a random spawn that lands in a map obstacle or the seabed
// is drawn again (DockingEnv::reset). Spawn regions are kept away from the station by the scenario
// reader (half a hull length plus its radius from the station's bounds).
// The hull is the capsule of vehicle.h's HullDef along body x; the test is exact against each
// solid's triangles (station_geometry.h), plus "inside the material" for the closed ones (the
// station mesh, boxes, cylinders, obstacle meshes), plus "below the seabed" for a flat seabed.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "docksim/scenario.h"
#include "docksim/types.h"

namespace docksim {

class StationGeometry;

class HullPlacement {
 public:
  // The scenario's collision bodies (collision_meshes): nothing to test (every pose allowed) for
  // a station without a mesh or collisions and a map without obstacles, seabed or collisions.
  explicit HullPlacement(const ScenarioDef& s);
  ~HullPlacement();
  HullPlacement(HullPlacement&&) noexcept;
  HullPlacement& operator=(HullPlacement&&) noexcept;

  // What the hull with its body origin at p_W and attitude q_WB cuts into — "the station's
  // walls", "map obstacle k (map.obstacles[k])" or "the seabed" —, or nullopt in free water.
  std::optional<std::string> solid_at(const Vec3& p_W, const Quat& q_WB) const;
  // The same for the station alone.
  bool overlaps_station(const Vec3& p_W, const Quat& q_WB) const;
  // True if s has a map obstacle or a seabed that collides (what a spawn is tested against):
  // without one, a spawn needs no test and no HullPlacement.
  static bool has_map_solids(const ScenarioDef& s);
  bool map_solid_at(const Vec3& p_W, const Quat& q_WB) const;

 private:
  struct Solid;
  bool cuts(const Solid& s, const Vec3& p_W, const Quat& q_WB) const;
  std::vector<Solid> solids_;  // the station (if any) first
  bool has_station_ = false;
  std::optional<double> seabed_depth_;  // a flat seabed's world z
  StationFrame frame_;
  Vec3 center_B_ = Vec3::Zero();
  double half_axis_ = 0.0, radius_ = 0.0;
};

}  // namespace docksim
