// The axes of a written .bt file: ENU (z up, what octovis shows right way up) against the world's
// NED, read back through OccupancyMap::read_bt (OctoMap inside docksim_sensing).
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "docksim/occupancy_map.h"

namespace docksim {
namespace {

// A box obstacle 2 m above a flat seabed at 6 m depth, off-centre in x and y so that swapping
// or mirroring axes shows: NED centre (3, -1.5, 4), half extents (0.5, 0.25, 0.5).
MapSceneDef obstacle_above_seabed() {
  MapSceneDef def;
  def.resolution = 0.1;
  def.bounds = Eigen::AlignedBox3d(Eigen::Vector3d(-5, -5, 0), Eigen::Vector3d(5, 5, 6.5));
  def.seabed_depth = 6.0;
  BoxObstacle box;
  box.center = Eigen::Vector3d(3.0, -1.5, 4.0);
  box.half_extents = Eigen::Vector3d(0.5, 0.25, 0.5);
  def.boxes.push_back(box);
  return def;
}

std::string temp_path(const char* name) { return (std::filesystem::path(testing::TempDir()) / name).string(); }

TEST(MapFileFrame, EnuPutsTheObstacleAboveTheSeabedWithZUp) {
  const OccupancyMap ned(obstacle_above_seabed());
  const std::string path = temp_path("docksim_map_enu.bt");
  ned.write_bt(path, MapFileFrame::kEnu);
  const OccupancyMap enu = OccupancyMap::read_bt(path);
  // The obstacle's centre: NED (3, -1.5, 4) is ENU (x east -1.5, y north 3, z up -4).
  EXPECT_TRUE(ned.is_occupied({3.0, -1.5, 4.0}));
  EXPECT_TRUE(enu.is_occupied({-1.5, 3.0, -4.0}));
  EXPECT_FALSE(enu.is_occupied({3.0, -1.5, 4.0}));   // not the NED coordinates
  EXPECT_FALSE(enu.is_occupied({3.0, -1.5, -4.0}));  // not a z flip alone (x and y swap too)
  // The seabed layer (NED z in [6, 6.1)) is ENU z in (-6.1, -6]: below the obstacle, z up.
  EXPECT_TRUE(enu.is_occupied({0.0, 0.0, -6.05}));
  EXPECT_FALSE(enu.is_occupied({0.0, 0.0, 6.05}));
  const Eigen::AlignedBox3d b_enu = enu.stats().occupied_bounds, b_ned = ned.stats().occupied_bounds;
  EXPECT_NEAR(b_enu.max().z(), -b_ned.min().z(), 1e-9);  // the obstacle's top is the highest point
  EXPECT_NEAR(b_enu.max().z(), -3.5, 1e-9);              // 2.5 m above the seabed's top at -6
  EXPECT_GT(b_enu.max().z(), -6.0);
  EXPECT_NEAR(b_enu.min().z(), -b_ned.max().z(), 1e-9);
  EXPECT_NEAR(b_enu.min().x(), b_ned.min().y(), 1e-9);
  EXPECT_NEAR(b_enu.max().y(), b_ned.max().x(), 1e-9);
  // A rotation of the voxel grid onto itself: the same voxels, the same pruned tree.
  EXPECT_EQ(enu.stats().occupied_voxels, ned.stats().occupied_voxels);
  EXPECT_EQ(enu.stats().leaf_nodes, ned.stats().leaf_nodes);
  std::filesystem::remove(path);
}

TEST(MapFileFrame, NedWritesTheWorldAxes) {
  const OccupancyMap ned(obstacle_above_seabed());
  const std::string path = temp_path("docksim_map_ned.bt");
  ned.write_bt(path, MapFileFrame::kNed);
  const OccupancyMap back = OccupancyMap::read_bt(path);
  EXPECT_TRUE(back.is_occupied({3.0, -1.5, 4.0}));
  EXPECT_FALSE(back.is_occupied({-1.5, 3.0, -4.0}));
  EXPECT_EQ(back.stats().occupied_voxels, ned.stats().occupied_voxels);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace docksim
