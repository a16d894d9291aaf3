// Building, reading and writing occupancy maps (OctoMap; see map_octree.h).
#include "docksim/occupancy_map.h"

#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "docksim/csv_io.h"  // AtomicFile

#include "map_octree.h"
#include "map_scene_def.h"
#include "voxel_grid.h"

namespace docksim {

namespace {

using sensing::kKeyOffset;
using sensing::MapOcTree;

octomap::OcTreeKey to_key(const Eigen::Vector3i& k) {
  return octomap::OcTreeKey(static_cast<octomap::key_type>(k.x() + kKeyOffset),
                            static_cast<octomap::key_type>(k.y() + kKeyOffset),
                            static_cast<octomap::key_type>(k.z() + kKeyOffset));
}

// Marks voxels occupied at the clamping maximum (so equal siblings prune), inner nodes lazily
// (updateInnerOccupancy once at the end).
class OcTreeSink final : public sensing::VoxelSink {
 public:
  explicit OcTreeSink(MapOcTree& tree) : tree_(tree), log_odds_(tree.getClampingThresMaxLog()) {}
  void mark(const Eigen::Vector3i& k) override { tree_.setNodeValue(to_key(k), log_odds_, /*lazy_eval=*/true); }
  void mark_block(const Eigen::Vector3i& k_lo, int level) override {
    tree_.set_block(to_key(k_lo), tree_.getTreeDepth() - static_cast<unsigned>(level), log_odds_);
  }

 private:
  MapOcTree& tree_;
  float log_odds_;
};

// Counts finest-level voxels (a pruned leaf at depth d stands for 8^(16-d)) and their bounds.
MapStats compute_stats(const octomap::OcTree& tree) {
  MapStats s;
  s.resolution = tree.getResolution();
  const unsigned max_depth = tree.getTreeDepth();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const unsigned depth = it.getDepth();
    s.occupied_voxels += std::uint64_t{1} << (3 * (max_depth - depth));
    ++s.leaf_nodes;
    const double half = 0.5 * it.getSize();
    const octomap::OcTreeKey key = it.getKey();
    Eigen::Vector3d centre;
    for (int i = 0; i < 3; ++i) centre[i] = tree.keyToCoord(key[i], depth);
    s.occupied_bounds.extend(centre - Eigen::Vector3d::Constant(half));
    s.occupied_bounds.extend(centre + Eigen::Vector3d::Constant(half));
  }
  s.memory_bytes = tree.memoryUsage();
  return s;
}

}  // namespace

OccupancyMap::OccupancyMap(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

OccupancyMap::OccupancyMap(const MapSceneDef& def) {
  sensing::validate_map_scene_def(def);
  auto impl = std::make_shared<Impl>(def.resolution);
  const sensing::VoxelGrid grid(def.resolution, def.bounds);
  OcTreeSink sink(impl->tree);
  for (const TriangleMesh& mesh : def.meshes) sensing::voxelise_mesh(mesh, grid, sink);
  if (def.seabed_mesh) sensing::voxelise_mesh(*def.seabed_mesh, grid, sink);
  if (def.seabed_depth) sensing::voxelise_flat_seabed(*def.seabed_depth, grid, sink);
  for (const BoxObstacle& box : def.boxes) sensing::voxelise_box(box, grid, sink);
  for (const CylinderObstacle& cyl : def.cylinders) sensing::voxelise_cylinder(cyl, grid, sink);
  impl->tree.updateInnerOccupancy();
  impl->tree.prune();
  impl->stats = compute_stats(impl->tree);
  impl_ = std::move(impl);
}

OccupancyMap OccupancyMap::read_bt(const std::string& path) {
  const SourceLocation where{path, 0, 0};
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw LoadError(where, "", "OctoMap file does not exist or is not a regular file");
  }
  auto impl = std::make_shared<Impl>(0.1);
  if (!impl->tree.readBinary(path)) {
    throw LoadError(where, "", "cannot read an OctoMap binary OcTree (.bt) from this file");
  }
  if (impl->tree.getTreeDepth() != 16 || !(impl->tree.getResolution() > 0.0)) {
    throw LoadError(where, "", "OctoMap file holds an unusable tree (resolution " +
                                   std::to_string(impl->tree.getResolution()) + ")");
  }
  impl->stats = compute_stats(impl->tree);
  return OccupancyMap(std::move(impl));
}

const char* to_string(MapFileFrame f) { return f == MapFileFrame::kEnu ? "enu" : "ned"; }

namespace {

// The same occupied voxels with NED axes turned into ENU (x_E = y_N, y_E = x_N, z_U = -z_D).
// Every leaf (a voxel, or a pruned block of 2^m voxels per axis, aligned) maps onto an aligned
// block of the same size: its centre's image names it, whatever voxel boundary the centre is on.
void to_enu(const MapOcTree& ned, MapOcTree& enu) {
  for (auto it = ned.begin_leafs(), end = ned.end_leafs(); it != end; ++it) {
    if (!ned.isNodeOccupied(*it)) continue;
    const unsigned depth = it.getDepth();
    const octomap::OcTreeKey key = it.getKey();
    const double x = ned.keyToCoord(key[0], depth), y = ned.keyToCoord(key[1], depth),
                 z = ned.keyToCoord(key[2], depth);
    const octomap::OcTreeKey k_enu = enu.coordToKey(y, x, -z);
    if (depth == ned.getTreeDepth()) enu.setNodeValue(k_enu, it->getLogOdds(), /*lazy_eval=*/true);
    else enu.set_block(k_enu, depth, it->getLogOdds());
  }
  enu.updateInnerOccupancy();
  enu.prune();
}

}  // namespace

bool OccupancyMap::write_bt(std::ostream& out, MapFileFrame frame) const {
  if (frame == MapFileFrame::kEnu) {
    MapOcTree enu(impl_->tree.getResolution());
    to_enu(impl_->tree, enu);
    return enu.writeBinaryConst(out) && out.flush();
  }
  return impl_->tree.writeBinaryConst(out) && out.flush();
}

void OccupancyMap::write_bt(const std::string& path, MapFileFrame frame) const {
  // AtomicFile (temporary, fsync, rename; the system's reason on failure) would create a missing
  // directory: a map file goes only into one that exists.
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !std::filesystem::is_directory(parent, ec))
    throw std::runtime_error(fmt::format("{}: cannot create the OctoMap file: {} is not a directory", path, parent.string()));
  AtomicFile file(path);
  if (!write_bt(file.out(), frame) && file.out())
    throw std::runtime_error(path + ": OctoMap could not write the tree");
  file.commit();  // a failed stream throws here, with the system's reason
}

double OccupancyMap::resolution() const { return impl_->stats.resolution; }

const MapStats& OccupancyMap::stats() const { return impl_->stats; }

bool OccupancyMap::is_occupied(const Eigen::Vector3d& p_W) const {
  octomap::OcTreeKey key;
  if (!impl_->tree.coordToKeyChecked(p_W.x(), p_W.y(), p_W.z(), key)) return false;
  const octomap::OcTreeNode* node = impl_->tree.search(key);
  return node != nullptr && impl_->tree.isNodeOccupied(node);
}

}  // namespace docksim
