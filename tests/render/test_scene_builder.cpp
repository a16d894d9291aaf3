// Figures of real scenarios (docksim_scene): what build_figure draws lands where project() puts
// it — the station, a trajectory's start and end — trajectory files and their errors, pose
// interpolation, run directories, sizes and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "docksim/error.h"
#include "docksim/kinematics.h"
#include "docksim/render_shapes.h"
#include "docksim/scene_builder.h"
#include "render_test_pixels.h"

namespace docksim {
namespace {

namespace fs = std::filesystem;
using render_test::pixel_at;
using render_test::Rgb;
using V3 = Eigen::Vector3d;

const std::string kScenarios = std::string(DOCKSIM_SOURCE_DIR) + "/scenarios/";

const ScenarioDef& paper_2d() {
  static const ScenarioDef s = load_scenario(kScenarios + "paper-2d.yaml");
  return s;
}

Rgb rgb_of(const Eigen::Vector4f& c) {
  return {int(std::lround(255 * c[0])), int(std::lround(255 * c[1])), int(std::lround(255 * c[2]))};
}
bool near(const Rgb& a, const Rgb& b, int tol = 8) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}
bool greyish_bright(const Rgb& c) {  // the lit station: light and nearly neutral
  return c.r > 90 && c.g > 90 && c.b > 90 && std::abs(c.r - c.b) < 45;
}

std::string temp_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(::testing::TempDir()) / "docksim_scene";
  fs::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

std::string fmt_row(double t, double x, double y, double z, double psi) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%.17g,0,0,%.17g\n", t, x, y, z, psi);
  return buf;
}

// Bounds of everything in a figure but the seabed (what the camera fits by default).
Eigen::AlignedBox3d scene_bounds_of(const Figure& fig) {
  Eigen::AlignedBox3d b;
  for (const auto* list : {&fig.scene.meshes, &fig.scene.translucent})
    for (const auto& m : *list)
      for (const auto& p : m.vertices) b.extend(p);
  for (const auto& l : fig.scene.polylines)
    for (const auto& p : l.points) b.extend(p);
  if (fig.scene.workspace_W) b.extend(*fig.scene.workspace_W);
  return b;
}

// A pose-only (simulate-style) trajectory: from (-6, 5, 2) heading south-east, a turn, ending
// at (-5, -4, 2); nothing close to the goal, so it did not dock.
std::string wandering_csv() {
  std::string text = "t,x,y,z,phi,theta,psi\n";
  for (int k = 0; k <= 40; ++k) {
    const double a = k / 40.0;
    const double x = -6 + 1.0 * std::sin(3 * a), y = 5 - 9 * a, psi = std::atan2(-9, 3 * std::cos(3 * a));
    text += fmt_row(k * 0.5, x, y, 2.0, psi);
  }
  return text;
}

TEST(SceneBuilder, StationAppearsAtItsProjectedPixelInATopView) {
  for (const char* file : {"paper-2d.yaml", "custom-mesh.yaml"}) {
    SCOPED_TRACE(file);
    const ScenarioDef s = load_scenario(kScenarios + file);
    ScenarioDef bare = s;
    bare.station_mesh_W.reset();
    const Figure fig = build_figure(s, {});
    Figure fig_bare = build_figure(bare, {});
    fig_bare.scene.seabed = fig.scene.seabed;
    CameraDef cam = figure_camera(fig, CameraDef::Kind::kTop, 800, 450);
    cam.view_bounds_W = scene_bounds_of(fig);  // the same framing with and without the mesh
    cam.fog = false;  // automatic fog depends on the content's depth range
    const Image image = render(fig.scene, cam), image_bare = render(fig_bare.scene, cam);
    const StationFrame frame = station_frame(s.station);
    // On the tube (1.4 m behind the goal, on the axis) and on the funnel mouth (2.4 m).
    for (double x_S : {-1.4, -2.4}) {
      const Eigen::Vector2d px = project(fig.scene, cam, frame.to_world(V3(x_S, 0, 0)));
      EXPECT_TRUE(greyish_bright(pixel_at(image, px))) << pixel_at(image, px) << " at x_S " << x_S;
      EXPECT_NE(pixel_at(image, px), pixel_at(image_bare, px));
    }
    // 2.5 m to the side of the tube: water (identical with and without the station).
    const Eigen::Vector2d side = project(fig.scene, cam, frame.to_world(V3(-1.4, 2.5, 0)));
    EXPECT_EQ(pixel_at(image, side), pixel_at(image_bare, side));
  }
}

TEST(SceneBuilder, TrajectoryStartAndEndAtTheirProjectedPixels) {
  const ScenarioDef& s = paper_2d();
  const TrajectoryData wander = read_trajectory(temp_file("wander.csv", wandering_csv()), s);
  EXPECT_FALSE(wander.nose_from_file);
  EXPECT_FALSE(docked_at_end(wander, s));
  // The nose is 1.35 m ahead of the body origin along the heading.
  EXPECT_NEAR((wander.nose_W[0] - wander.p_W[0]).norm(), s.vehicle.nose_B.norm(), 1e-12);

  FigureOptions fo;
  fo.vehicle = false;
  const Figure fig = build_figure(s, {wander}, fo);
  const CameraDef cam = figure_camera(fig, CameraDef::Kind::kTop, 960, 540);
  const Image image = render(fig.scene, cam);
  const Eigen::Vector2d start = project(fig.scene, cam, wander.nose_W.front());
  const Eigen::Vector2d end = project(fig.scene, cam, wander.nose_W.back());
  EXPECT_TRUE(near(pixel_at(image, start), rgb_of(trajectory_colour(0)))) << pixel_at(image, start);
  EXPECT_TRUE(render_test::is_red(pixel_at(image, end))) << pixel_at(image, end);  // failed
  // The line passes through the projection of a middle point.
  const Eigen::Vector2d mid = project(fig.scene, cam, wander.nose_W[20]);
  EXPECT_TRUE(near(pixel_at(image, mid), rgb_of(trajectory_colour(0)), 40)) << pixel_at(image, mid);
  // A camera pixel-to-metre check: 1 m east is metres_per_px away.
  const Eigen::Vector2d east = project(fig.scene, cam, wander.nose_W.front() + V3(0, 1, 0));
  EXPECT_NEAR(east.y(), start.y(), 1e-9);
  EXPECT_GT(east.x(), start.x() + 10);
}

TEST(SceneBuilder, DockedRunFileEndsGreenAtTheGoal) {
  // Run-style file: nose columns (station frame, relative to the goal), last row docked.
  const ScenarioDef& s = paper_2d();
  std::string text = "t,x,y,z,phi,theta,psi,u,nose_x,nose_y,nose_z,reward\n";
  for (int k = 0; k <= 10; ++k) {
    const double nose_x = -6.0 + 0.55 * k;  // ends at -0.5 m: inside the tolerance
    text += std::to_string(0.5 * k) + "," + std::to_string(nose_x - 1.35) + ",0,2,0,0,0,0.5," +
            std::to_string(nose_x) + ",0,0,1\n";
  }
  const TrajectoryData t = read_trajectory(temp_file("docked.csv", text), s);
  EXPECT_TRUE(t.nose_from_file);
  EXPECT_TRUE(docked_at_end(t, s));
  EXPECT_TRUE(t.nose_W.back().isApprox(V3(-0.5, 0, 2), 1e-12));
  FigureOptions fo;
  fo.zones_on_top = true;
  const Figure fig = build_figure(s, {t}, fo);
  const CameraDef cam = figure_camera(fig, CameraDef::Kind::kTop, 960, 540);
  const Image image = render(fig.scene, cam);
  const Rgb end = pixel_at(image, project(fig.scene, cam, t.nose_W.back()));
  EXPECT_TRUE(end.g > 180 && end.r < 120 && end.b < 140) << end;  // green square
  ASSERT_TRUE(fig.vehicle);
  EXPECT_TRUE(fig.vehicle->p_W.isApprox(t.p_W.back(), 1e-12));  // the hull at the last row
  // A summary that says otherwise wins.
  TrajectoryData failed = t;
  failed.success = false;
  EXPECT_FALSE(trajectory_docked(failed, s));
}

TEST(SceneBuilder, SizeHonouredAndRendersIdentical) {
  const ScenarioDef& s = paper_2d();
  ::unsetenv("DISPLAY");
  const TrajectoryData t = read_trajectory(temp_file("wander2.csv", wandering_csv()), s);
  for (auto kind : {CameraDef::Kind::kTop, CameraDef::Kind::kIso, CameraDef::Kind::kChase}) {
    const Figure fig = build_figure(s, {t});
    const CameraDef cam = figure_camera(fig, kind, 333, 177);
    const Image a = render(fig.scene, cam);
    const Image b = render(build_figure(s, {read_trajectory(t.file, s)}).scene, cam);
    EXPECT_EQ(a.width, 333);
    EXPECT_EQ(a.height, 177);
    EXPECT_EQ(a.rgba, b.rgba) << to_string(kind);
  }
}

TEST(SceneBuilder, PoseAtInterpolatesAndRejectsTimesOutside) {
  const TrajectoryData t = read_trajectory(temp_file("wander3.csv", wandering_csv()), paper_2d());
  const BodyPose p = pose_at(t, 0.25);  // half way between rows 0 and 1
  EXPECT_TRUE(p.p_W.isApprox(0.5 * (t.p_W[0] + t.p_W[1]), 1e-12));
  EXPECT_TRUE(pose_at(t, 20.0).p_W.isApprox(t.p_W.back(), 1e-12));
  const Eigen::Matrix3d R1 = quat_from_euler(0, 0, t.euler[1].z()).toRotationMatrix();
  EXPECT_TRUE(pose_at(t, 0.5).R_WB.isApprox(R1, 1e-12));
  for (double bad : {-0.1, 20.5, std::nan("")}) {
    try {
      pose_at(t, bad);
      ADD_FAILURE() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("outside the trajectory"), std::string::npos) << e.what();
    }
  }
  FigureOptions fo;
  fo.vehicle_time = 99;
  EXPECT_THROW(build_figure(paper_2d(), {t}, fo), std::invalid_argument);
}

std::string load_error(const std::string& name, const std::string& text) {
  try {
    read_trajectory(temp_file(name, text), paper_2d());
  } catch (const LoadError& e) {
    return e.what();
  }
  return "(no LoadError)";
}

TEST(SceneBuilder, BadTrajectoryFilesNameTheProblem) {
  EXPECT_NE(load_error("nopsi.csv", "t,x,y,z,phi,theta\n0,0,0,0,0,0\n").find("missing column 'psi'"),
            std::string::npos);
  EXPECT_NE(load_error("cell.csv", "t,x,y,z,phi,theta,psi\n0,0,0,2,0,0,0\n0.5,1,abc,2,0,0,0\n")
                .find("cell.csv:3:7: y: expected a finite number (got 'abc')"),
            std::string::npos);
  EXPECT_NE(load_error("back.csv", "t,x,y,z,phi,theta,psi\n1,0,0,2,0,0,0\n0.5,0,0,2,0,0,0\n")
                .find("back.csv:3:1: t: time goes backwards"),
            std::string::npos);
  EXPECT_NE(load_error("empty.csv", "t,x,y,z,phi,theta,psi\n").find("no rows"), std::string::npos);
  EXPECT_NE(load_error("nose.csv", "t,x,y,z,phi,theta,psi,nose_x\n0,0,0,2,0,0,0,1\n")
                .find("not all of the columns nose_x,nose_y,nose_z"),
            std::string::npos);
  try {
    read_trajectory("/nonexistent/traj.csv", paper_2d());
    ADD_FAILURE();
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/traj.csv: cannot open file"), std::string::npos);
  }
}

TEST(SceneBuilder, RunDirectoriesListEpisodesWithTheirSummary) {
  const fs::path dir = fs::path(::testing::TempDir()) / "docksim_run_listing";
  fs::remove_all(dir);
  EXPECT_THROW(list_run(dir.string()), LoadError);  // missing
  fs::create_directories(dir / "episodes");
  EXPECT_THROW(list_run(dir.string()), LoadError);  // no episodes
  for (int n : {2, 0, 10}) std::ofstream(dir / "episodes" / ("episode_00" + std::to_string(n) + ".csv"))
                               << wandering_csv();
  std::ofstream(dir / "episodes" / "notes.txt") << "ignored";
  std::ofstream(dir / "summary.json")
      << R"({"scenario": ")" + kScenarios + R"(paper-2d.yaml", "records": [
            {"episode": 0, "success": true}, {"episode": 2}, {"episode": 10, "success": false}]})";
  const RunListing run = list_run(dir.string());
  EXPECT_EQ(run.episodes, (std::vector<int>{0, 2, 10}));
  EXPECT_EQ(run.scenario_file, kScenarios + "paper-2d.yaml");
  EXPECT_EQ(run.success[0], std::optional<bool>(true));
  EXPECT_EQ(run.success[1], std::nullopt);
  EXPECT_EQ(run.success[2], std::optional<bool>(false));
  const auto trajs = read_run(run, paper_2d());
  ASSERT_EQ(trajs.size(), 3u);
  EXPECT_EQ(trajs[2].episode, 10);
  EXPECT_TRUE(trajectory_docked(trajs[0], paper_2d()));   // the summary says so
  EXPECT_FALSE(trajectory_docked(trajs[1], paper_2d()));  // from the file: far from the goal
  // A file the summary does not list is an older run's (stale): not counted. Older summaries
  // name the records "per_episode".
  std::ofstream(dir / "summary.json")
      << R"({"per_episode": [{"episode": 0, "success": true}, {"episode": 10, "success": false}]})";
  EXPECT_EQ(list_run(dir.string()).episodes, (std::vector<int>{0, 10}));
  std::ofstream(dir / "summary.json") << R"({"records": [{"episode": 5, "success": true}]})";
  EXPECT_THROW(list_run(dir.string()), LoadError);  // lists none of the files
  std::ofstream(dir / "summary.json") << "{ not json";
  EXPECT_THROW(list_run(dir.string()), LoadError);
}

TEST(SceneBuilder, ScenarioDetailsBecomeSceneParts) {
  // Planar: flat region and goal zone, workspace box at the goal depth, no current.
  const Figure planar = build_figure(paper_2d(), {});
  ASSERT_EQ(planar.scene.translucent.size(), 2u);
  for (const auto& m : planar.scene.translucent)
    for (const auto& p : m.vertices) EXPECT_NEAR(p.z(), 2.0, 0.05);
  ASSERT_TRUE(planar.scene.workspace_W);
  EXPECT_TRUE(planar.scene.workspace_W->min().isApprox(V3(-9, -9, 2)));
  EXPECT_FALSE(planar.scene.current);
  EXPECT_GT(planar.seabed_depth_m, 2.57 + 2.9);
  // Gauss-Markov current: an arrow along the mean direction (-2.7 rad), labelled 0.2 m/s.
  const Figure gm = build_figure(load_scenario(kScenarios + "currents-gauss-markov.yaml"), {});
  ASSERT_TRUE(gm.scene.current);
  const V3 v = gm.scene.current->vector_W.normalized();
  EXPECT_NEAR(std::atan2(v.y(), v.x()), -2.7, 1e-9);
  EXPECT_EQ(gm.scene.current->label, "0.2 m/s");
  // 6 DOF: a solid pyramid (both z signs), a workspace box with depth.
  const Figure six = build_figure(load_scenario(kScenarios + "pyramid-3d.yaml"), {});
  const auto& pyramid = six.scene.translucent.front();
  double zmin = 1e9, zmax = -1e9;
  for (const auto& p : pyramid.vertices) zmin = std::min(zmin, p.z()), zmax = std::max(zmax, p.z());
  EXPECT_NEAR(zmax - zmin, 2 * 3.5 * std::tan(0.3), 1e-9);
  EXPECT_GT(six.scene.workspace_W->sizes().z(), 8.9);
  // Rotated station: the workspace is drawn as polylines without markers.
  const Figure rotated = build_figure(load_scenario(kScenarios + "custom-mesh.yaml"), {});
  EXPECT_FALSE(rotated.scene.workspace_W);
  ASSERT_FALSE(rotated.scene.polylines.empty());
  EXPECT_FALSE(rotated.scene.polylines.front().start_marker);
}

TEST(SceneBuilder, ShapesHaveTheirDimensions) {
  const RenderMesh hull = make_capsule(3.0, 0.28, V3(-0.15, 0, 0), Eigen::Matrix3d::Identity(),
                                       V3(1, 2, 3), {1, 1, 1, 1});
  Eigen::AlignedBox3d b;
  for (const auto& p : hull.vertices) b.extend(p);
  EXPECT_NEAR(b.min().x(), 1 - 1.65, 1e-12);
  EXPECT_NEAR(b.max().x(), 1 + 1.35, 1e-12);
  EXPECT_NEAR(b.sizes().y(), 0.28, 1e-3);
  const RenderMesh flat = make_loft({{0, 0, 0}, {-3.5, 1.5, 0}}, Eigen::Matrix3d::Identity(),
                                    V3::Zero(), {1, 1, 1, 1});
  EXPECT_EQ(flat.triangles.size(), 1u);  // the degenerate half of the quad is dropped
}

}  // namespace
}  // namespace docksim
