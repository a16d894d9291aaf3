// docksim — queries against the station mesh in the station frame S: rays, lateral enclosure
// (is a point inside the funnel?), and overlap of the capture volume with the walls.
// Used when a scenario is checked (capture volume) and at contact onsets (where on the station
// a contact was); never inside a physics substep.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "docksim/mesh.h"
#include "docksim/station.h"

namespace docksim {

class StationGeometry {
 public:
  // mesh_W: the station mesh in the world; frame: the station frame (the mesh is moved into S).
  StationGeometry(const TriangleMesh& mesh_W, const StationFrame& frame);

  const Eigen::AlignedBox3d& bounds_S() const { return bounds_S_; }
  std::size_t size() const { return tris_.size(); }
  const std::array<Vec3, 3>& triangle_S(std::size_t i) const { return tris_[i]; }

  // Number of triangles the ray o + t d (t > 0) crosses.
  int crossings(const Vec3& o_S, const Vec3& d_S) const;
  // True if the rays from p along +y_S, -y_S, +z_S and -z_S all hit the mesh: p is enclosed
  // laterally, as a point inside a tube, a cone or a garage is and a point beside them is not.
  bool enclosed(const Vec3& p_S) const;
  // True if p lies inside the solid material of a closed mesh (an odd number of crossings along
  // at least two of three skew rays).
  bool inside_material(const Vec3& p_S) const;
  // The first triangle that overlaps the capture volume shrunk by eps on every side (touching
  // the walls within eps is allowed), or nullopt. Exact: the triangle is clipped to the volume's
  // x range and, for a cylinder, the distance of the clipped polygon from the axis is compared
  // with the radius; for a box, clipped to all six faces.
  std::optional<std::size_t> capture_overlap(const CaptureVolumeDef& c, double eps) const;
  // True if a capsule (the segment a-b, radius r) cuts a triangle of the mesh (comes closer than
  // r to it) or lies inside the material of a closed mesh: a hull placed there would start inside
  // the station.
  bool capsule_overlaps(const Vec3& a_S, const Vec3& b_S, double r) const;
  // The triangles only (for an open surface such as a seabed).
  bool capsule_cuts(const Vec3& a_S, const Vec3& b_S, double r) const;

 private:
  bool hits_at_x(const Vec3& o_S, const Vec3& d_S) const;  // an axis-aligned ray with d_S.x() == 0

  std::vector<std::array<Vec3, 3>> tris_;
  std::vector<Eigen::AlignedBox3d> boxes_;
  Eigen::AlignedBox3d bounds_S_;
  // Triangles by x: bin k holds every triangle whose x range meets [x0 + k w, x0 + (k + 1) w].
  double bin_x0_ = 0.0, bin_w_ = 1.0;
  std::vector<std::vector<std::uint32_t>> bins_;
};

}  // namespace docksim
