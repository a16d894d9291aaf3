// Shared geometry for the sensing tests: cube meshes and exact ray-box distances.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/Geometry>

#include "docksim/mesh.h"
#include "docksim/occupancy_map.h"

namespace docksim::test {

// Closed, outward-wound 12-triangle mesh of the box lo..hi, rotated by R about its centre.
inline TriangleMesh cube_mesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                              const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  TriangleMesh m;
  const Eigen::Vector3d c = 0.5 * (lo + hi);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d p((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
    m.vertices.push_back(c + R * (p - c));
  }
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    m.triangles.emplace_back(f[0], f[1], f[2]);
    m.triangles.emplace_back(f[0], f[2], f[3]);
  }
  return m;
}

// Distance along the ray o + t d (t >= 0) to the yawed box, or nullopt on a miss; `grow` is
// added to every half extent (negative shrinks).
inline std::optional<double> ray_box_distance(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                              const BoxObstacle& box, double grow = 0.0) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(box.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d o_O = R.transpose() * (o - box.center), d_O = R.transpose() * d;
  const Eigen::Vector3d h = box.half_extents.array() + grow;
  double t_in = 0.0, t_out = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d_O[i]) < 1e-300) {
      if (std::abs(o_O[i]) > h[i]) return std::nullopt;
      continue;
    }
    double t0 = (-h[i] - o_O[i]) / d_O[i], t1 = (h[i] - o_O[i]) / d_O[i];
    if (t0 > t1) std::swap(t0, t1);
    t_in = std::max(t_in, t0);
    t_out = std::min(t_out, t1);
  }
  if (t_in > t_out) return std::nullopt;
  return t_in;
}

// Shell voxel count of an m x m x m block of voxels.
inline long long shell_count(long long m) { return 6 * m * m - 12 * m + 8; }

inline Eigen::AlignedBox3d box3(double lo, double hi) {
  return Eigen::AlignedBox3d(Eigen::Vector3d::Constant(lo), Eigen::Vector3d::Constant(hi));
}

}  // namespace docksim::test
