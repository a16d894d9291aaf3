// docksim — occupancy map of the scene (station, obstacles, seabed) for range sensing.
//
// An OccupancyMap is an OctoMap OcTree built once from a MapSceneDef and never changed after;
// OctoMap stays inside engine/src/sensing (the handle below holds it through a pimpl). The map
// holds OCCUPIED voxels only: everything else is unknown, and unknown counts as free for ray
// casting (as OcTree::castRay with ignoreUnknown = true).
//
// Voxel grid (OctoMap's): voxel index k along an axis covers [k r, (k+1) r), r = resolution,
// k = floor(x / r), centre (k + 1/2) r; OctoMap's key range limits the map to |x| < 32768 r
// (1638.4 m at 0.05 m). What is marked occupied, per kind of geometry:
//   meshes    surface voxelisation: every voxel the triangle touches, by an exact triangle-box
//             overlap test (separating axes, Akenine-Moller 2001), so open and closed meshes both
//             work and a ray can never slip through a surface. A point on a voxel boundary
//             belongs to the upper voxel (half-open voxels, as OctoMap's floor), so a face lying
//             exactly on a grid plane gives one layer, not two. The shell is 1-2 voxels thick and
//             starts up to r*sqrt(3) in front of the true surface.
//   boxes,    solid: every voxel whose centre lies inside (or on) the solid. A unit cube with
//   cylinders faces on grid planes is exactly (1/r)^3 voxels; a face is within r/2 (r/sqrt(2)
//             for a yawed box) of the first occupied voxel layer along its normal. Filled in
//             whole octree blocks, so the cost follows the surface, not the volume.
//   seabed    the top layer of solid ground below z = depth, one voxel thick: the voxels whose
//   (flat)    centres are the first at or below the plane (k = ceil(depth/r - 1/2)), over the x-y
//             extent of the bounds. Its upper face is within r/2 of `depth` (exact when depth is
//             a multiple of r). One layer is enough to stop every ray coming from above. A
//             one-voxel layer cannot prune: ~43 bytes a voxel (40 m x 40 m at 0.05 m: 640k voxels,
//             27 MB, 0.2 s to build; 7 MB at 0.1 m).
//   seabed    a mesh, voxelised like the other meshes.
//   mesh
// Only voxels whose centre lies inside `bounds` are kept (the seabed layer is clipped in x, y).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "docksim/error.h"
#include "docksim/mesh.h"

namespace docksim {

// A solid box, rotated about the world z axis.
struct BoxObstacle {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();       // [m] world frame (NED)
  Eigen::Vector3d half_extents = Eigen::Vector3d::Ones(); // [m] along the box axes, each > 0
  double yaw = 0.0;                                       // [rad] box x axis from world x, about z
};

// A solid cylinder with a vertical (world z) axis.
struct CylinderObstacle {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // [m] centre of the axis (mid-height), world
  double radius = 0.5;                               // [m] > 0
  double height = 1.0;                               // [m] full height along z, > 0
};

// What to voxelise. Every field is checked by the OccupancyMap constructor.
struct MapSceneDef {
  std::vector<TriangleMesh> meshes;              // station and mesh obstacles, world frame
  std::optional<double> seabed_depth;            // [m] flat seabed z = depth over the bounds
  std::optional<TriangleMesh> seabed_mesh;       // seabed as a surface mesh, world frame
  std::vector<BoxObstacle> boxes;
  std::vector<CylinderObstacle> cylinders;
  Eigen::AlignedBox3d bounds;                    // [m] region to map, world frame; must hold a voxel
  double resolution = 0.05;                      // [m] voxel edge, finite, > 0
  std::optional<SourceLocation> where;           // set: errors are LoadError at this location
  std::string key_path = "map";                  // dotted key of this def in the scenario
};

MapSceneDef default_map_scene_def();

// The axes of a written map file. docksim's world is NED (x north, y east, z down); octovis and
// ROS tools expect z up, so `docksim map` writes ENU by default: x_E = y_N, y_E = x_N,
// z_U = -z_D (a rotation, not a mirror). The voxel grid maps onto itself exactly (voxel
// [k r, (k+1) r) in z_D becomes [-(k+1) r, -k r) in z_U), so no voxel is added or lost.
enum class MapFileFrame { kNed, kEnu };
const char* to_string(MapFileFrame f);

// Numbers for the CLI and logs.
struct MapStats {
  double resolution = 0.0;               // [m]
  std::uint64_t occupied_voxels = 0;     // occupied voxels at the finest resolution (pruned
                                         // nodes counted as the 8^d voxels they stand for)
  std::size_t leaf_nodes = 0;            // occupied leaves as stored, after pruning
  Eigen::AlignedBox3d occupied_bounds;   // [m] box around all occupied voxels (empty if none)
  std::size_t memory_bytes = 0;          // OcTree::memoryUsage()
};

// An immutable occupancy map. Copies are cheap handles sharing one tree; const methods are safe
// to call from many threads at once.
class OccupancyMap {
 public:
  // Voxelises the scene. Throws std::invalid_argument (LoadError if def.where is set) naming the
  // offending field and value: resolution not finite or <= 0; bounds empty, not finite, holding
  // no voxel centre or outside OctoMap's key range; a mesh with no faces, an index out of range
  // or a non-finite vertex; a box or cylinder with a size <= 0 or a non-finite value; a seabed
  // depth outside the bounds' z range; a primitive needing more than ~2e8 voxels (estimated
  // from its surface area / r^2).
  explicit OccupancyMap(const MapSceneDef& def);

  // Reads an OctoMap binary file (.bt). Throws LoadError (file = path) if it cannot.
  static OccupancyMap read_bt(const std::string& path);
  // Writes the map as an OctoMap binary file (.bt; octovis and other OctoMap tools open it), in
  // the world's NED axes or turned into ENU (MapFileFrame). Atomic (AtomicFile: a temporary beside
  // `path`, synced and renamed into place), so `path` is whole or untouched; its directory must exist. Throws
  // std::runtime_error with the path and the system's reason if it cannot be written. read_bt
  // reads a file as it is (an ENU file stays ENU).
  void write_bt(const std::string& path, MapFileFrame frame = MapFileFrame::kNed) const;
  // The same bytes to a stream (false if OctoMap's writer or the stream failed).
  bool write_bt(std::ostream& out, MapFileFrame frame = MapFileFrame::kNed) const;

  double resolution() const;   // [m]
  const MapStats& stats() const;
  bool is_occupied(const Eigen::Vector3d& p_W) const;

  // Distance [m] along the ray from origin_W (unit direction unit_dir_W) to the point where it
  // ENTERS the first occupied voxel (0 if origin_W is inside one), or max_range if nothing
  // occupied starts within max_range. Exact for the voxels (double precision); against the true
  // geometry see the rules above. Walks the octree hierarchically, skipping unknown (= free)
  // space a whole node at a time. Never allocates. Requires finite inputs,
  // |unit_dir_W| = 1 (to 1e-6) and max_range > 0 (checked: a failure aborts).
  double cast_ray(const Eigen::Vector3d& origin_W, const Eigen::Vector3d& unit_dir_W,
                  double max_range) const;
  // The same by OctoMap's OcTree::castRay(ignoreUnknown = true), which visits every voxel on the
  // way (float precision); then the exact entry distance of the voxel it reports. The reference
  // for cast_ray (same voxel but for float ties on voxel faces), several times slower in open
  // water.
  double cast_ray_octomap(const Eigen::Vector3d& origin_W, const Eigen::Vector3d& unit_dir_W,
                          double max_range) const;

 private:
  struct Impl;
  explicit OccupancyMap(std::shared_ptr<const Impl> impl);
  std::shared_ptr<const Impl> impl_;
};

}  // namespace docksim
