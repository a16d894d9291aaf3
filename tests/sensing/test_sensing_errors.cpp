// Bad map and sonar definitions give clear errors naming the field and the value.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "docksim/error.h"
#include "docksim/occupancy_map.h"
#include "docksim/sonar.h"
#include "scene_helpers.h"

namespace docksim {
namespace {

using test::box3;

// The message of the std::invalid_argument thrown by f ("" and a failure if none).
std::string invalid_argument_text(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "no std::invalid_argument thrown";
  return "";
}

MapSceneDef good_scene() {
  MapSceneDef def = default_map_scene_def();
  def.bounds = box3(-2.0, 2.0);
  def.boxes.push_back({Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(0.5), 0.0});
  return def;
}

std::string map_error(const MapSceneDef& def) {
  return invalid_argument_text([&] { OccupancyMap map(def); });
}

TEST(SensingErrors, MeshWithNoFaces) {
  MapSceneDef def = good_scene();
  def.meshes.push_back(test::cube_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()));
  def.meshes.emplace_back();
  def.meshes.back().vertices = {Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
  EXPECT_EQ(map_error(def),
            "map.meshes[1]: mesh has no faces (got 0 triangles and 3 vertices, expected at least 1 triangle)");
  def.meshes.pop_back();
  def.seabed_mesh = TriangleMesh{};
  EXPECT_EQ(map_error(def),
            "map.seabed_mesh: mesh has no faces (got 0 triangles and 0 vertices, expected at least 1 triangle)");
  def.seabed_mesh.reset();
  def.meshes[0].triangles[3] = Eigen::Vector3i(0, 1, 8);
  EXPECT_EQ(map_error(def), "map.meshes[0]: triangle 3 indexes a vertex out of range (got [0, 1, 8], expected 0..7)");
  def.meshes[0] = test::cube_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  def.meshes[0].vertices[2].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(map_error(def), "map.meshes[0]: vertex 2 is not finite (got [0, nan, 0])");
}

TEST(SensingErrors, Resolution) {
  MapSceneDef def = good_scene();
  for (const auto& [r, text] : {std::pair{0.0, "0"}, std::pair{-0.05, "-0.05"},
                                std::pair{std::numeric_limits<double>::infinity(), "inf"}}) {
    def.resolution = r;
    EXPECT_EQ(map_error(def), std::string("map.resolution: must be finite and > 0 (got ") + text + ")");
  }
  def.resolution = std::nan("");
  EXPECT_EQ(map_error(def), "map.resolution: must be finite and > 0 (got nan)");
}

TEST(SensingErrors, BoundsAndPrimitives) {
  MapSceneDef def = good_scene();
  def.bounds = Eigen::AlignedBox3d();
  EXPECT_EQ(map_error(def), "map.bounds: is empty (expected a region to map with min < max on every axis)");
  def.bounds = Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, 2), Eigen::Vector3d(1, 1, 2));
  EXPECT_EQ(map_error(def), "map.bounds: is empty or flat (got min [-1, -1, 2], max [1, 1, 2], expected min < "
                            "max on every axis)");
  def.bounds = Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, 2.03), Eigen::Vector3d(1, 1, 2.07));
  EXPECT_EQ(map_error(def), "map.bounds: holds no voxel centre (got min [-1, -1, 2.03], max [1, 1, 2.07], "
                            "resolution 0.05 m)");
  def.bounds = box3(-5000.0, 5.0);
  EXPECT_NE(map_error(def).find("map.bounds: reaches beyond OctoMap's key range"), std::string::npos);

  def = good_scene();
  def.boxes[0].half_extents.y() = 0.0;
  EXPECT_EQ(map_error(def), "map.boxes[0].half_extents: must be finite and > 0 (got [0.5, 0, 0.5])");
  def = good_scene();
  def.cylinders.push_back({Eigen::Vector3d::Zero(), -1.0, 1.0});
  EXPECT_EQ(map_error(def), "map.cylinders[0].radius: must be finite and > 0 (got -1)");
  def = good_scene();
  def.seabed_depth = 3.5;
  EXPECT_EQ(map_error(def), "map.seabed_depth: lies outside the bounds' z range (got 3.5, expected -2 .. 2)");
  def = good_scene();
  def.bounds = box3(-6.0, 6.0);
  def.boxes[0].half_extents = Eigen::Vector3d::Constant(5.0);
  def.resolution = 0.001;
  EXPECT_EQ(map_error(def), "map.boxes[0]: needs about 1200000000 voxels at resolution 0.001 m (at most 200000000): "
                            "use a coarser resolution or smaller bounds");
}

// With a source location the same problems are LoadErrors: file:line:col: key: problem.
TEST(SensingErrors, LoadErrorAtTheScenarioKey) {
  MapSceneDef def = good_scene();
  def.resolution = -1.0;
  def.where = SourceLocation{"scenarios/pyramid-3d.yaml", 12, 3};
  def.key_path = "sensing.map";
  try {
    OccupancyMap map(def);
    FAIL() << "no LoadError";
  } catch (const LoadError& e) {
    EXPECT_STREQ(e.what(), "scenarios/pyramid-3d.yaml:12:3: sensing.map.resolution: must be finite and > 0 (got -1)");
    EXPECT_EQ(e.key_path(), "sensing.map.resolution");
  }
  SonarDef sonar = default_sonar_def();
  sonar.beams = 0;
  sonar.where = SourceLocation{"assets/vehicles/deepleng.yaml", 40, 5};
  sonar.key_path = "sensors[0]";
  const OccupancyMap map(good_scene());
  EXPECT_THROW(Sonar(sonar, map), LoadError);
  try {
    Sonar s(sonar, map);
  } catch (const LoadError& e) {
    EXPECT_STREQ(e.what(), "assets/vehicles/deepleng.yaml:40:5: sensors[0].beams: must be > 0 (got 0)");
  }
}

TEST(SensingErrors, BinaryFiles) {
  const std::string missing = testing::TempDir() + "docksim_no_such_map.bt";
  try {
    OccupancyMap::read_bt(missing);
    FAIL() << "no LoadError";
  } catch (const LoadError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": OctoMap file does not exist or is not a regular file");
  }
  const std::string garbage = testing::TempDir() + "docksim_garbage_map.bt";
  {
    std::ofstream out(garbage);
    out << "solid cube\nfacet normal 0 0 1\n";
  }
  try {
    OccupancyMap::read_bt(garbage);
    FAIL() << "no LoadError";
  } catch (const LoadError& e) {
    EXPECT_EQ(std::string(e.what()), garbage + ": cannot read an OctoMap binary OcTree (.bt) from this file");
  }
  std::remove(garbage.c_str());
  const OccupancyMap map(good_scene());
  try {
    map.write_bt("/nonexistent-dir/map.bt");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent-dir/map.bt: cannot create the OctoMap file: /nonexistent-dir is not a directory");
  }
}

TEST(SensingErrors, SonarDefinition) {
  const OccupancyMap map(good_scene());
  auto sonar_error = [&](const SonarDef& def) { return invalid_argument_text([&] { Sonar s(def, map); }); };
  SonarDef def = default_sonar_def();
  def.beams = 0;
  EXPECT_EQ(sonar_error(def), "sonar.beams: must be > 0 (got 0)");
  def.beams = -3;
  EXPECT_EQ(sonar_error(def), "sonar.beams: must be > 0 (got -3)");
  def = default_sonar_def();
  def.fov = 0.0;
  EXPECT_EQ(sonar_error(def), "sonar.fov: must be in (0, 2 pi] rad (got 0 rad = 0 deg)");
  def.fov = -0.5;
  EXPECT_EQ(sonar_error(def), "sonar.fov: must be in (0, 2 pi] rad (got -0.5 rad = -28.65 deg)");
  def.fov = 7.0;
  EXPECT_EQ(sonar_error(def), "sonar.fov: must be in (0, 2 pi] rad (got 7 rad = 401.1 deg)");
  def.fov = std::nan("");
  EXPECT_EQ(sonar_error(def), "sonar.fov: must be in (0, 2 pi] rad (got nan rad = nan deg)");
  def.fov = 2.0 * std::numbers::pi;
  EXPECT_NO_THROW(Sonar(def, map));
  def = default_sonar_def();
  def.type = SonarDef::Type::kForwardLooking;
  def.fov = 6.3;
  EXPECT_EQ(sonar_error(def), "sonar.fov: must be in (0, 2 pi] rad (got 6.3 rad = 361 deg)");
  def = default_sonar_def();
  def.max_range = 0.0;
  EXPECT_EQ(sonar_error(def), "sonar.max_range: must be finite and > 0 (got 0)");
  def = default_sonar_def();
  def.range_noise_std = -0.1;
  EXPECT_EQ(sonar_error(def), "sonar.range_noise_std: must be finite and >= 0 (got -0.1)");
  def = default_sonar_def();
  def.update_rate_hz = 0.0;
  EXPECT_EQ(sonar_error(def), "sonar.update_rate_hz: must be finite and > 0 (got 0)");
  def = default_sonar_def();
  def.type = SonarDef::Type::kAltimeter;
  EXPECT_EQ(sonar_error(def), "sonar.beams: an altimeter has exactly 1 beam (got 64)");
  def.beams = 1;
  def.fov = -1.0;  // not used by an altimeter
  EXPECT_NO_THROW(Sonar(def, map));
}

}  // namespace
}  // namespace docksim
