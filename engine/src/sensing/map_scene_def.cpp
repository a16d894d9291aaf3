#include "map_scene_def.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "input_error.h"
#include "voxel_grid.h"

namespace docksim {

MapSceneDef default_map_scene_def() { return MapSceneDef{}; }

namespace sensing {

namespace {

std::string vector_text(const Eigen::Vector3d& v) {
  return "[" + number_text(v.x()) + ", " + number_text(v.y()) + ", " + number_text(v.z()) + "]";
}

class Checker {
 public:
  explicit Checker(const MapSceneDef& def) : def_(def) {}

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw_input_error(def_.where, def_.key_path + key, problem);
  }
  void positive(const std::string& key, double x) const {
    if (!std::isfinite(x) || x <= 0.0) fail(key, "must be finite and > 0 (got " + number_text(x) + ")");
  }
  void finite(const std::string& key, double x) const {
    if (!std::isfinite(x)) fail(key, "must be finite (got " + number_text(x) + ")");
  }
  void finite(const std::string& key, const Eigen::Vector3d& v) const {
    if (!v.allFinite()) fail(key, "must be finite (got " + vector_text(v) + ")");
  }
  void mesh(const std::string& key, const TriangleMesh& m) const {
    if (m.triangles.empty()) {
      fail(key, "mesh has no faces (got 0 triangles and " + std::to_string(m.vertices.size()) +
                    " vertices, expected at least 1 triangle)");
    }
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
      if (!m.vertices[i].allFinite()) {
        fail(key, "vertex " + std::to_string(i) + " is not finite (got " + vector_text(m.vertices[i]) + ")");
      }
    }
    const auto n = static_cast<long long>(m.vertices.size());
    for (std::size_t i = 0; i < m.triangles.size(); ++i) {
      const Eigen::Vector3i& t = m.triangles[i];
      if (t.minCoeff() < 0 || t.maxCoeff() >= n) {
        fail(key, "triangle " + std::to_string(i) + " indexes a vertex out of range (got [" +
                      std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " + std::to_string(t[2]) +
                      "], expected 0.." + std::to_string(n - 1) + ")");
      }
    }
    guard(key, 3.0 * m.area() / (def_.resolution * def_.resolution));
  }
  void guard(const std::string& key, double voxels) const {
    if (voxels > kMaxCandidateVoxels) {
      char counts[64];
      std::snprintf(counts, sizeof counts, "%.0f voxels at resolution ", voxels);
      char limit[32];
      std::snprintf(limit, sizeof limit, "%.0f", kMaxCandidateVoxels);
      fail(key, "needs about " + std::string(counts) + number_text(def_.resolution) + " m (at most " + limit +
                    "): use a coarser resolution or smaller bounds");
    }
  }

 private:
  const MapSceneDef& def_;
};

}  // namespace

void validate_map_scene_def(const MapSceneDef& def) {
  const Checker check(def);
  check.positive(".resolution", def.resolution);

  // Bounds: finite, non-empty, holding a voxel centre, inside OctoMap's key range.
  const Eigen::AlignedBox3d& b = def.bounds;
  const std::string bounds_text = "min " + vector_text(b.min()) + ", max " + vector_text(b.max());
  if (b.isEmpty()) check.fail(".bounds", "is empty (expected a region to map with min < max on every axis)");
  if (!b.min().allFinite() || !b.max().allFinite()) check.fail(".bounds", "must be finite (got " + bounds_text + ")");
  if ((b.min().array() >= b.max().array()).any()) {
    check.fail(".bounds", "is empty or flat (got " + bounds_text + ", expected min < max on every axis)");
  }
  const VoxelGrid grid(def.resolution, b);
  const double key_limit = (kKeyOffset - 2) * def.resolution;
  if ((b.min().array() <= -key_limit).any() || (b.max().array() >= key_limit).any()) {
    check.fail(".bounds", "reaches beyond OctoMap's key range (got " + bounds_text + ", expected |x| < " +
                              number_text(key_limit) + " m at resolution " + number_text(def.resolution) + " m)");
  }
  if (grid.region().empty()) {
    check.fail(".bounds", "holds no voxel centre (got " + bounds_text + ", resolution " +
                              number_text(def.resolution) + " m)");
  }

  for (std::size_t i = 0; i < def.meshes.size(); ++i) check.mesh(".meshes[" + std::to_string(i) + "]", def.meshes[i]);
  if (def.seabed_mesh) check.mesh(".seabed_mesh", *def.seabed_mesh);
  if (def.seabed_depth) {
    const double depth = *def.seabed_depth;
    check.finite(".seabed_depth", depth);
    if (depth < b.min().z() || depth > b.max().z()) {
      check.fail(".seabed_depth", "lies outside the bounds' z range (got " + number_text(depth) + ", expected " +
                                      number_text(b.min().z()) + " .. " + number_text(b.max().z()) + ")");
    }
    const VoxelRange& region = grid.region();
    check.guard(".seabed_depth", static_cast<double>(region.hi.x() - region.lo.x() + 1) *
                                     static_cast<double>(region.hi.y() - region.lo.y() + 1));
  }
  for (std::size_t i = 0; i < def.boxes.size(); ++i) {
    const BoxObstacle& box = def.boxes[i];
    const std::string key = ".boxes[" + std::to_string(i) + "]";
    check.finite(key + ".center", box.center);
    for (int j = 0; j < 3; ++j) {
      if (!std::isfinite(box.half_extents[j]) || box.half_extents[j] <= 0.0) {
        check.fail(key + ".half_extents", "must be finite and > 0 (got " + vector_text(box.half_extents) + ")");
      }
    }
    check.finite(key + ".yaw", box.yaw);
    const Eigen::Vector3d& h = box.half_extents;
    check.guard(key, 16.0 * (h.x() * h.y() + h.y() * h.z() + h.z() * h.x()) / (def.resolution * def.resolution));
  }
  for (std::size_t i = 0; i < def.cylinders.size(); ++i) {
    const CylinderObstacle& cyl = def.cylinders[i];
    const std::string key = ".cylinders[" + std::to_string(i) + "]";
    check.finite(key + ".center", cyl.center);
    check.positive(key + ".radius", cyl.radius);
    check.positive(key + ".height", cyl.height);
    const double area = 2.0 * std::numbers::pi * cyl.radius * (cyl.radius + cyl.height);
    check.guard(key, 2.0 * area / (def.resolution * def.resolution));
  }
}

}  // namespace sensing
}  // namespace docksim
