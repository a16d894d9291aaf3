// Voxel counts: solid primitives, closed mesh shells, the triangle-box test, .bt round trips.
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "docksim/occupancy_map.h"
#include "scene_helpers.h"
#include "triangle_box_overlap.h"

namespace docksim {
namespace {

using test::box3;
using test::cube_mesh;
using test::shell_count;

MapSceneDef unit_cube_box_scene(double resolution) {
  MapSceneDef def = default_map_scene_def();
  def.resolution = resolution;
  def.bounds = box3(-1.0, 2.0);
  def.boxes.push_back({Eigen::Vector3d::Constant(0.5), Eigen::Vector3d::Constant(0.5), 0.0});
  return def;
}

// The unit cube [0, 1]^3 as a solid box: its faces lie on grid planes (x = 0 and x = 1 are
// multiples of every resolution below), so exactly the (1/r)^3 voxels inside are occupied.
TEST(Voxelisation, SolidUnitCubeIsExactlyOneOverResolutionCubed) {
  for (const double r : {0.25, 0.1, 0.05}) {
    const OccupancyMap map(unit_cube_box_scene(r));
    const long long n = std::llround(1.0 / r);
    EXPECT_EQ(map.stats().occupied_voxels, static_cast<std::uint64_t>(n * n * n)) << "r = " << r;
    EXPECT_TRUE(map.stats().occupied_bounds.isApprox(box3(0.0, 1.0), 1e-9)) << "r = " << r;
    EXPECT_LT(map.stats().leaf_nodes, map.stats().occupied_voxels) << "a solid block prunes";
    EXPECT_GT(map.stats().memory_bytes, 0u);
  }
}

// A cylinder's voxel count approaches its volume / r^3.
TEST(Voxelisation, SolidCylinderVolume) {
  MapSceneDef def = default_map_scene_def();
  def.bounds = box3(-2.0, 2.0);
  def.cylinders.push_back({Eigen::Vector3d(0.013, -0.021, 0.0), 1.0, 2.0});
  const OccupancyMap map(def);
  const double volume = map.stats().occupied_voxels * std::pow(def.resolution, 3);
  EXPECT_NEAR(volume, M_PI * 1.0 * 2.0, 0.01 * M_PI * 2.0);
}

// Surface voxelisation of a closed cube mesh. A cube of side L whose faces lie on grid planes
// (or through voxel centres) touches m = L/r + 1 voxel layers per axis, so the shell has
// 6 m^2 - 12 m + 8 voxels: the unit cube at 0.05 m gives m = 21 (2402 voxels); the familiar
// 6 n^2 - 12 n + 8 with n = 1/r (2168) is the cube of side 1 - r, also checked.
TEST(Voxelisation, ClosedCubeMeshIsAOneVoxelShell) {
  const double r = 0.05;
  struct Case { Eigen::Vector3d lo, hi; long long m; const char* what; };
  const Case cases[] = {
      {Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), 21, "unit cube, faces on grid planes"},
      {Eigen::Vector3d::Constant(0.025), Eigen::Vector3d::Constant(1.025), 21, "unit cube, faces through centres"},
      {Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(1.0 - r), 20, "side 1 - r: n = 1/r"},
  };
  for (const Case& c : cases) {
    MapSceneDef def = default_map_scene_def();
    def.resolution = r;
    def.bounds = box3(-1.0, 2.0);
    def.meshes.push_back(cube_mesh(c.lo, c.hi));
    const OccupancyMap map(def);
    EXPECT_EQ(static_cast<long long>(map.stats().occupied_voxels), shell_count(c.m)) << c.what;
  }
  EXPECT_EQ(shell_count(20), 6 * 400 - 12 * 20 + 8);
}

// An arbitrarily placed and rotated cube mesh is watertight: every ray from inside and from
// outside stops at the shell, at most one voxel diagonal in front of the true face.
TEST(Voxelisation, RotatedCubeMeshShellIsWatertight) {
  const double r = 0.05;
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-0.7, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX())).toRotationMatrix();
  const Eigen::Vector3d centre(0.513, -0.287, 1.131);
  MapSceneDef def = default_map_scene_def();
  def.bounds = box3(-3.0, 4.0);
  def.meshes.push_back(cube_mesh(centre - Eigen::Vector3d::Constant(0.5), centre + Eigen::Vector3d::Constant(0.5), R));
  const OccupancyMap map(def);

  std::mt19937_64 gen(7);
  std::normal_distribution<double> normal;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d d = Eigen::Vector3d(normal(gen), normal(gen), normal(gen)).normalized();
    const Eigen::Vector3d d_O = R.transpose() * d;
    const double exact_inside = 0.5 / d_O.cwiseAbs().maxCoeff();
    const double from_inside = map.cast_ray(centre, d, 5.0);
    EXPECT_LE(from_inside, exact_inside + 1e-9) << "ray " << i << " leaked out";
    EXPECT_GE(from_inside, exact_inside - std::sqrt(3.0) * r / std::abs(d_O.cwiseAbs().maxCoeff()));
    // From 3 m outside, toward the centre: hits the near face.
    const double from_outside = map.cast_ray(centre - 3.0 * d, d, 5.0);
    EXPECT_LE(from_outside, 3.0 - exact_inside + 1e-9) << "ray " << i << " leaked in";
    EXPECT_GE(from_outside, 3.0 - exact_inside - std::sqrt(3.0) * r / d_O.cwiseAbs().maxCoeff());
  }
}

// The separating-axis test against dense sampling: no point of a triangle lies inside a box the
// test calls disjoint; and a few exact touching cases.
TEST(Voxelisation, TriangleBoxOverlapHasNoFalseNegatives) {
  using sensing::triangle_box_overlap;
  const Eigen::Vector3d c = Eigen::Vector3d::Zero(), h = Eigen::Vector3d::Constant(0.5);
  EXPECT_TRUE(triangle_box_overlap(c, h, {0.5, -3, -3}, {0.5, 3, -3}, {0.5, 0, 3}));  // face touch
  EXPECT_FALSE(triangle_box_overlap(c, h, {0.5001, -3, -3}, {0.5001, 3, -3}, {0.5001, 0, 3}));
  EXPECT_TRUE(triangle_box_overlap(c, h, {0.5, 0.5, 0.5}, {2, 2, 0.5}, {2, 0.5, 3}));  // corner touch
  EXPECT_TRUE(triangle_box_overlap(c, h, {1.0, 0.0, -1}, {0.0, 1.0, -1}, {0.5, 0.5, 1}));   // touches an edge
  EXPECT_FALSE(triangle_box_overlap(c, h, {1.1, 0.0, -1}, {0.0, 1.1, -1}, {0.55, 0.55, 1}));  // beside it
  EXPECT_TRUE(triangle_box_overlap(c, h, {-5, -5, 0.1}, {5, -5, 0.1}, {0, 5, 0.1}));  // box inside triangle

  std::mt19937_64 gen(11);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  int overlapping = 0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d a(u(gen), u(gen), u(gen)), b(u(gen), u(gen), u(gen)), cc(u(gen), u(gen), u(gen));
    const bool sat = triangle_box_overlap(c, h, a, b, cc);
    overlapping += sat;
    if (sat) continue;
    for (int s = 0; s <= 40; ++s) {
      for (int t = 0; s + t <= 40; ++t) {
        const Eigen::Vector3d p = a + (b - a) * (s / 40.0) + (cc - a) * (t / 40.0);
        ASSERT_FALSE((p.cwiseAbs().array() <= 0.5).all()) << "triangle " << i << " overlaps, SAT says no";
      }
    }
  }
  EXPECT_GT(overlapping, 300);
  EXPECT_LT(overlapping, 2700);
}

// A .bt written and read back holds the same voxels and gives the same ranges.
TEST(Voxelisation, BinaryFileRoundTrip) {
  MapSceneDef def = unit_cube_box_scene(0.05);
  def.meshes.push_back(cube_mesh(Eigen::Vector3d(1.2, 0.1, 0.1), Eigen::Vector3d(1.7, 0.6, 0.9)));
  def.seabed_depth = 1.93;
  const OccupancyMap map(def);
  const std::string path = (std::filesystem::path(testing::TempDir()) / "docksim_sensing_roundtrip.bt").string();
  map.write_bt(path);
  const OccupancyMap back = OccupancyMap::read_bt(path);
  EXPECT_EQ(back.stats().occupied_voxels, map.stats().occupied_voxels);
  EXPECT_EQ(back.stats().leaf_nodes, map.stats().leaf_nodes);
  EXPECT_DOUBLE_EQ(back.resolution(), 0.05);
  EXPECT_TRUE(back.stats().occupied_bounds.isApprox(map.stats().occupied_bounds));
  const Eigen::Vector3d o(-0.8, 0.37, 0.41);
  for (const Eigen::Vector3d& d : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0.8, 0.1, 0.59).normalized(),
                                   Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 1, 0)}) {
    EXPECT_EQ(back.cast_ray(o, d, 10.0), map.cast_ray(o, d, 10.0));
  }
  // The file starts with OctoMap's binary header (what octovis looks for).
  std::FILE* f = std::fopen(path.c_str(), "rb");
  ASSERT_NE(f, nullptr);
  char header[29] = {};
  ASSERT_EQ(std::fread(header, 1, 28, f), 28u);
  std::fclose(f);
  EXPECT_EQ(std::string(header), "# Octomap OcTree binary file");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace docksim
