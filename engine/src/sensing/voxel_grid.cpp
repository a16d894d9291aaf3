#include "voxel_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "triangle_box_overlap.h"

namespace docksim::sensing {

namespace {

// floor(x) as an int, saturated just outside OctoMap's key range (the region clips it).
int floor_index(double x) {
  return static_cast<int>(std::clamp(std::floor(x), -kKeyOffset - 2.0, kKeyOffset + 1.0));
}
int ceil_index(double x) {
  return static_cast<int>(std::clamp(std::ceil(x), -kKeyOffset - 2.0, kKeyOffset + 1.0));
}

VoxelRange clip(VoxelRange range, const VoxelRange& region) {
  range.lo = range.lo.cwiseMax(region.lo);
  range.hi = range.hi.cwiseMin(region.hi);
  return range;
}

}  // namespace

std::uint64_t VoxelRange::count() const {
  if (empty()) return 0;
  std::uint64_t n = 1;
  for (int i = 0; i < 3; ++i) n *= static_cast<std::uint64_t>(hi[i] - lo[i] + 1);
  return n;
}

VoxelGrid::VoxelGrid(double resolution, const Eigen::AlignedBox3d& bounds)
    : r_(resolution), inv_r_(1.0 / resolution) {
  // Same factor as OctoMap's resolution_factor, so indices agree with its keys.
  for (int i = 0; i < 3; ++i) {
    region_.lo[i] = ceil_index(bounds.min()[i] * inv_r_ - 0.5);
    region_.hi[i] = floor_index(bounds.max()[i] * inv_r_ - 0.5);
  }
}

VoxelRange VoxelGrid::centres_in(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const {
  VoxelRange range;
  for (int i = 0; i < 3; ++i) {
    range.lo[i] = ceil_index(lo[i] * inv_r_ - 0.5);
    range.hi[i] = floor_index(hi[i] * inv_r_ - 0.5);
  }
  return clip(range, region_);
}

int VoxelGrid::index(double x) const { return floor_index(x * inv_r_); }

int VoxelGrid::seabed_layer(double depth) const { return ceil_index(depth * inv_r_ - 0.5); }

// ---------------------------------------------------------------------------------------------
// Meshes: every voxel a triangle touches. For the overlap test voxel k is the closed box
// [k r - delta, (k+1) r - delta], delta = 1e-6 r: neighbouring boxes share their faces (no gap
// a ray could pass), and a triangle lying exactly on a grid plane (x = k r) touches only the
// voxel above it, as a half-open voxel [k r, (k+1) r) would.
// Candidates: the triangle's bounding box is walked in columns along its dominant normal axis
// w; in each column only the w-range of the triangle's plane over the column is tested, so a
// large tilted triangle costs ~ its area / r^2 tests, not its bounding-box volume.
void voxelise_mesh(const TriangleMesh& mesh, const VoxelGrid& grid, VoxelSink& sink) {
  const double r = grid.resolution();
  const double delta = 1e-6 * r;
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * r);
  const VoxelRange& region = grid.region();
  auto shifted_index = [&](double x) { return grid.index(x + delta); };
  auto lower = [&](int k) { return k * r - delta; };

  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(t[2])];
    const Eigen::Vector3d lo = a.cwiseMin(b).cwiseMin(c);
    const Eigen::Vector3d hi = a.cwiseMax(b).cwiseMax(c);
    VoxelRange range;
    for (int i = 0; i < 3; ++i) {
      range.lo[i] = std::max(shifted_index(lo[i]), region.lo[i]);
      range.hi[i] = std::min(shifted_index(hi[i]), region.hi[i]);
    }
    if (range.empty()) continue;

    // Dominant axis w of the normal; u, v the other two.
    const Eigen::Vector3d n = (b - a).cross(c - a);
    int w = 0;
    n.cwiseAbs().maxCoeff(&w);
    const int u = (w + 1) % 3, v = (w + 2) % 3;
    const bool planar_columns = std::abs(n[w]) > 0.0;
    const double n_dot_a = n.dot(a);

    Eigen::Vector3i k;
    for (k[u] = range.lo[u]; k[u] <= range.hi[u]; ++k[u]) {
      for (k[v] = range.lo[v]; k[v] <= range.hi[v]; ++k[v]) {
        int w_lo = range.lo[w], w_hi = range.hi[w];
        if (planar_columns) {
          // w of the plane at the four corners of the column.
          double w_min = std::numeric_limits<double>::infinity(), w_max = -w_min;
          for (int cu = 0; cu < 2; ++cu) {
            for (int cv = 0; cv < 2; ++cv) {
              const double pu = lower(k[u] + cu), pv = lower(k[v] + cv);
              const double pw = (n_dot_a - n[u] * pu - n[v] * pv) / n[w];
              w_min = std::min(w_min, pw);
              w_max = std::max(w_max, pw);
            }
          }
          w_lo = std::max(w_lo, shifted_index(std::max(w_min, lo[w]) - delta));
          w_hi = std::min(w_hi, shifted_index(std::min(w_max, hi[w]) + delta));
        }
        for (k[w] = w_lo; k[w] <= w_hi; ++k[w]) {
          const Eigen::Vector3d center = grid.centre(k) - Eigen::Vector3d::Constant(delta);
          if (triangle_box_overlap(center, half, a, b, c)) sink.mark(k);
        }
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Solids: every voxel whose centre lies inside or on the solid. Filled top-down in octree blocks
// (the key space from the root, 2^16 voxels a side, halved at each level): a block outside the
// candidate range is skipped; a block inside it whose 8 corner voxel centres are inside the
// solid is marked whole (a convex solid then holds every centre in the block); other blocks are
// split, down to single voxels. The cost grows with the solid's surface, not its volume.
namespace {

template <class Inside>
void fill_blocks(const Eigen::Vector3i& b, int level, const VoxelRange& candidates, const VoxelGrid& grid,
                 const Inside& inside, VoxelSink& sink) {
  const int size = 1 << level;
  const Eigen::Vector3i b_hi = b + Eigen::Vector3i::Constant(size - 1);
  if ((b_hi.array() < candidates.lo.array()).any() || (b.array() > candidates.hi.array()).any()) return;
  const bool within = (b.array() >= candidates.lo.array()).all() && (b_hi.array() <= candidates.hi.array()).all();
  if (within) {
    bool all_inside = true;
    for (int corner = 0; corner < 8 && all_inside; ++corner) {
      const Eigen::Vector3i k((corner & 1) ? b_hi.x() : b.x(), (corner & 2) ? b_hi.y() : b.y(),
                              (corner & 4) ? b_hi.z() : b.z());
      all_inside = inside(grid.centre(k));
    }
    if (all_inside) {
      if (level == 0) sink.mark(b); else sink.mark_block(b, level);
      return;
    }
    if (level == 0) return;
  }
  const int half = size / 2;
  for (int child = 0; child < 8; ++child) {
    const Eigen::Vector3i c = b + Eigen::Vector3i((child & 1) ? half : 0, (child & 2) ? half : 0, (child & 4) ? half : 0);
    fill_blocks(c, level - 1, candidates, grid, inside, sink);
  }
}

template <class Inside>
void fill_convex(const VoxelRange& candidates, const VoxelGrid& grid, const Inside& inside, VoxelSink& sink) {
  if (candidates.empty()) return;
  fill_blocks(Eigen::Vector3i::Constant(-kKeyOffset), 16, candidates, grid, inside, sink);
}

}  // namespace

void VoxelSink::mark_block(const Eigen::Vector3i& k_lo, int level) {
  const int size = 1 << level;
  Eigen::Vector3i k;
  for (k.x() = k_lo.x(); k.x() < k_lo.x() + size; ++k.x())
    for (k.y() = k_lo.y(); k.y() < k_lo.y() + size; ++k.y())
      for (k.z() = k_lo.z(); k.z() < k_lo.z() + size; ++k.z()) mark(k);
}

void voxelise_box(const BoxObstacle& box, const VoxelGrid& grid, VoxelSink& sink) {
  const Eigen::Matrix3d R_WO = Eigen::AngleAxisd(box.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d extent_W = R_WO.cwiseAbs() * box.half_extents;
  const VoxelRange candidates = grid.centres_in(box.center - extent_W, box.center + extent_W);
  fill_convex(candidates, grid, [&](const Eigen::Vector3d& p_W) {
    const Eigen::Vector3d p_O = R_WO.transpose() * (p_W - box.center);
    return (p_O.cwiseAbs().array() <= box.half_extents.array()).all();
  }, sink);
}

void voxelise_cylinder(const CylinderObstacle& cyl, const VoxelGrid& grid, VoxelSink& sink) {
  const Eigen::Vector3d extent(cyl.radius, cyl.radius, 0.5 * cyl.height);
  const VoxelRange candidates = grid.centres_in(cyl.center - extent, cyl.center + extent);
  const double r2 = cyl.radius * cyl.radius;
  fill_convex(candidates, grid, [&](const Eigen::Vector3d& p_W) {
    const Eigen::Vector3d d = p_W - cyl.center;
    return d.x() * d.x() + d.y() * d.y() <= r2;  // z is within the candidate range already
  }, sink);
}

// ---------------------------------------------------------------------------------------------
// Flat seabed: one layer, the first voxels whose centres are at or below z = depth.
void voxelise_flat_seabed(double depth, const VoxelGrid& grid, VoxelSink& sink) {
  const VoxelRange& region = grid.region();
  Eigen::Vector3i k(0, 0, grid.seabed_layer(depth));
  for (k.x() = region.lo.x(); k.x() <= region.hi.x(); ++k.x())
    for (k.y() = region.lo.y(); k.y() <= region.hi.y(); ++k.y()) sink.mark(k);
}

}  // namespace docksim::sensing
