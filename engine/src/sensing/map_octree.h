// docksim sensing — the OctoMap tree behind an OccupancyMap (internal; includes OctoMap).
#pragma once

#include <octomap/OcTree.h>

#include "docksim/occupancy_map.h"

namespace docksim {

namespace sensing {

// An OcTree that can also set a whole node at a coarse depth (a pruned block), for solids.
// Files it writes are plain OcTree files.
class MapOcTree : public octomap::OcTree {
 public:
  using octomap::OcTree::OcTree;

  // Occupies (log_odds) every voxel of the node at `depth` holding key. Builds the path from the
  // root; a childless node met on the way is already an occupied leaf (every node this builder
  // creates either gets children or a value), so the block is covered already.
  void set_block(const octomap::OcTreeKey& key, unsigned depth, float log_odds) {
    if (root == nullptr) {
      root = new octomap::OcTreeNode();
      ++tree_size;
      size_changed = true;
    }
    octomap::OcTreeNode* node = root;
    bool created = true;  // the root counts as new: it is never a leaf here
    for (unsigned d = 0; d < depth; ++d) {
      const unsigned child = octomap::computeChildIdx(key, static_cast<int>(tree_depth - 1 - d));
      if (!nodeChildExists(node, child)) {
        if (!created && !nodeHasChildren(node)) return;  // inside an occupied leaf already
        createNodeChild(node, child);
        created = true;
      } else {
        created = false;
      }
      node = getNodeChild(node, child);
    }
    fill(node, log_odds);
  }

 private:
  // Sets the node (a leaf) or, if it has children already, every leaf below it, completing
  // missing children, so the whole block reads occupied.
  void fill(octomap::OcTreeNode* node, float log_odds) {
    if (!nodeHasChildren(node)) {
      node->setLogOdds(log_odds);
      return;
    }
    for (unsigned i = 0; i < 8; ++i) {
      if (!nodeChildExists(node, i)) createNodeChild(node, i)->setLogOdds(log_odds);
      else fill(getNodeChild(node, i), log_odds);
    }
  }
};

}  // namespace sensing

struct OccupancyMap::Impl {
  explicit Impl(double resolution) : tree(resolution) {}
  sensing::MapOcTree tree;
  MapStats stats;
};

}  // namespace docksim
