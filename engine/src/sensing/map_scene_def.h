// docksim sensing — checking a MapSceneDef (internal).
#pragma once

#include "docksim/occupancy_map.h"

namespace docksim::sensing {

// Largest number of voxels one primitive may need, estimated as ~2-3 x its surface area / r^2
// (surfaces and the skins of solids, which are filled in octree blocks): a guard against a
// resolution far too fine for the geometry (2e8 voxels take minutes and gigabytes).
inline constexpr double kMaxCandidateVoxels = 2e8;

// Throws (see OccupancyMap's constructor) unless def can be voxelised.
void validate_map_scene_def(const MapSceneDef& def);

}  // namespace docksim::sensing
