// docksim sensing — the voxel grid and the voxelisers of each kind of geometry (internal).
//
// Independent of OctoMap: voxels are integer index triples k, voxel k covering
// [k r, (k+1) r) per axis, as OctoMap's keys do (key = k + 32768). The rules for what is
// occupied are documented in docksim/occupancy_map.h.
#pragma once

#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "docksim/mesh.h"
#include "docksim/occupancy_map.h"

namespace docksim::sensing {

// OctoMap's 16-bit keys: index k in [-kKeyOffset, kKeyOffset - 1].
inline constexpr int kKeyOffset = 32768;

struct VoxelRange {
  Eigen::Vector3i lo, hi;  // inclusive index bounds; empty if any lo > hi
  bool empty() const { return (lo.array() > hi.array()).any(); }
  std::uint64_t count() const;
};

// Receives the occupied voxels (the same voxel may come more than once).
class VoxelSink {
 public:
  virtual void mark(const Eigen::Vector3i& k) = 0;
  // All voxels of the aligned block of 2^level voxels per axis starting at k_lo (k_lo + kKeyOffset
  // is a multiple of 2^level, so the block is one octree node). Default: mark each voxel.
  virtual void mark_block(const Eigen::Vector3i& k_lo, int level);

 protected:
  ~VoxelSink() = default;
};

class VoxelGrid {
 public:
  // region: the voxels whose centres lie inside `bounds` (closed).
  VoxelGrid(double resolution, const Eigen::AlignedBox3d& bounds);

  double resolution() const { return r_; }
  double inverse_resolution() const { return inv_r_; }
  const VoxelRange& region() const { return region_; }
  // Voxels whose centres lie in [lo, hi] (per axis), clipped to the region.
  VoxelRange centres_in(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const;
  Eigen::Vector3d centre(const Eigen::Vector3i& k) const { return (k.cast<double>().array() + 0.5) * r_; }
  // Index of the voxel that holds x (floor(x / r), as OctoMap's coordToKey).
  int index(double x) const;
  // The seabed layer below z = depth: ceil(depth / r - 1/2).
  int seabed_layer(double depth) const;

 private:
  double r_, inv_r_;
  VoxelRange region_;
};

void voxelise_mesh(const TriangleMesh& mesh, const VoxelGrid& grid, VoxelSink& sink);
void voxelise_box(const BoxObstacle& box, const VoxelGrid& grid, VoxelSink& sink);
void voxelise_cylinder(const CylinderObstacle& cylinder, const VoxelGrid& grid, VoxelSink& sink);
void voxelise_flat_seabed(double depth, const VoxelGrid& grid, VoxelSink& sink);


}  // namespace docksim::sensing
