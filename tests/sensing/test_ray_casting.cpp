// Ranges against exact answers: a flat seabed, a box's faces across a fan, misses, the funnel.
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "docksim/kinematics.h"
#include "docksim/mesh.h"
#include "docksim/occupancy_map.h"
#include "docksim/sonar.h"
#include "scene_helpers.h"

namespace docksim {
namespace {

using test::box3;
using test::ray_box_distance;

constexpr double kR = 0.05;  // [m] resolution of every map here

// Does the ray hit the box surface at p_W at least 2 r from the edges of the face, at most 45 deg
// off its normal? There the voxelised face (within r/sqrt(2) of the true one along the normal,
// whatever the yaw) gives the range to within r.
bool clean_face_hit(const BoxObstacle& box, const Eigen::Vector3d& p_W, const Eigen::Vector3d& d_W) {
  const Eigen::AngleAxisd R_OW(-box.yaw, Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d p_O = R_OW * (p_W - box.center), d_O = R_OW * d_W;
  int face = 0;
  (p_O.cwiseAbs().array() / box.half_extents.array()).maxCoeff(&face);
  for (int j = 0; j < 3; ++j) {
    if (j != face && std::abs(p_O[j]) > box.half_extents[j] - 2.0 * kR) return false;
  }
  return std::abs(d_O[face]) >= std::cos(M_PI / 4);
}

OccupancyMap seabed_map(double depth) {
  MapSceneDef def = default_map_scene_def();
  def.resolution = kR;
  def.bounds = Eigen::AlignedBox3d(Eigen::Vector3d(-20, -20, 0), Eigen::Vector3d(20, 20, 12));
  def.seabed_depth = depth;
  return OccupancyMap(def);
}

// Altimeter over a flat seabed at depth D, at several poses and tilts: the beam (body +z) from
// the sensor at depth z_s meets the plane after (D - z_s) / (cos(roll) cos(pitch)). The seabed's
// upper voxel face is within r/2 of D (exactly D when D is a multiple of r), so the range is
// within r/2 / cos(tilt) <= r for tilts up to 60 deg, and exact (1e-5) for D = 10.
TEST(RayCasting, AltimeterOverFlatSeabed) {
  struct Pose { Eigen::Vector3d p; double roll, pitch, yaw; };
  const Pose poses[] = {
      {{0, 0, 2}, 0, 0, 0},         {{3.3, -7.1, 5.37}, 0, 0, 1.2}, {{-4, 2, 9.1}, 0.2, 0, 0},
      {{1, 1, 3}, 0, -0.35, 2.0},   {{-9, 12, 6.4}, 0.5, 0.3, -2.7}, {{5, 5, 1.05}, -0.6, 0.45, 0.4},
  };
  for (const double depth : {10.0, 10.013, 9.981}) {
    const OccupancyMap map = seabed_map(depth);
    SonarDef def = default_sonar_def();
    def.type = SonarDef::Type::kAltimeter;
    def.beams = 1;
    def.position_B = {0.4, 0.05, 0.12};
    def.max_range = 30.0;
    const Sonar altimeter(def, map);
    for (const Pose& pose : poses) {
      const Quat q_WB = quat_from_euler(pose.roll, pose.pitch, pose.yaw);
      const double z_s = altimeter.origin_W(pose.p, q_WB).z();
      const double expected = (depth - z_s) / (std::cos(pose.roll) * std::cos(pose.pitch));
      double range = 0.0;
      altimeter.scan_noiseless(pose.p, q_WB, std::span<double>(&range, 1));
      const double tolerance = depth == 10.0 ? 1e-5 : kR;  // 1e-5: beams along voxel faces (x = 0.4)
      EXPECT_NEAR(range, expected, tolerance) << "depth " << depth << " at z " << pose.p.z() << " roll "
                                              << pose.roll << " pitch " << pose.pitch;
    }
  }
}

// A box ahead of a 61-beam, 120 deg horizontal fan: each beam's range is the exact ray-box
// distance (or max range on a miss). Every beam lies between the exact ranges of the box grown
// and shrunk by r. Beams hitting a face 2 r from its edges and within 45 deg of its normal:
// within 1e-5 for the aligned box (faces on grid planes), within r for the yawed box.
TEST(RayCasting, BoxFacesAcrossAFan) {
  struct Case { BoxObstacle box; Eigen::Vector3d p; double yaw; double tolerance; };
  const Case cases[] = {
      {{{5, 0, 2}, {1, 3, 1}, 0.0}, {0, 0, 2.013}, 0.0, 1e-5},
      {{{5, 0, 2}, {1, 3, 1}, 0.0}, {4.6, -7.3, 1.61}, 1.45, 1e-5},
      {{{5.1, 0.4, 2}, {1, 2.5, 1}, 0.5}, {0, 0, 2.013}, 0.2, kR},
      {{{5.1, 0.4, 2}, {1, 2.5, 1}, -0.9}, {1.3, -0.8, 1.7}, -0.3, kR},
  };
  SonarDef def = default_sonar_def();
  def.beams = 61;
  def.fov = 120.0 * M_PI / 180.0;
  def.max_range = 20.0;
  for (const Case& c : cases) {
    MapSceneDef scene = default_map_scene_def();
    scene.bounds = Eigen::AlignedBox3d(Eigen::Vector3d(-2, -10, -1), Eigen::Vector3d(12, 10, 5));
    scene.boxes.push_back(c.box);
    const OccupancyMap map(scene);
    const Sonar fan(def, map);
    const Quat q_WB = quat_from_euler(0.0, 0.0, c.yaw);
    std::vector<double> ranges(61);
    fan.scan_noiseless(c.p, q_WB, ranges);
    int face_hits = 0, misses = 0;
    double max_error = 0.0;
    for (int i = 0; i < 61; ++i) {
      const Eigen::Vector3d o = fan.origin_W(c.p, q_WB), d = q_WB * fan.beam_directions_B()[i];
      const auto exact = ray_box_distance(o, d, c.box);
      const auto grown = ray_box_distance(o, d, c.box, kR), shrunk = ray_box_distance(o, d, c.box, -kR);
      const double lo = grown ? *grown : def.max_range, hi = shrunk ? *shrunk : def.max_range;
      EXPECT_GE(ranges[i], lo - 1e-9) << "beam " << i;
      EXPECT_LE(ranges[i], hi + 1e-9) << "beam " << i;
      if (exact && clean_face_hit(c.box, o + *exact * d, d)) {
        EXPECT_NEAR(ranges[i], *exact, c.tolerance) << "beam " << i;
        max_error = std::max(max_error, std::abs(ranges[i] - *exact));
        ++face_hits;
      } else if (!grown) {
        EXPECT_EQ(ranges[i], def.max_range) << "beam " << i;
        ++misses;
      }
    }
    std::printf("box yaw %+.2f, sonar at (%.1f, %.1f) yaw %+.2f: %d clean face hits (max error %.4f m), %d misses\n",
                c.box.yaw, c.p.x(), c.p.y(), c.yaw, face_hits, max_error, misses);
    EXPECT_GE(face_hits, 10);
    EXPECT_GE(misses, 5);
  }
}

// Rays that meet nothing report max range: away from the geometry, beside it, in an empty map.
TEST(RayCasting, MissReturnsMaxRange) {
  MapSceneDef def = default_map_scene_def();
  def.bounds = box3(-5.0, 5.0);
  def.boxes.push_back({Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(0.5), 0.3});
  const OccupancyMap map(def);
  EXPECT_EQ(map.cast_ray({-3, 0, 0}, {-1, 0, 0}, 7.5), 7.5);                       // pointing away
  EXPECT_EQ(map.cast_ray({-3, 1.2, 0}, {1, 0, 0}, 7.5), 7.5);                      // passing beside
  EXPECT_EQ(map.cast_ray({-300, 0, 0}, {1, 0, 0}, 50.0), 50.0);                    // too short
  EXPECT_NEAR(map.cast_ray({-300, 0, 0}, {1, 0, 0}, 1000.0), 300.0 - 0.5 / std::cos(0.3), kR);
  EXPECT_EQ(map.cast_ray({0, 0, 0}, {1, 0, 0}, 3.0), 0.0);                         // inside the solid

  MapSceneDef empty = default_map_scene_def();
  empty.bounds = box3(-5.0, 5.0);
  const OccupancyMap nothing(empty);
  EXPECT_EQ(nothing.stats().occupied_voxels, 0u);
  EXPECT_EQ(nothing.cast_ray({0, 0, 0}, {0, 0, 1}, 12.0), 12.0);
}

// The hierarchical walk (cast_ray) and OctoMap's voxel-by-voxel castRay find the same voxel:
// random rays through a scene of a station, a seabed, a box and a cylinder.
TEST(RayCasting, HierarchicalWalkMatchesOctomapCastRay) {
  MeshDef mesh_def = default_mesh_def();
  mesh_def.path = DOCKSIM_SOURCE_DIR "/assets/stations/funnel_station.obj";
  mesh_def.position_W = {0.0, 0.0, 2.0};
  mesh_def.yaw = 0.4;
  MapSceneDef def = default_map_scene_def();
  def.meshes.push_back(load_mesh(mesh_def));
  def.bounds = Eigen::AlignedBox3d(Eigen::Vector3d(-8, -8, -1), Eigen::Vector3d(8, 8, 6));
  def.seabed_depth = 5.013;
  def.boxes.push_back({{-4, 3, 3}, {0.7, 0.4, 1.2}, 0.8});
  def.cylinders.push_back({{3, -4, 4}, 0.6, 2.0});
  const OccupancyMap map(def);

  std::mt19937_64 gen(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> normal;
  int same = 0, hits = 0;
  const int rays = 20000;
  for (int i = 0; i < rays; ++i) {
    const Eigen::Vector3d o(6.0 * u(gen), 6.0 * u(gen), 2.0 + 2.0 * u(gen));
    const Eigen::Vector3d d = Eigen::Vector3d(normal(gen), normal(gen), normal(gen)).normalized();
    const double fast = map.cast_ray(o, d, 12.0), reference = map.cast_ray_octomap(o, d, 12.0);
    hits += reference < 12.0;
    same += std::abs(fast - reference) <= 1e-9;
    EXPECT_NEAR(fast, reference, std::sqrt(3.0) * kR) << "ray " << i;
  }
  std::printf("%d of %d rays agree to 1e-9 m (%d hits)\n", same, rays, hits);
  EXPECT_GE(same, rays * 999 / 1000);
  EXPECT_GT(hits, rays / 4);
}

// The shipped funnel station: the opening and bore are free, the back plate (inner face x = 0)
// and the cone wall stop rays. Mesh surfaces are a voxel shell that starts at most r sqrt(3)
// (along the normal) in front of the true wall.
TEST(RayCasting, FunnelStationOpeningIsFree) {
  MeshDef mesh_def = default_mesh_def();
  mesh_def.path = DOCKSIM_SOURCE_DIR "/assets/stations/funnel_station.obj";
  MapSceneDef def = default_map_scene_def();
  def.meshes.push_back(load_mesh(mesh_def));
  def.bounds = Eigen::AlignedBox3d(Eigen::Vector3d(-3.0, -1.0, -1.0), Eigen::Vector3d(0.5, 1.0, 1.0));
  const OccupancyMap map(def);
  std::printf("funnel station at %.2f m: %llu voxels, %zu leaves, %.2f MB\n", def.resolution,
              static_cast<unsigned long long>(map.stats().occupied_voxels), map.stats().leaf_nodes,
              map.stats().memory_bytes / 1e6);
  EXPECT_TRUE(map.stats().occupied_bounds.isApprox(
      Eigen::AlignedBox3d(Eigen::Vector3d(-2.60, -0.60, -0.60), Eigen::Vector3d(0.05, 0.60, 0.60)), 1e-6));

  // Down the axis from 4 m in front of the mouth, and parallel to it inside the bore.
  for (const Eigen::Vector3d& o : {Eigen::Vector3d(-4, 0, 0), Eigen::Vector3d(-4, 0.1, 0),
                                   Eigen::Vector3d(-4, 0, -0.1), Eigen::Vector3d(-4, 0.07, 0.07)}) {
    const double range = map.cast_ray(o, Eigen::Vector3d::UnitX(), 10.0);
    EXPECT_NEAR(range, 4.0, kR) << o.transpose();
    std::printf("axial ray from (%.2f, %.2f, %.2f): %.6f m to the back plate\n", o.x(), o.y(), o.z(), range);
  }
  // Outside the rim: nothing.
  EXPECT_EQ(map.cast_ray({-4, 0, 0.8}, Eigen::Vector3d::UnitX(), 10.0), 10.0);

  // At the cone wall. The inner surface in the plane z = 0 (a vertex line of the 64-gon) is the
  // line from (-2.6, 0.55) to (-1.8, 0.17); its unit normal into the bore is n = (-0.429, -0.903).
  const Eigen::Vector2d wall_a(-2.6, 0.55), wall_b(-1.8, 0.17);
  const Eigen::Vector2d along = (wall_b - wall_a).normalized(), n(along.y(), -along.x());
  auto exact_wall = [&](const Eigen::Vector2d& o, const Eigen::Vector2d& d) {
    return (wall_a - o).dot(n) / d.dot(n);  // ray-line distance
  };
  struct WallRay { Eigen::Vector2d o, d; };
  const WallRay rays[] = {
      {{-2.2, 0.0}, -n},                                           // square on to the wall
      {{-4.0, 0.0}, (Eigen::Vector2d(-2.2, 0.36) - Eigen::Vector2d(-4.0, 0.0)).normalized()},  // through the mouth
      {{-4.0, 0.4}, {1.0, 0.0}},                                   // parallel to the axis
  };
  for (const WallRay& w : rays) {
    const double exact = exact_wall(w.o, w.d);
    const double range = map.cast_ray({w.o.x(), w.o.y(), 0.0}, {w.d.x(), w.d.y(), 0.0}, 10.0);
    const double cos_incidence = std::abs(w.d.dot(n));
    EXPECT_LE(range, exact + 1e-9) << "from " << w.o.transpose();
    EXPECT_GE(range, exact - std::sqrt(3.0) * kR / cos_incidence) << "from " << w.o.transpose();
    std::printf("cone wall from (%.1f, %.2f): range %.4f m, exact %.4f m\n", w.o.x(), w.o.y(), range, exact);
  }
}

}  // namespace
}  // namespace docksim
