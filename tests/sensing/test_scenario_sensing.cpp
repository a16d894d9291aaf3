// Scenario and vehicle files with a `map` and `sensors`: defaults, merging, collisions, and the
// one clear message (file:line:col: key: problem) of every bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>

#include "docksim/env.h"
#include "sensing_scenarios.h"

using namespace docksim;
using test::load_error;
using test::sensing_yaml;
using test::where_in;

namespace {

#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

constexpr double kDeg = std::numbers::pi / 180.0;

// The message of a bad file, checked to start at the file, line and column of `needle`.
void expect_error(const std::string& name, const std::string& yaml, const std::string& needle, std::size_t offset,
                  const std::string& key_and_problem) {
  const std::string e = load_error(name, yaml);
  EXPECT_HAS(e, name + ":" + where_in(yaml, needle, offset) + ": " + key_and_problem);
}

const char* kFan = "sensors:\n  - {name: fan, type: multibeam_fan, beams: 8, fov_deg: 90, max_range: 12}\n";

}  // namespace

TEST(ScenarioSensing, DefaultsWithoutAMapSection) {
  const ScenarioDef s = load_scenario(test::source_path("scenarios/paper-2d.yaml"));
  EXPECT_TRUE(s.sensors.empty());
  EXPECT_FALSE(s.task.observe_sonar);
  const MapSceneDef& m = s.map_scene;
  EXPECT_EQ(m.resolution, 0.05);
  ASSERT_EQ(m.meshes.size(), 1u);  // the station, always
  EXPECT_EQ(m.meshes[0].triangles.size(), s.station_mesh_W->triangles.size());
  EXPECT_FALSE(m.seabed_depth || m.seabed_mesh);
  // The workspace (+-9 m, planar: the station depth 2 m) grown by 2 m.
  EXPECT_TRUE(m.bounds.min().isApprox(Vec3(-11, -11, 0)));
  EXPECT_TRUE(m.bounds.max().isApprox(Vec3(11, 11, 4)));
  EXPECT_TRUE(s.obstacle_meshes_W.empty());
  EXPECT_EQ(compile_scenario(s)->static_meshes.size(), 1u);
}

TEST(ScenarioSensing, MapSectionIsRead) {
  const std::string yaml = sensing_yaml(
      "map:\n"
      "  resolution: 0.1\n"
      "  margin: 1.0\n"
      "  seabed: {depth: 7.5}\n"
      "  obstacles:\n"
      "    - box: {center: [3, 5, 2], half_extents: [0.5, 1, 1.5], yaw_deg: 30}\n"
      "    - cylinder: {center: [-3, -6, 2], radius: 0.4, height: 3}\n"
      "    - mesh: {file: " + test::source_path("tests/mesh/data/box.obj") + ", scale: 0.5, pose: {position: [5, -5, 2]}}\n",
      "6dof");
  const ScenarioDef s = test::scenario_from_yaml("map.yaml", yaml);
  const MapSceneDef& m = s.map_scene;
  EXPECT_EQ(m.resolution, 0.1);
  EXPECT_EQ(*m.seabed_depth, 7.5);
  ASSERT_EQ(m.boxes.size(), 1u);
  EXPECT_EQ(m.boxes[0].center, Vec3(3, 5, 2));
  EXPECT_EQ(m.boxes[0].half_extents, Vec3(0.5, 1, 1.5));
  EXPECT_NEAR(m.boxes[0].yaw, 30 * kDeg, 1e-15);
  ASSERT_EQ(m.cylinders.size(), 1u);
  EXPECT_EQ(m.cylinders[0].radius, 0.4);
  ASSERT_EQ(m.meshes.size(), 2u);  // station + the mesh obstacle
  // Bounds: workspace (z in S [-3, 3] -> world [-1, 5]) + 1 m, then down to the seabed layer.
  EXPECT_TRUE(m.bounds.min().isApprox(Vec3(-10, -10, -2)));
  EXPECT_TRUE(m.bounds.max().isApprox(Vec3(10, 10, 7.6)));
  // Obstacles as triangle meshes (collisions, drawing): the box's area exactly, the 24-gon
  // cylinder's within its polygon error.
  ASSERT_EQ(s.obstacle_meshes_W.size(), 3u);
  EXPECT_NEAR(s.obstacle_meshes_W[0].area(), 8 * (0.5 * 1 + 1 * 1.5 + 1.5 * 0.5), 1e-9);
  EXPECT_TRUE(s.obstacle_meshes_W[0].bounds().contains(Vec3(3, 5, 0.5 + 1e-9)));
  const double cyl = 2 * std::numbers::pi * 0.4 * (0.4 + 3);
  EXPECT_NEAR(s.obstacle_meshes_W[1].area(), cyl, 0.02 * cyl);
  ASSERT_TRUE(s.seabed_mesh_W.has_value());
  EXPECT_EQ(compile_scenario(s)->static_meshes.size(), 5u);  // station, 3 obstacles, seabed
  ScenarioDef off = test::scenario_from_yaml("map_off.yaml", test::sensing_yaml("map:\n  collisions: false\n  seabed: {depth: 7.5}\n"));
  EXPECT_EQ(compile_scenario(off)->static_meshes.size(), 1u);
}

TEST(ScenarioSensing, ExplicitBoundsAreKept) {
  const ScenarioDef s = test::scenario_from_yaml(
      "bounds.yaml", sensing_yaml("map:\n  bounds: {min: [-5, -4, 0], max: [5, 4, 6]}\n  seabed: {depth: 5}\n"));
  EXPECT_EQ(s.map_scene.bounds.min(), Vec3(-5, -4, 0));
  EXPECT_EQ(s.map_scene.bounds.max(), Vec3(5, 4, 6));
}

TEST(ScenarioSensing, SensorKeys) {
  const std::string yaml = sensing_yaml(
      "sensors:\n"
      "  - name: fls\n"
      "    type: forward_looking\n"
      "    pose: {position: [1.2, 0, 0.1], pitch_deg: -20, yaw: 0.1}\n"
      "    beams: 16\n"
      "    fov_deg: 60\n"
      "    max_range: 25\n"
      "    range_noise_std: 0.03\n"
      "    update_rate_hz: 4\n"
      "  - {type: altimeter}\n"
      "  - {type: multibeam_fan, fov_deg: 360}\n");
  const ScenarioDef s = test::scenario_from_yaml("keys.yaml", yaml);
  ASSERT_EQ(s.sensors.size(), 3u);
  const SonarDef& f = s.sensors[0].sonar;
  EXPECT_EQ(s.sensors[0].name, "fls");
  EXPECT_EQ(f.type, SonarDef::Type::kForwardLooking);
  EXPECT_EQ(f.position_B, Vec3(1.2, 0, 0.1));
  EXPECT_NEAR(f.pitch, -20 * kDeg, 1e-15);
  EXPECT_EQ(f.yaw, 0.1);
  EXPECT_EQ(f.beams, 16);
  EXPECT_NEAR(f.fov, 60 * kDeg, 1e-15);
  EXPECT_EQ(f.max_range, 25.0);
  EXPECT_EQ(f.range_noise_std, 0.03);
  EXPECT_EQ(f.update_rate_hz, 4.0);
  EXPECT_EQ(s.sensors[1].name, "sonar1");  // default names: sonar<index>
  EXPECT_EQ(s.sensors[1].sonar.beams, 1);  // an altimeter's one beam
  EXPECT_EQ(s.sensors[2].name, "sonar2");
  EXPECT_EQ(s.sensors[2].sonar.beams, 64);  // defaults: 64 beams, 20 m, no noise, 10 Hz
  EXPECT_EQ(s.sensors[2].sonar.fov, 2 * std::numbers::pi);
  EXPECT_EQ(s.sensors[2].sonar.max_range, 20.0);
  EXPECT_EQ(s.sensors[2].sonar.range_noise_std, 0.0);
  EXPECT_EQ(s.sensors[2].sonar.update_rate_hz, 10.0);
}

// Sensors in the vehicle file; the scenario replaces one by name and adds another.
TEST(ScenarioSensing, VehicleSensorsAndScenarioOverrides) {
  std::ifstream in(test::source_path("assets/vehicles/deepleng.yaml"));
  std::string vehicle((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  vehicle += "sensors:\n"
             "  - {name: alt, type: altimeter, pose: {position: [0, 0, 0.14]}, max_range: 30}\n"
             "  - {name: fan, type: multibeam_fan, beams: 8}\n";
  const std::string vpath = test::write_temp("sonar_vehicle.yaml", vehicle);
  const VehicleDef v = load_vehicle(vpath);
  ASSERT_EQ(v.sensors.size(), 2u);
  EXPECT_EQ(v.sensors[0].sonar.position_B, Vec3(0, 0, 0.14));
  std::string yaml = sensing_yaml(
      "sensors:\n"
      "  - {name: fan, type: multibeam_fan, beams: 24, max_range: 9}\n"
      "  - {type: forward_looking, beams: 4}\n");
  yaml.replace(yaml.find(test::source_path("assets/vehicles/deepleng.yaml")),
               test::source_path("assets/vehicles/deepleng.yaml").size(), vpath);
  const ScenarioDef s = test::scenario_from_yaml("override.yaml", yaml);
  ASSERT_EQ(s.sensors.size(), 3u);
  EXPECT_EQ(s.sensors[0].name, "alt");
  EXPECT_EQ(s.sensors[1].name, "fan");
  EXPECT_EQ(s.sensors[1].sonar.beams, 24);  // the scenario's
  EXPECT_EQ(s.sensors[1].sonar.max_range, 9.0);
  EXPECT_EQ(s.sensors[2].name, "sonar2");
  EXPECT_EQ(s.sensors[2].sonar.type, SonarDef::Type::kForwardLooking);
}

// A UUV Simulator vehicle file (z up, y port): positions and the mount convert like the rest.
TEST(ScenarioSensing, UuvConventionConvertsTheMount) {
  const std::string yaml = std::string("convention: uuv\n") + test::kUndampedTorpedo +
                           "sensors:\n  - {type: forward_looking, pose: {position: [1, 0.1, 0.2], pitch_deg: 30, "
                           "yaw_deg: 10, roll_deg: 5}, beams: 3}\n";
  const VehicleDef v = test::vehicle_from_yaml("uuv_sonar.yaml", yaml);
  ASSERT_EQ(v.sensors.size(), 1u);
  const SonarDef& d = v.sensors[0].sonar;
  EXPECT_EQ(d.position_B, Vec3(1, -0.1, -0.2));
  EXPECT_NEAR(d.roll, 5 * kDeg, 1e-15);
  EXPECT_NEAR(d.pitch, -30 * kDeg, 1e-15);
  EXPECT_NEAR(d.yaw, -10 * kDeg, 1e-15);
}

TEST(ScenarioSensing, MapErrors) {
  auto map = [](const std::string& body) { return sensing_yaml("map:\n" + body); };
  std::string y = map("  resolution: 0\n");
  expect_error("res0.yaml", y, "resolution: 0", 12, "map.resolution: out of range (got 0, expected a value in (0, inf])");
  y = map("  resolution: -0.05\n");
  expect_error("resneg.yaml", y, "resolution: -0.05", 12, "map.resolution: out of range (got -0.05");
  y = map("  resolutoin: 0.1\n");
  expect_error("typo.yaml", y, "resolutoin", 0, "map.resolutoin: unknown key (did you mean 'resolution'?)");
  y = map("  seabed: {depth: 5, mesh: {file: x.obj}}\n");
  expect_error("both.yaml", y, "{depth: 5", 0, "map.seabed: expected either depth");
  y = map("  bounds: {min: [-5, -5, 0], max: [5, -6, 6]}\n");
  expect_error("bounds.yaml", y, "{min:", 0, "map.bounds: min must be < max on every axis (got min [-5, -5, 0], max [5, -6, 6])");
  y = map("  margin: 3\n  bounds: {min: [-9, -9, 0], max: [9, 9, 4]}\n");
  expect_error("margin.yaml", y, "margin: 3", 8, "map.margin: margin grows the default bounds: give bounds or margin, not both");
  y = map("  bounds: {min: [-9, -9, 0], max: [9, 9, 4]}\n  seabed: {depth: 6}\n");
  expect_error("outside.yaml", y, "depth: 6", 7, "map.seabed.depth: lies outside the bounds' z range (got 6, expected 0 .. 4)");
  y = map("  resolution: 0.0005\n  seabed: {depth: 6}\n");  // the flat layer would need ~2e9 voxels
  expect_error("fine.yaml", y, "depth: 6", 7, "map.seabed.depth: needs about");
  EXPECT_HAS(load_error("fine.yaml", y), "use a coarser resolution or smaller bounds");
  y = map("  obstacles:\n    - box: {center: [3, 3, 2], half_extents: [1, 0, 1]}\n");
  expect_error("box.yaml", y, "[1, 0, 1]", 0, "map.obstacles[0].box.half_extents: out of range (got [1, 0, 1], expected three half extents > 0 [m])");
  y = map("  obstacles:\n    - cylinder: {center: [3, 3, 2], radius: -1, height: 2}\n");
  expect_error("cyl.yaml", y, "-1, height", 0, "map.obstacles[0].cylinder.radius: out of range (got -1");
  y = map("  obstacles:\n    - sphere: {center: [3, 3, 2]}\n");
  expect_error("sphere.yaml", y, "sphere", 0, "map.obstacles[0].sphere: unknown key");
  // A mesh with no faces: only vertices in the file.
  const std::string empty_obj = test::write_temp("no_faces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  y = map("  obstacles:\n    - mesh: {file: " + empty_obj + "}\n");
  EXPECT_HAS(load_error("noface.yaml", y), "noface.yaml:" + where_in(y, "{file: " + empty_obj, 0) + ": map.obstacles[0].mesh: ");
  EXPECT_HAS(load_error("noface.yaml", y), "no_faces.obj' contains no faces");
  y = map("  seabed: {mesh: {file: " + empty_obj + "}}\n");
  EXPECT_HAS(load_error("noface_seabed.yaml", y), "map.seabed.mesh: ");
  EXPECT_HAS(load_error("noface_seabed.yaml", y), "no_faces.obj' contains no faces");
}

TEST(ScenarioSensing, GeometryErrors) {
  // A colliding obstacle on the fixed start (-7, 0, 0) in S = (-7, 0, 2) in the world.
  std::string y = sensing_yaml("map:\n  obstacles:\n    - box: {center: [-6, 0, 2], half_extents: [0.5, 0.5, 0.5]}\n");
  expect_error("onstart.yaml", y, "{type: fixed", 0,
               "task.spawn: the spawn region overlaps obstacle map.obstacles[0] (got a start at (-7, 0, 0)");
  y = sensing_yaml("map:\n  collisions: false\n  obstacles:\n    - box: {center: [-6, 0, 2], half_extents: [0.5, 0.5, 0.5]}\n");
  EXPECT_EQ(load_error("nocollide.yaml", y), "no error");  // seen by the sensors only
  y = sensing_yaml("map:\n  seabed: {depth: 2.5}\n");  // 0.5 m under a vehicle at 2 m
  expect_error("shallow.yaml", y, "{type: fixed", 0, "task.spawn: the spawn region overlaps the seabed");
  y = sensing_yaml("", "planar", "[-7, 0, 0]", "  observe_sonar: true\n");
  expect_error("nosensors.yaml", y, "true", 0, "task.observe_sonar: observe_sonar is true but no sensors are defined");
}

TEST(ScenarioSensing, SensorErrors) {
  auto one = [](const std::string& entry) { return sensing_yaml("sensors:\n  - " + entry + "\n"); };
  std::string y = one("{type: multibeam_fan, beams: 0}");
  expect_error("beams0.yaml", y, "beams: 0}", 7, "sensors[0].beams: out of range (got 0, expected an integer in [1, 4096], the limit)");
  y = one("{type: forward_looking, beams: -3}");
  expect_error("beamsneg.yaml", y, "beams: -3", 7, "sensors[0].beams: out of range (got -3, expected an integer in [1, 4096], the limit)");
  y = one("{type: multibeam_fan, fov: 0}");
  expect_error("fov0.yaml", y, "fov: 0}", 5,
               "sensors[0].fov: field of view out of range (got 0 rad = 0 deg, expected (0, 2 pi] rad = (0, 360] deg)");
  y = one("{type: multibeam_fan, fov: 7}");
  expect_error("fov7.yaml", y, "fov: 7}", 5, "sensors[0].fov: field of view out of range (got 7 rad = 401.07 deg");
  y = one("{type: multibeam_fan, fov_deg: 361}");
  expect_error("fov361.yaml", y, "fov_deg: 361", 9, "sensors[0].fov_deg: field of view out of range (got 6.30064 rad = 361 deg");
  y = one("{type: multibeam_fan, fov_deg: -10}");
  expect_error("fovneg.yaml", y, "fov_deg: -10", 9, "sensors[0].fov_deg: field of view out of range");
  y = one("{type: multibeam_fan, fov: 1, fov_deg: 60}");
  expect_error("fovboth.yaml", y, "fov_deg: 60", 9, "sensors[0].fov_deg: give either fov [rad] or fov_deg [deg], not both");
  y = one("{type: multibeam-fan}");
  expect_error("type.yaml", y, "multibeam-fan}", 0,
               "sensors[0].type: unknown sensor type (got 'multibeam-fan', did you mean 'multibeam_fan'?, expected "
               "multibeam_fan, forward_looking or altimeter)");
  y = one("{type: lidar}");
  expect_error("type3.yaml", y, "lidar}", 0,
               "sensors[0].type: unknown sensor type (got 'lidar', expected multibeam_fan, forward_looking or altimeter)");
  y = one("{type: altimiter}");
  expect_error("type2.yaml", y, "altimiter", 0,
               "sensors[0].type: unknown sensor type (got 'altimiter', did you mean 'altimeter'?");
  y = one("{type: altimeter, beams: 2}");
  expect_error("alt2.yaml", y, "beams: 2", 7, "sensors[0].beams: an altimeter has exactly 1 beam (got 2");
  y = one("{type: altimeter, fov_deg: 10}");
  expect_error("altfov.yaml", y, "fov_deg: 10", 9, "sensors[0].fov_deg: an altimeter has one beam along +z of its mount");
  y = one("{type: altimeter, max_range: 0}");
  expect_error("range.yaml", y, "max_range: 0", 11, "sensors[0].max_range: out of range (got 0, expected a value in (0, inf])");
  y = one("{type: altimeter, range_noise_std: -0.1}");
  expect_error("noise.yaml", y, "range_noise_std: -0.1", 17, "sensors[0].range_noise_std: out of range (got -0.1");
  y = one("{type: altimeter, update_rate_hz: 0}");
  expect_error("rate.yaml", y, "update_rate_hz: 0", 16, "sensors[0].update_rate_hz: out of range (got 0");
  y = one("{type: multibeam_fan, beams: 100000}");
  expect_error("beams.yaml", y, "beams: 100000", 7,
               "sensors[0].beams: out of range (got 100000, expected an integer in [1, 4096], the limit)");
  y = one("{type: altimeter, beam: 1}");
  expect_error("key.yaml", y, "beam:", 0, "sensors[0].beam: unknown key (did you mean 'beams'?)");
  y = one("{name: my sonar, type: altimeter}");
  expect_error("name.yaml", y, "my sonar", 0, "sensors[0].name: a sensor name may hold letters, digits and '_' only");
  y = sensing_yaml("sensors:\n  - {name: a, type: altimeter}\n  - {name: a, type: multibeam_fan}\n");
  expect_error("dup.yaml", y, "a, type: multibeam_fan", 0, "sensors[1].name: sensor name used twice in this list (got 'a'");
  y = sensing_yaml("sensors: {type: altimeter}\n");
  expect_error("list.yaml", y, "sensors: {type", 9, "sensors: expected a list of sensors (got a map)");
}

// Every environment made from one loaded scenario uses one map; an edited copy gets its own.
TEST(ScenarioSensing, MapIsBuiltOncePerScenario) {
  auto s = test::sensing_scenario("cache.yaml", sensing_yaml(kFan));
  const OccupancyMap a = scenario_map(*s), b = scenario_map(*s);
  EXPECT_EQ(&a.stats(), &b.stats());  // one tree behind both handles
  DockingEnv e1(s), e2(s);
  EXPECT_EQ(e1.sensor_count(), 1u);
  ScenarioDef copy = *s;
  EXPECT_EQ(&scenario_map(copy).stats(), &a.stats());
  copy.map_scene.resolution = 0.1;
  const OccupancyMap c = scenario_map(copy);
  EXPECT_NE(&c.stats(), &a.stats());
  EXPECT_EQ(c.resolution(), 0.1);
  EXPECT_EQ(&scenario_map(copy).stats(), &c.stats());
}
