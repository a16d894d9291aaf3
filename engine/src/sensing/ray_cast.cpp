// Ray casting in the occupancy map: a hierarchical octree walk (cast_ray) and OctoMap's own
// voxel-by-voxel castRay (cast_ray_octomap, the reference).
#include <algorithm>
#include <cmath>
#include <limits>

#include "docksim/occupancy_map.h"
#include "map_octree.h"

namespace docksim {

namespace {

// Entry and exit parameters of the ray o + t d through the box; false if the line misses it.
bool ray_box(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& lo,
             const Eigen::Vector3d& hi, double& t_in, double& t_out) {
  t_in = -std::numeric_limits<double>::infinity();
  t_out = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) {
      if (o[i] < lo[i] || o[i] > hi[i]) return false;
      continue;
    }
    double t0 = (lo[i] - o[i]) / d[i], t1 = (hi[i] - o[i]) / d[i];
    if (t0 > t1) std::swap(t0, t1);
    t_in = std::max(t_in, t0);
    t_out = std::min(t_out, t1);
  }
  return t_in <= t_out;
}

void check_ray(const Eigen::Vector3d& origin_W, const Eigen::Vector3d& unit_dir_W, double max_range) {
  DOCKSIM_DEMAND(origin_W.allFinite() && unit_dir_W.allFinite());
  DOCKSIM_DEMAND(std::abs(unit_dir_W.norm() - 1.0) <= 1e-6);
  DOCKSIM_DEMAND(std::isfinite(max_range) && max_range > 0.0);
}

// The part [t_start, t_end] of the ray inside the box of occupied voxels, if it starts within
// max_range: nothing is occupied outside it, so a far-away vehicle costs nothing.
bool clip_to_occupied(const MapStats& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_range,
                      double& t_start, double& t_end) {
  if (s.occupied_voxels == 0) return false;
  double t_in = 0.0, t_out = 0.0;
  if (!ray_box(o, d, s.occupied_bounds.min(), s.occupied_bounds.max(), t_in, t_out)) return false;
  if (t_out < 0.0 || t_in > max_range) return false;
  t_start = std::max(t_in, 0.0);
  t_end = std::min(t_out, max_range);
  return true;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Hierarchical walk. From the current point, descend the tree to the node holding it: an
// occupied leaf (at any depth: pruned blocks too) ends the walk, its entry distance is the
// range; an absent child (unknown, a cube of 2^k voxels) or a free leaf is skipped whole, by
// jumping to where the ray leaves that cube (plus 1e-6 r, so the next point lies in the next
// cube). Empty space costs a few steps however large it is, so rays through open water are
// cheap; OctoMap's castRay visits every voxel on the way. All in double precision.
double OccupancyMap::cast_ray(const Eigen::Vector3d& origin_W, const Eigen::Vector3d& unit_dir_W,
                              double max_range) const {
  check_ray(origin_W, unit_dir_W, max_range);
  double t = 0.0, t_end = 0.0;
  if (!clip_to_occupied(impl_->stats, origin_W, unit_dir_W, max_range, t, t_end)) return max_range;

  const sensing::MapOcTree& tree = impl_->tree;
  const octomap::OcTreeNode* root = tree.getRoot();
  const unsigned max_depth = tree.getTreeDepth();
  const double r = tree.getResolution();
  const double nudge = 1e-6 * r;
  const int key_offset = static_cast<int>(tree.coordToKey(0.0));  // 32768
  while (t <= t_end) {
    const Eigen::Vector3d p = origin_W + (t + nudge) * unit_dir_W;
    octomap::OcTreeKey key;
    if (!tree.coordToKeyChecked(p.x(), p.y(), p.z(), key)) return max_range;

    // Descend to the deepest node holding p.
    const octomap::OcTreeNode* node = root;
    unsigned depth = 0;
    bool unknown = false;
    while (tree.nodeHasChildren(node)) {
      const unsigned child = octomap::computeChildIdx(key, static_cast<int>(max_depth - 1 - depth));
      ++depth;
      if (!tree.nodeChildExists(node, child)) {
        unknown = true;
        break;
      }
      node = tree.getNodeChild(node, child);
    }
    if (!unknown && tree.isNodeOccupied(node)) return t;  // entered this occupied cube at t

    // Leave the empty cube of 2^(max_depth - depth) voxels a side.
    const unsigned cube_voxels = 1u << (max_depth - depth);
    double t_exit = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i) {
      const double lo = (static_cast<int>(key[i] & ~(cube_voxels - 1)) - key_offset) * r;
      if (unit_dir_W[i] > 0.0) t_exit = std::min(t_exit, (lo + cube_voxels * r - origin_W[i]) / unit_dir_W[i]);
      if (unit_dir_W[i] < 0.0) t_exit = std::min(t_exit, (lo - origin_W[i]) / unit_dir_W[i]);
    }
    t = std::max(t_exit, t + nudge);
  }
  return max_range;
}

// ---------------------------------------------------------------------------------------------
// OctoMap's castRay (3-D DDA over finest voxels, float precision), started where the ray enters
// the box of occupied voxels and stopped where it leaves it; then the exact entry distance of
// the ray into the voxel it hit.
double OccupancyMap::cast_ray_octomap(const Eigen::Vector3d& origin_W, const Eigen::Vector3d& unit_dir_W,
                                      double max_range) const {
  check_ray(origin_W, unit_dir_W, max_range);
  double t_start = 0.0, t_end = 0.0;
  if (!clip_to_occupied(impl_->stats, origin_W, unit_dir_W, max_range, t_start, t_end)) return max_range;
  const sensing::MapOcTree& tree = impl_->tree;
  const double r = tree.getResolution();
  const Eigen::Vector3d start = origin_W + t_start * unit_dir_W;
  const octomap::point3d start_f(static_cast<float>(start.x()), static_cast<float>(start.y()),
                                 static_cast<float>(start.z()));
  const octomap::point3d dir_f(static_cast<float>(unit_dir_W.x()), static_cast<float>(unit_dir_W.y()),
                               static_cast<float>(unit_dir_W.z()));
  // castRay compares its range with voxel centres: allow a voxel diagonal beyond the segment.
  octomap::point3d hit;
  if (!tree.castRay(start_f, dir_f, hit, /*ignoreUnknown=*/true, t_end - t_start + 2.0 * r)) return max_range;

  // Entry into the hit voxel's box. castRay walks in float, so a ray running along a voxel face
  // (z = -0.1 at 0.05 m, say) may be reported in the voxel on the other side of that face: then
  // the box grown by 1e-4 r is used, and failing that the centre's distance along the ray.
  const octomap::OcTreeKey key = tree.coordToKey(hit);
  Eigen::Vector3d centre;
  for (int i = 0; i < 3; ++i) centre[i] = tree.keyToCoord(key[i]);
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * r), grown = half * (1.0 + 2e-4);
  double v_in = 0.0, v_out = 0.0;
  if (!ray_box(origin_W, unit_dir_W, centre - half, centre + half, v_in, v_out) &&
      !ray_box(origin_W, unit_dir_W, centre - grown, centre + grown, v_in, v_out)) {
    v_in = (centre - origin_W).dot(unit_dir_W);
  }
  const double range = std::max(v_in, 0.0);
  return range > max_range ? max_range : range;
}

}  // namespace docksim
