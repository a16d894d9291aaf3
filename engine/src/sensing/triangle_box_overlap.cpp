#include "triangle_box_overlap.h"

#include <algorithm>
#include <cmath>

namespace docksim::sensing {

namespace {

// Do the projections of the triangle (p0, p1, p2) and of the box (radius rad) onto one axis
// fail to overlap?
bool separated(double p0, double p1, double p2, double rad) {
  return std::min({p0, p1, p2}) > rad || std::max({p0, p1, p2}) < -rad;
}

}  // namespace

bool triangle_box_overlap(const Eigen::Vector3d& center, const Eigen::Vector3d& half,
                          const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  // Triangle relative to the box centre.
  const Eigen::Vector3d v[3] = {a - center, b - center, c - center};

  // 1. Box normals: the triangle's bounding box against the box.
  for (int i = 0; i < 3; ++i) {
    if (separated(v[0][i], v[1][i], v[2][i], half[i])) return false;
  }

  // 2. Edge x box-normal axes: axis = e_i x e (e_i a unit box axis).
  const Eigen::Vector3d edges[3] = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
  for (const Eigen::Vector3d& e : edges) {
    const Eigen::Vector3d axes[3] = {{0.0, -e.z(), e.y()}, {e.z(), 0.0, -e.x()}, {-e.y(), e.x(), 0.0}};
    for (const Eigen::Vector3d& axis : axes) {
      const double rad = half.dot(axis.cwiseAbs());
      if (separated(axis.dot(v[0]), axis.dot(v[1]), axis.dot(v[2]), rad)) return false;
    }
  }

  // 3. Triangle normal: the box must straddle the triangle's plane.
  const Eigen::Vector3d n = edges[0].cross(edges[1]);
  return std::abs(n.dot(v[0])) <= half.dot(n.cwiseAbs());
}

}  // namespace docksim::sensing
