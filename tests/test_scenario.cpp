// Scenario files: the shipped ones load; every kind of bad input gives its one clear message.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <filesystem>
#include <fstream>

#include "docksim/error.h"
#include "docksim/scenario.h"
#include "support/test_scenarios.h"

using namespace docksim;
using test::scenario_yaml;

namespace {

// The message of the LoadError that loading the scenario file throws, or "no error".
std::string error_of_file(const std::string& path) {
  try {
    load_scenario(path);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "no error";
}

std::string error_of(const std::string& yaml, const std::string& name = "bad.yaml") {
  return error_of_file(test::write_temp(name, yaml));
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) s.replace(p, from.size(), to);
  return s;
}

#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

}  // namespace

TEST(Scenario, ShippedScenariosLoad) {
  for (const char* f : {"paper-2d", "paper-2d-anderlini", "pyramid-3d", "currents-gauss-markov", "custom-mesh"}) {
    ScenarioDef s = load_scenario(test::source_path(std::string("scenarios/") + f + ".yaml"));
    EXPECT_EQ(s.name, f);
    EXPECT_TRUE(s.station_mesh_W.has_value()) << f;
    EXPECT_TRUE(s.warnings.empty()) << f;
  }
}

TEST(Scenario, PaperCaseIsFactsMd) {
  ScenarioDef s = load_scenario(test::source_path("scenarios/paper-2d.yaml"));
  EXPECT_EQ(s.sim.mode, Mode::kPlanar);
  EXPECT_EQ(s.sim.control_step, 0.5);
  EXPECT_EQ(s.task.max_steps, 150);
  EXPECT_EQ(s.station.position_W, Vec3(0, 0, 2));
  EXPECT_EQ(s.station.docking.region.length, 3.5);
  EXPECT_EQ(s.station.docking.region.half_angle_y, 0.4);
  EXPECT_EQ(s.station.docking.success.x_min, -1.0);
  EXPECT_EQ(s.station.docking.success.y_tolerance, 1.0);
  EXPECT_EQ(s.station.docking.success.yaw_tolerance, 0.3);
  EXPECT_EQ(s.task.workspace_max_S.x(), 9.0);
  EXPECT_EQ(s.task.spawn.band_min, 7.0);
  EXPECT_EQ(s.task.spawn.band_max, 8.6);
  EXPECT_EQ(s.task.spawn.yaw_noise, 0.2);
  EXPECT_EQ(s.task.reward.w_distance_outside, 30.0);
  EXPECT_EQ(s.task.reward.w_distance_inside, 5.0);
  EXPECT_EQ(s.task.reward.goal, 15000.0);
  EXPECT_EQ(s.task.reward.violation, -25000.0);
  EXPECT_EQ(s.task.actuated, (std::vector<std::string>{"surge", "lat_rear", "lat_front"}));
}

TEST(Scenario, PathsResolveRelativeToTheFile) {
  const auto dir = std::filesystem::temp_directory_path() / "docksim_tests" / "rel";
  std::filesystem::create_directories(dir / "sub");
  std::filesystem::copy_file(test::source_path("assets/vehicles/deepleng.yaml"), dir / "sub" / "v.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  std::filesystem::copy_file(test::source_path("assets/stations/funnel_station.stl"), dir / "sub" / "m.stl",
                             std::filesystem::copy_options::overwrite_existing);
  std::ofstream(dir / "s.yaml") << "vehicle: sub/v.yaml\nstation: {mesh: {file: sub/m.stl}, docking: {capture_volume: "
                                     "{shape: cylinder, radius: 0.16, x_range: [-1.8, 0]}}}\n";
  ScenarioDef s = load_scenario((dir / "s.yaml").string());
  EXPECT_EQ(s.vehicle_file, (dir / "sub" / "v.yaml").string());
  EXPECT_EQ(s.station.mesh->path, (dir / "sub" / "m.stl").string());
}

TEST(ScenarioErrors, UnknownKeysSuggestTheClosest) {
  std::string e = error_of(scenario_yaml() + "outputs: {dri: x}\n");
  EXPECT_HAS(e, "bad.yaml:");
  EXPECT_HAS(e, "outputs.dri: unknown key (did you mean 'dir'?)");
  e = error_of(replace(scenario_yaml(), "seed: 3", "sed: 3"));
  EXPECT_HAS(e, "bad.yaml:3:1: sed: unknown key (did you mean 'seed'?)");
  e = error_of(scenario_yaml("  workspace: {x: [-9, 9], y: [-9, 9]}\n  spawn: {type: band, yaw_nois: 0.1}\n"));
  EXPECT_HAS(e, "task.spawn.yaw_nois: unknown key (did you mean 'yaw_noise'?)");
}

TEST(ScenarioErrors, AKeyGivenTwiceIsRefusedAtItsSecondPlace) {
  // yaml-cpp keeps both entries and a lookup returns the first: the second used to be ignored.
  std::string e = error_of(replace(scenario_yaml(), "seed: 3", "seed: 3\nseed: 4"));
  EXPECT_HAS(e, "bad.yaml:4:1: seed: given twice in this map (first at line 3); remove one");
  e = error_of(scenario_yaml() + "current: {type: none, type: constant}\n");
  EXPECT_HAS(e, "current.type: given twice in this map");
}

// A list, a map or nothing as a key escaped every reader as yaml-cpp's own exception (found by
// tests/fuzz/fuzz_sweep; regression inputs in tests/fuzz/regression/).
TEST(ScenarioErrors, AKeyThatIsNotANameIsRefused) {
  EXPECT_HAS(error_of(scenario_yaml() + "? [a, b]\n: 1\n"), "a key must be a name (got a list as key)");
  EXPECT_HAS(error_of(scenario_yaml() + "outputs: {? {x: 1} : 2}\n"), "outputs: a key must be a name (got a map as key)");
}

TEST(ScenarioErrors, KeysTheCurrentsTypeIgnoresAreRefused) {
  EXPECT_HAS(error_of(scenario_yaml() + "current: {type: none, velocity: [0.3, 0, 0]}\n"),
             "current.velocity: not used by a current of type none (remove it, or use type: constant)");
  EXPECT_HAS(error_of(scenario_yaml() + "current: {type: constant, velocity: [0.3, 0, 0], speed: {mean: 1}}\n"),
             "current.speed: not used by a current of type constant");
}

// A YAML file beyond 16 MiB is refused before it is read (a sparse file: instant to make).
TEST(ScenarioErrors, AFileLargerThanTheLimitIsRefusedUnread) {
  const std::string path = test::write_temp("huge.yaml", "name: t\n");
  std::filesystem::resize_file(path, 17u << 20);
  EXPECT_HAS(error_of_file(path), ": too large for a YAML file (got 17.0 MiB, expected at most 16 MiB, the limit)");
}

TEST(ScenarioErrors, AliasesThatExpandBeyondTheLimitAreRefused) {
  // 12 levels of 10 aliases each: 10^12 nodes once expanded, a few hundred bytes of text.
  std::string bomb = "x0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (int k = 1; k <= 12; ++k) {
    bomb += fmt::format("x{}: &a{} [", k, k);
    for (int j = 0; j < 10; ++j) bomb += fmt::format("{}*a{}", j ? ", " : "", k - 1);
    bomb += "]\n";
  }
  EXPECT_HAS(error_of(scenario_yaml() + bomb), "more than 1000000 YAML nodes once aliases are expanded (the limit)");
}

TEST(ScenarioErrors, WrongTypes) {
  EXPECT_HAS(error_of(replace(scenario_yaml(), "max_steps: 150", "max_steps: many")),
             "time.max_steps: expected a number (got 'many')");
  EXPECT_HAS(error_of(replace(scenario_yaml(), "max_steps: 150", "max_steps: 1.5")),
             "time.max_steps: expected an integer (got '1.5')");
  EXPECT_HAS(error_of(replace(scenario_yaml(), "position: [0, 0, 2]", "position: [0, 2]")),
             "station.pose.position: expected a list of 3 numbers (got 2 numbers)");
  EXPECT_HAS(error_of(replace(scenario_yaml(), "mode: planar", "mode: 3d")),
             "mode: unknown mode (got '3d', expected planar or 6dof)");
  EXPECT_HAS(error_of(scenario_yaml() + "current: {type: constant, velocity: fast}\n"),
             "current.velocity: expected a list of numbers (got 'fast')");
}

TEST(ScenarioWarnings, AnEpisodeOfMoreThan1e7PhysicsStepsIsWarnedNotRefused) {
  const ScenarioDef s = test::scenario_from_yaml(
      "long.yaml", replace(replace(scenario_yaml(), "physics_step: 0.01", "physics_step: 0.0001"), "max_steps: 150",
                           "max_steps: 3000"));
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("an episode can take up to 1.5e+07 physics steps"), std::string::npos) << s.warnings[0];
  EXPECT_TRUE(test::scenario_from_yaml("short.yaml", scenario_yaml()).warnings.empty());
}

TEST(ScenarioErrors, OutOfRangeValues) {
  EXPECT_HAS(error_of(replace(scenario_yaml(), "control_step: 0.5", "control_step: -0.5")),
             "time.control_step: out of range (got -0.5, expected a value in (0, 3600])");
  EXPECT_HAS(error_of(replace(scenario_yaml(), "physics_step: 0.01", "physics_step: 0.03")),
             "time.physics_step: physics_step must divide the control step (got physics_step 0.03 s, control_step 0.5 s)");
  // Each inside its range, absurd together: an hour-long control step at 0.1 ms is 3.6e7 substeps
  // (it hung); refused at the key, with the cap named.
  EXPECT_HAS(error_of(replace(replace(scenario_yaml(), "control_step: 0.5", "control_step: 3600"), "physics_step: 0.01",
                              "physics_step: 0.0001")),
             "time.physics_step: too many physics steps per control step (got 3600 s / 0.0001 s = 3.6e+07, expected at "
             "most 100000)");
  EXPECT_HAS(error_of(scenario_yaml() + "water: {density: 10}\n"),
             "water.density: out of range (got 10, expected a value in [900, 1100])");
  EXPECT_HAS(error_of(scenario_yaml("", "  docking: {region: {half_angle_y: 2.0}}\n")),
             "station.docking.region.half_angle_y: out of range (got 2, expected a value in (0, 1.5708))");
  EXPECT_HAS(error_of(scenario_yaml() + "current: {type: gauss_markov, speed: {mean: 0.5, min: 0.6, max: 1}}\n"),
             "current.speed: expected min <= mean <= max (got min 0.6, mean 0.5, max 1)");
}

TEST(ScenarioErrors, MissingFiles) {
  EXPECT_HAS(error_of(replace(scenario_yaml(), test::source_path("assets/vehicles/deepleng.yaml"), "nope/v.yaml")),
             "vehicle: vehicle file not found (got 'nope/v.yaml', resolved to ");
  const std::string e = error_of(replace(scenario_yaml(), test::source_path("assets/stations/funnel_station.obj"), "gone.obj"));
  EXPECT_HAS(e, "bad.yaml:8:9: station.mesh: mesh file");
  EXPECT_HAS(e, "gone.obj");
}

TEST(ScenarioErrors, BadMeshes) {
  const std::string mesh = test::source_path("assets/stations/funnel_station.obj");
  auto with_mesh = [&](const std::string& name, const std::string& text) {
    return error_of(replace(scenario_yaml(), mesh, test::write_temp(name, text)));
  };
  EXPECT_HAS(with_mesh("empty.obj", ""), "empty.obj");
  EXPECT_HAS(with_mesh("garbage.stl", "this is not a mesh\x01\x02"), "garbage.stl");
  // A vertex that overflows to infinity once scaled (1e30 fits in assimp's float32, 1e30 * 1e300 does not).
  const std::string huge = test::write_temp("huge.obj", "v 0 0 0\nv 1 0 0\nv 1e30 1 0\nf 1 2 3\n");
  EXPECT_HAS(error_of(replace(scenario_yaml(), "{file: " + mesh + "}", "{file: " + huge + ", scale: 1e300}")),
             "non-finite vertex");
  EXPECT_HAS(with_mesh("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"), "zero total area");
  EXPECT_HAS(with_mesh("points.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\n"), "points.obj");
}

TEST(ScenarioErrors, DegenerateWorkspace) {
  EXPECT_HAS(error_of(scenario_yaml("  workspace: {x: [9, -9], y: [-9, 9]}\n")),
             "task.workspace.x: min must be < max (got [9, -9])");
  EXPECT_HAS(error_of(scenario_yaml("  workspace: {x: [1, 1], y: [-9, 9]}\n")),
             "task.workspace.x: min must be < max (got [1, 1])");
  EXPECT_HAS(error_of(scenario_yaml("  workspace: {x: [1, 9], y: [-9, 9]}\n  spawn: {type: fixed, position: [5, 0, 0], yaw: 3.14}\n")),
             "task.workspace: the docking goal (0, 0, 0) lies outside the workspace");
  EXPECT_HAS(error_of(scenario_yaml("  workspace: {x: [-9, 9], y: [-9, 9]}\n", "", "6dof")),
             "task.workspace: 6dof needs finite depth bounds");
}

TEST(ScenarioErrors, SpawnOutsideTheWorkspaceOrInsideTheStation) {
  EXPECT_HAS(error_of(scenario_yaml("  workspace: {x: [-8, 8], y: [-9, 9]}\n  spawn: {type: band, band: [7, 8.6]}\n")),
             "task.spawn: the spawn region reaches outside the workspace (got a start at (-8.2, -7, 0) with its nose at");
  EXPECT_HAS(error_of(scenario_yaml("  workspace: {x: [-9, 9], y: [-9, 9]}\n  spawn: {type: fixed, position: [-1, 0.2, 0], yaw: 0}\n")),
             "task.spawn: the spawn region overlaps the station (got a start at (-1, 0.2, 0)");
  EXPECT_HAS(error_of(scenario_yaml("  workspace: {x: [-9, 9], y: [-9, 9]}\n  spawn: {type: uniform_ring, ring: [0.5, 3]}\n")),
             "task.spawn: the spawn region overlaps the station");
}

TEST(ScenarioErrors, UnknownThrusterInActuated) {
  EXPECT_HAS(error_of(scenario_yaml("  workspace: {x: [-9, 9], y: [-9, 9]}\n  actuated: [surge, lat_rearr]\n")),
             "task.actuated[1]: unknown thruster (got 'lat_rearr', did you mean 'lat_rear'?");
}

TEST(ScenarioErrors, RewardShaping) {
  const std::string ws = "  workspace: {x: [-9, 9], y: [-9, 9], z: [-3, 3]}\n";
  auto with = [&](const std::string& shaping) { return error_of(scenario_yaml(ws + "  reward: {shaping: " + shaping + "}\n")); };
  EXPECT_EQ(with("{type: docking_axis, weight: 50}"), "no error");
  EXPECT_EQ(with("{type: none}"), "no error");
  EXPECT_HAS(with("{type: docking_axes, weight: 50}"),
             "task.reward.shaping.type: unknown shaping (got 'docking_axes', expected docking_axis or none)");
  EXPECT_HAS(with("{type: docking_axis}"), "task.reward.shaping: docking_axis shaping needs a weight");
  EXPECT_HAS(with("{weight: 0}"), "task.reward.shaping.weight: out of range (got 0, expected a value in (0, inf])");
  EXPECT_HAS(with("{weight: 5, gamma: 1.5}"), "task.reward.shaping.gamma: out of range (got 1.5, expected a value in (0, 1])");
  EXPECT_HAS(with("{weight: 5, gama: 0.9}"), "task.reward.shaping.gama");
  const ScenarioDef s = test::scenario_from_yaml("ok.yaml", scenario_yaml(ws + "  reward: {shaping: {weight: 50, gamma: 0.98}}\n"));
  EXPECT_EQ(s.task.reward.shaping.type, ShapingType::kDockingAxis);
  EXPECT_EQ(s.task.reward.shaping.weight, 50.0);
  EXPECT_EQ(s.task.reward.shaping.gamma, 0.98);
}

TEST(ScenarioErrors, CurrentUniformInitial) {
  auto with = [&](const std::string& speed) {
    return error_of(scenario_yaml() + "current: {type: gauss_markov, speed: " + speed + "}\n");
  };
  EXPECT_EQ(with("{mean: 0.2, min: 0, max: 0.4, initial: uniform}"), "no error");
  EXPECT_HAS(with("{mean: 0.2, min: 0, max: 0.4, initial: random}"),
             "current.speed.initial: unknown initial value (got 'random', expected mean or uniform)");
  EXPECT_HAS(with("{mean: 0.2, initial: uniform}"), "current.speed.initial: uniform needs min < max (got min 0.2, max 0.2)");
}

// scenario_differences: the key paths where two files' YAML differs, nothing else.
TEST(ScenarioDifferences, NamesTheKeysThatDifferAndIgnoresFormatting) {
  const std::string plain = test::source_path("scenarios/paper-2d.yaml");
  const std::string shaped = test::source_path("scenarios/paper-2d-shaped.yaml");
  EXPECT_TRUE(scenario_differences(plain, plain).empty());
  EXPECT_EQ(scenario_differences(plain, shaped),
            (std::vector<std::string>{"name", "description", "task.reward.shaping", "outputs.dir"}));
  // Comments, flow against block style and key order are not differences; a value, a list entry
  // and a key present in one file only are.
  const std::string a = test::write_temp("diff_a.yaml", "# one\nname: x\ntime: {control_step: 0.5, max_steps: 150}\n"
                                                        "task: {band: [7, 8.6]}\n");
  const std::string b = test::write_temp("diff_b.yaml", "name: x   # two\ntime:\n  max_steps: 150\n  control_step: 0.5\n"
                                                        "task:\n  band: [7, 8.6]\n");
  const std::string c = test::write_temp("diff_c.yaml", "name: x\ntime: {control_step: 0.25, max_steps: 150}\n"
                                                        "task: {band: [7, 9]}\nseed: 3\n");
  EXPECT_TRUE(scenario_differences(a, b).empty());
  EXPECT_EQ(scenario_differences(a, c), (std::vector<std::string>{"time.control_step", "task.band", "seed"}));
  try {
    scenario_differences(a, test::write_temp("diff_bad.yaml", "name: [x\n"));
    ADD_FAILURE() << "a file that does not parse was compared";
  } catch (const LoadError& e) {
    EXPECT_HAS(std::string(e.what()), "diff_bad.yaml");
  }
}
