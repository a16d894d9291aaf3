// Docked must mean docked: the capture-volume success test (nose in the bore), its boundaries,
// the hold time and the arrival-speed limit, the paper's box kept explicit, and the checks that
// refuse a capture volume that is not free space inside the station.
#include <gtest/gtest.h>

#include <cmath>

#include "docksim/env.h"
#include "docksim/error.h"
#include "docksim/station_geometry.h"
#include "support/test_scenarios.h"
#include "task/success_tracker.h"

using namespace docksim;

namespace {

// The shipped funnel's docking geometry with the capture test (scenarios/paper-2d.yaml).
DockingDef bore_test() {
  DockingDef d;
  d.capture.shape = CaptureVolumeDef::Shape::kCylinder;
  d.capture.radius = 0.16;
  d.capture.x_min = -1.8;
  d.capture.x_max = 0.0;
  d.success.type = SuccessType::kCapture;
  return d;
}

std::string error_of(const std::string& yaml) {
  try {
    test::scenario_from_yaml("capture.yaml", yaml);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "no error";
}

std::string with_docking(const std::string& docking, const std::string& mode = "planar") {
  return test::scenario_yaml("", "  docking: " + docking + "\n", mode);
}

#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

// A start with the NOSE at nose_S (station frame) and heading yaw_S.
Vec3 body_for_nose(const DockingEnv& env, const Vec3& nose_S, double yaw_S) {
  const Vec3 n = env.model().vehicle.nose_B;
  return nose_S - Vec3(std::cos(yaw_S) * n.x() - std::sin(yaw_S) * n.y(), std::sin(yaw_S) * n.x() + std::cos(yaw_S) * n.y(), 0.0);
}

std::shared_ptr<const ScenarioDef> scenario(const std::string& docking, const std::string& task_extra = "") {
  return std::make_shared<const ScenarioDef>(test::scenario_from_yaml(
      "success.yaml", test::scenario_yaml("  workspace: {x: [-9, 9], y: [-9, 9]}\n  actuated: [surge, lat_rear, lat_front]\n" +
                                              task_extra,
                                          "  docking: " + docking + "\n")));
}

const char* kCapture = "{capture_volume: {shape: cylinder, radius: 0.16, x_range: [-1.8, 0.0]}}";
const char* kPaperBox = "{success: {type: paper_box, x_range: [-1, 0], y_tolerance: 1, yaw_tolerance: 0.3}}";

}  // namespace

// ---- the pose test ------------------------------------------------------------------------

TEST(Success, NoseBesideTheTubeIsNotADockThoughThePaperBoxSaysSo) {
  const Vec3 beside(-0.9, 0.33, 0.0);  // 0.33 m off the axis: outside the 0.19 m tube, in the old box
  DockingDef box;                       // the paper's open-water box (default)
  EXPECT_TRUE(in_success_pose(box, beside, 0.0, 0.0, Mode::kPlanar));
  EXPECT_FALSE(in_success_pose(bore_test(), beside, 0.0, 0.0, Mode::kPlanar));
  EXPECT_TRUE(in_success_pose(bore_test(), Vec3(-0.9, 0.02, 0.0), 0.0, 0.0, Mode::kPlanar));
}

TEST(Success, CaptureBoundaryWithinAMillimetre) {
  const DockingDef d = bore_test();
  const double mm = 1e-3;
  for (Mode m : {Mode::kPlanar, Mode::kSixDof}) {
    EXPECT_TRUE(in_success_pose(d, Vec3(-1.0, 0.16 - mm, 0), 0, 0, m));
    EXPECT_FALSE(in_success_pose(d, Vec3(-1.0, 0.16 + mm, 0), 0, 0, m));
    EXPECT_TRUE(in_success_pose(d, Vec3(-1.0, -0.16 + mm, 0), 0, 0, m));
    EXPECT_FALSE(in_success_pose(d, Vec3(-1.0, -0.16 - mm, 0), 0, 0, m));
    EXPECT_TRUE(in_success_pose(d, Vec3(-1.8 + mm, 0, 0), 0, 0, m));   // the tube's entrance
    EXPECT_FALSE(in_success_pose(d, Vec3(-1.8 - mm, 0, 0), 0, 0, m));
    EXPECT_TRUE(in_success_pose(d, Vec3(-mm, 0, 0), 0, 0, m));          // the back plate
    EXPECT_FALSE(in_success_pose(d, Vec3(mm, 0, 0), 0, 0, m));
    EXPECT_TRUE(in_success_pose(d, Vec3(-1.0, 0, 0), 0.3 - mm, 0, m));  // heading
    EXPECT_FALSE(in_success_pose(d, Vec3(-1.0, 0, 0), 0.3 + mm, 0, m));
    EXPECT_FALSE(in_success_pose(d, Vec3(-1.0, 0, 0), -0.3 - mm, 0, m));
  }
  // 6 DOF: the y-z disc and the pitch; planar ignores both.
  EXPECT_TRUE(in_success_pose(d, Vec3(-1.0, 0.11, 0.11), 0, 0, Mode::kSixDof));    // 0.156 m off the axis
  EXPECT_FALSE(in_success_pose(d, Vec3(-1.0, 0.114, 0.114), 0, 0, Mode::kSixDof));  // 0.161 m
  EXPECT_TRUE(in_success_pose(d, Vec3(-1.0, 0.114, 0.114), 0, 0, Mode::kPlanar));
  EXPECT_FALSE(in_success_pose(d, Vec3(-1.0, 0, 0.161), 0, 0, Mode::kSixDof));
  EXPECT_TRUE(in_success_pose(d, Vec3(-1.0, 0, 0), 0, 0.3 - mm, Mode::kSixDof));
  EXPECT_FALSE(in_success_pose(d, Vec3(-1.0, 0, 0), 0, 0.3 + mm, Mode::kSixDof));
  EXPECT_TRUE(in_success_pose(d, Vec3(-1.0, 0, 0), 0, 0.5, Mode::kPlanar));
}

TEST(Success, BoxAndOffsetCylinderCaptureVolumes) {
  DockingDef d = bore_test();
  d.capture.axis_yz = Eigen::Vector2d(0.5, -0.2);
  EXPECT_TRUE(in_success_pose(d, Vec3(-1, 0.5 + 0.1, -0.2 - 0.1), 0, 0, Mode::kSixDof));
  EXPECT_FALSE(in_success_pose(d, Vec3(-1, 0.0, 0.0), 0, 0, Mode::kSixDof));
  d.capture = CaptureVolumeDef{};
  d.capture.shape = CaptureVolumeDef::Shape::kBox;
  d.capture.min_S = Vec3(-2, -0.3, -0.1);
  d.capture.max_S = Vec3(-1, 0.2, 0.4);
  EXPECT_TRUE(in_success_pose(d, Vec3(-1.5, 0.19, 0.39), 0, 0, Mode::kSixDof));
  EXPECT_FALSE(in_success_pose(d, Vec3(-1.5, 0.21, 0.0), 0, 0, Mode::kSixDof));
  EXPECT_FALSE(in_success_pose(d, Vec3(-1.5, 0.0, 0.41), 0, 0, Mode::kSixDof));
  EXPECT_TRUE(in_success_pose(d, Vec3(-1.5, 0.0, 5.0), 0, 0, Mode::kPlanar));  // z ignored in planar
  EXPECT_FALSE(in_success_pose(d, Vec3(-0.99, 0.0, 0.0), 0, 0, Mode::kPlanar));
}

TEST(Success, HoldStepsAndArrivalSpeed) {
  SuccessDef d;
  d.hold_steps = 3;
  SuccessTracker t;
  EXPECT_FALSE(t.update(d, true, 0.5));
  EXPECT_FALSE(t.update(d, true, 0.1));
  EXPECT_FALSE(t.update(d, false, 0.1));  // left the pose: the count starts again
  EXPECT_EQ(t.held(), 0);
  EXPECT_FALSE(t.update(d, true, 0.4));
  EXPECT_FALSE(t.update(d, true, 0.2));
  EXPECT_TRUE(t.update(d, true, 0.0));
  EXPECT_EQ(t.held(), 3);
  EXPECT_EQ(t.arrival_speed(), 0.4);  // the speed at the first step of the run
  // Soft docking: a run that began too fast never counts; a slower second arrival does.
  d.hold_steps = 1;
  d.max_arrival_speed = 0.3;
  t.reset();
  EXPECT_FALSE(t.update(d, true, 0.31));
  EXPECT_FALSE(t.update(d, true, 0.0));
  EXPECT_FALSE(t.update(d, false, 0.0));
  EXPECT_TRUE(t.update(d, true, 0.29));
}

// ---- in the environment, with the hull against the station's walls -------------------------

TEST(Success, ParkedBesideTheTubeInTheEnvironment) {
  // The nose 0.36 m off the axis beside the tube, 0.9 m in front of the goal, turned 0.25 rad
  // so that the hull clears the cone: inside the paper's box, not in the bore.
  const Vec3 nose(-0.9, 0.36, 0.0);
  const double yaw = -0.25;
  const std::vector<double> idle = {0.0, 0.0, 0.0};
  DockingEnv capture(scenario(kCapture));
  capture.reset_to(body_for_nose(capture, nose, yaw), yaw);
  const StepResult a = capture.step(idle);
  EXPECT_FALSE(a.info.success);
  EXPECT_FALSE(a.info.inside_capture);
  EXPECT_FALSE(a.terminated);
  EXPECT_NEAR(capture.nose_rel_S().y(), 0.36, 0.01);
  DockingEnv box(scenario(kPaperBox));
  box.reset_to(body_for_nose(box, nose, yaw), yaw);
  const StepResult b = box.step(idle);
  EXPECT_TRUE(b.info.success) << "the paper's box counts it (the old measuring error)";
  EXPECT_EQ(b.info.reason, EndReason::kDocked);
}

TEST(Success, NoseInTheBoreDocksAfterTheHoldTime) {
  const std::vector<double> idle = {0.0, 0.0, 0.0};
  auto s = scenario("{capture_volume: {shape: cylinder, radius: 0.16, x_range: [-1.8, 0.0]}, "
                    "success: {type: capture, yaw_tolerance: 0.3, hold_steps: 3}}");
  DockingEnv env(s);
  env.reset_to(body_for_nose(env, Vec3(-1.0, 0.0, 0.0), 0.0), 0.0);
  for (int k = 1; k <= 3; ++k) {
    const StepResult r = env.step(idle);
    EXPECT_TRUE(r.info.inside_capture);
    EXPECT_EQ(r.info.held_steps, k);
    EXPECT_EQ(r.info.success, k == 3) << "step " << k;
    EXPECT_EQ(r.terminated, k == 3);
    if (k == 3) EXPECT_EQ(r.info.reason, EndReason::kDocked);
  }
}

TEST(Success, ArrivalSpeedLimitRefusesAHardArrival) {
  // Full surge from the cone into the bore: the nose enters the capture volume at ~0.5 m/s.
  const std::vector<double> full = {1.0, 0.0, 0.0};
  for (double limit : {0.05, 5.0}) {
    auto s = scenario("{capture_volume: {shape: cylinder, radius: 0.16, x_range: [-1.8, 0.0]}, "
                      "success: {type: capture, max_arrival_speed: " + std::to_string(limit) + "}}");
    DockingEnv env(s);
    env.reset_to(body_for_nose(env, Vec3(-2.5, 0.0, 0.0), 0.0), 0.0);
    StepResult r;
    int k = 0;
    while (!r.info.inside_capture && k++ < 20) r = env.step(full);
    ASSERT_TRUE(r.info.inside_capture);
    EXPECT_GT(r.info.arrival_speed, 0.1);
    EXPECT_EQ(r.info.success, limit > r.info.arrival_speed) << "limit " << limit;
  }
}

// ---- checks of the scenario -----------------------------------------------------------------

TEST(SuccessChecks, ShippedFunnelBoreIsFreeSpace) {
  const ScenarioDef s = load_scenario(test::source_path("scenarios/paper-2d.yaml"));
  const StationGeometry g(*s.station_mesh_W, station_frame(s.station));
  EXPECT_FALSE(g.capture_overlap(s.station.docking.capture, 1e-6).has_value());
  CaptureVolumeDef wide = s.station.docking.capture;
  wide.radius = 0.17;  // the 64-gon's inscribed radius is 0.1698: the facets cut it
  EXPECT_TRUE(g.capture_overlap(wide, 1e-6).has_value());
  wide.radius = 0.1697;
  EXPECT_FALSE(g.capture_overlap(wide, 1e-6).has_value());
  CaptureVolumeDef deep = s.station.docking.capture;
  deep.x_max = 0.01;  // into the back plate
  EXPECT_TRUE(g.capture_overlap(deep, 1e-6).has_value());
  EXPECT_TRUE(g.enclosed(Vec3(-1.0, 0.1, 0.0)));
  EXPECT_TRUE(g.enclosed(Vec3(-2.3, 0.3, 0.1)));
  EXPECT_FALSE(g.enclosed(Vec3(-1.0, 0.25, 0.0)));  // beside the tube
  EXPECT_FALSE(g.enclosed(Vec3(-3.0, 0.0, 0.0)));   // in front of the mouth
  EXPECT_TRUE(g.inside_material(Vec3(0.01, 0.05, 0.0)));   // in the back plate
  EXPECT_TRUE(g.inside_material(Vec3(-1.0, 0.18, 0.0)));   // in the tube wall
  EXPECT_FALSE(g.inside_material(Vec3(-1.0, 0.0, 0.0)));
  EXPECT_FALSE(g.inside_material(Vec3(-1.0, 0.3, 0.0)));
}

TEST(SuccessChecks, BadCaptureVolumesAreRefusedWithTheirLocation) {
  const std::string file = "capture.yaml:";
  std::string e = error_of(with_docking("{capture_volume: {shape: cylindre, radius: 0.16, x_range: [-1.8, 0]}}"));
  EXPECT_HAS(e, "station.docking.capture_volume.shape: unknown capture volume shape (got 'cylindre', did you mean 'cylinder'?");
  EXPECT_HAS(e, file);
  EXPECT_HAS(error_of(with_docking("{capture_volume: {shape: cylinder, radius: 0, x_range: [-1.8, 0]}}")),
             "station.docking.capture_volume.radius: out of range (got 0");
  EXPECT_HAS(error_of(with_docking("{capture_volume: {shape: cylinder, radius: -0.1, x_range: [-1.8, 0]}}")),
             "station.docking.capture_volume.radius: out of range (got -0.1");
  EXPECT_HAS(error_of(with_docking("{capture_volume: {shape: cylinder, radius: 0.1, x_range: [0, -1.8]}}")),
             "station.docking.capture_volume.x_range: min must be < max");
  EXPECT_HAS(error_of(with_docking("{capture_volume: {shape: cylinder, radius: 0.1, x_range: [-1.8, 0], min: [0, 0, 0]}}")),
             "station.docking.capture_volume.min: unknown key");
  EXPECT_HAS(error_of(with_docking("{capture_volume: {shape: box, min: [-1, -0.1, -0.1], max: [-1.5, 0.1, 0.1]}}")),
             "station.docking.capture_volume.max: every max must exceed its min");
  EXPECT_HAS(error_of(with_docking("{capture_volume: {shape: cylinder, radius: 0.16, x_range: [-1.8, 0.5]}}")),
             "station.docking.capture_volume: reaches outside the station mesh");
  EXPECT_HAS(error_of(with_docking("{capture_volume: {shape: cylinder, radius: 0.18, x_range: [-1.8, 0]}}")),
             "station.docking.capture_volume: cuts through the station's walls");
  EXPECT_HAS(error_of(with_docking("{capture_volume: {shape: box, min: [-1, -0.3, -0.1], max: [-0.5, 0.3, 0.1]}}")),
             "station.docking.capture_volume: cuts through the station's walls");
  EXPECT_HAS(error_of(with_docking("{capture_volume: {shape: box, min: [0.005, -0.05, -0.05], max: [0.015, 0.05, 0.05]}}")),
             "station.docking.capture_volume: lies inside the station's material");
  // The success section.
  EXPECT_HAS(error_of(test::scenario_yaml("", "  docking: {goal: [0, 0, 0]}\n")),
             "station.docking: a station with collisions needs a capture volume, or the paper's box chosen explicitly");
  EXPECT_HAS(error_of(with_docking("{success: {type: capture}}")),
             "station.docking.success.type: the capture test needs station.docking.capture_volume");
  EXPECT_HAS(error_of(with_docking("{success: {type: paper_bx}}")), "did you mean 'paper_box'?");
  EXPECT_HAS(error_of(with_docking(std::string(kCapture).insert(std::string(kCapture).size() - 1, ", success: {x_range: [-1, 0]}"))),
             "station.docking.success.x_range: a key of the paper_box test, ignored by the capture test");
  EXPECT_HAS(error_of(with_docking("{capture_volume: {shape: cylinder, radius: 0.16, x_range: [-1.8, 0]}, success: {hold_steps: 0}}")),
             "station.docking.success.hold_steps: out of range (got 0, expected >= 1)");
  EXPECT_HAS(error_of(with_docking("{capture_volume: {shape: cylinder, radius: 0.16, x_range: [-1.8, 0]}, success: {hold_steps: 151}}")),
             "station.docking.success.hold_steps: longer than an episode (got 151, expected <= time.max_steps = 150)");
  EXPECT_HAS(error_of(with_docking("{capture_volume: {shape: cylinder, radius: 0.16, x_range: [-1.8, 0]}, success: {max_arrival_speed: -1}}")),
             "station.docking.success.max_arrival_speed: out of range (got -1");
}

TEST(SuccessChecks, APaperBoxOnAStationWithWallsIsFlagged) {
  const ScenarioDef box = test::scenario_from_yaml("w.yaml", with_docking(kPaperBox));
  ASSERT_EQ(box.warnings.size(), 1u);
  EXPECT_HAS(box.warnings[0], "a nose beside the station can count as docked");
  const ScenarioDef both = test::scenario_from_yaml(
      "w2.yaml", with_docking("{capture_volume: {shape: cylinder, radius: 0.16, x_range: [-1.8, 0.0]}, "
                              "success: {type: paper_box, x_range: [-1, 0], y_tolerance: 1}}"));
  ASSERT_EQ(both.warnings.size(), 1u);
  EXPECT_HAS(both.warnings[0], "reaches outside the capture volume");
  // A box that stays inside the bore is not flagged; the wall-less paper case is not either.
  const ScenarioDef inside = test::scenario_from_yaml(
      "w3.yaml", with_docking("{capture_volume: {shape: cylinder, radius: 0.16, x_range: [-1.8, 0.0]}, "
                              "success: {type: paper_box, x_range: [-1, 0], y_tolerance: 0.1}}"));
  EXPECT_TRUE(inside.warnings.empty());
  const ScenarioDef ghost = test::scenario_from_yaml(
      "w4.yaml", test::scenario_yaml("", "  collisions: false\n  docking: {goal: [0, 0, 0]}\n"));
  EXPECT_TRUE(ghost.warnings.empty());
  EXPECT_EQ(ghost.station.docking.success.type, SuccessType::kPaperBox);
}

TEST(SuccessChecks, ShippedScenariosUseTheCaptureTest) {
  for (const char* f : {"paper-2d", "paper-2d-anderlini", "pyramid-3d", "currents-gauss-markov", "custom-mesh",
                        "sonar-2d", "sonar-3d"}) {
    const ScenarioDef s = load_scenario(test::source_path(std::string("scenarios/") + f + ".yaml"));
    EXPECT_EQ(s.station.docking.success.type, SuccessType::kCapture) << f;
    EXPECT_TRUE(s.warnings.empty()) << f;
  }
}
