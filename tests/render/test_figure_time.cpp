// Figures at a time and everything a scenario holds: a path cut at t has no pixels beyond the pose
// at t; the map's obstacles of sonar-2d are drawn where project() puts them; the sonar fan comes
// from the recorded ranges, or is recomputed from the map; contacts are sized by impulse; the
// legend is there unless switched off; set_figure_time keeps the static part.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "docksim/kinematics.h"
#include "docksim/scene_builder.h"
#include "render_test_pixels.h"

namespace docksim {
namespace {

namespace fs = std::filesystem;
using render_test::pixel_at;
using render_test::Rgb;

const std::string kScenarios = std::string(DOCKSIM_SOURCE_DIR) + "/scenarios/";

const ScenarioDef& scenario(const std::string& name) {
  static std::map<std::string, ScenarioDef> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, load_scenario(kScenarios + name + ".yaml")).first;
  return it->second;
}

// A straight run north along y = 4 m at the station depth, from x = -8 to x = 4, 1 m/s, heading north.
TrajectoryData straight_run(const ScenarioDef& s) {
  TrajectoryData t;
  t.file = "<straight>";
  for (int k = 0; k <= 24; ++k) {
    const double x = -8.0 + 0.5 * k;
    t.t.push_back(0.5 * k);
    t.p_W.emplace_back(x, 4.0, 2.0);
    t.euler.emplace_back(0, 0, 0);
    t.nose_W.push_back(t.p_W.back() + s.vehicle.nose_B);
  }
  return t;
}

// Pixels of the path's colour (within 10 per channel) in the picture, in rows above `row` (north of
// it in a top view) or at and below it.
std::pair<int, int> path_pixels(const Image& im, const Eigen::Vector4f& c, double row) {
  int above = 0, below = 0;
  for (int r = 0; r < im.height; ++r)
    for (int col = 0; col < im.width; ++col) {
      const auto* p = im.at(col, r);
      if (std::abs(p[0] - 255 * c[0]) < 10 && std::abs(p[1] - 255 * c[1]) < 10 && std::abs(p[2] - 255 * c[2]) < 10)
        (r < row ? above : below)++;
    }
  return {above, below};
}

TEST(FigureTime, PathIsDrawnOnlyUpToTheTime) {
  const ScenarioDef& s = scenario("paper-2d");
  const TrajectoryData run = straight_run(s);
  FigureOptions fo;
  fo.vehicle = false;  // the path alone
  fo.legend = false;
  fo.seabed = false;
  fo.vehicle_time = 5.0;  // nose at x = -8 + 5 + nose
  const Figure cut = build_figure(s, {run}, fo);
  fo.vehicle_time.reset();
  const Figure whole = build_figure(s, {run}, fo);
  CameraDef cam = figure_camera(whole, CameraDef::Kind::kTop, 640, 360);
  cam.samples = 1;
  cam.fog = false;
  Renderer renderer;
  const Image a = renderer.render(cut.scene, cam), b = renderer.render(whole.scene, cam);
  // The same view for both: fitted to the whole path.
  const Eigen::Vector3d nose_t = Eigen::Vector3d(-3.0, 4.0, 2.0) + s.vehicle.nose_B;
  EXPECT_NEAR((project(cut.scene, cam, nose_t) - project(whole.scene, cam, nose_t)).norm(), 0.0, 1e-9);
  const double row_t = project(whole.scene, cam, nose_t).y() - 4;  // north is up: later = smaller row
  const Eigen::Vector4f colour = trajectory_colour(0);
  const auto [cut_beyond, cut_before] = path_pixels(a, colour, row_t);
  const auto [whole_beyond, whole_before] = path_pixels(b, colour, row_t);
  EXPECT_EQ(cut_beyond, 0) << "path pixels north of the nose at t = 5 s";
  EXPECT_GT(cut_before, 50);
  EXPECT_GT(whole_beyond, 100);  // the rest of the path, when it is all drawn
  EXPECT_EQ(cut.scene.polylines.back().points.back(), nose_t);
  EXPECT_FALSE(cut.scene.polylines.back().end_marker);  // the episode has not ended at t
  EXPECT_TRUE(whole.scene.polylines.back().end_marker);
}

TEST(FigureTime, SetFigureTimeKeepsTheStaticPart) {
  const ScenarioDef& s = scenario("paper-2d");
  const TrajectoryData run = straight_run(s);
  FigureOptions fo;
  Figure fig = build_figure(s, {run}, fo);
  const std::size_t meshes = fig.scene.meshes.size(), lines = fig.scene.polylines.size();
  const RenderMesh station = fig.scene.meshes.front();
  set_figure_time(fig, s, {run}, fo, 3.0);
  EXPECT_EQ(fig.scene.meshes.size(), meshes);
  EXPECT_EQ(fig.scene.polylines.size(), lines);
  EXPECT_EQ(fig.scene.meshes.front().vertices, station.vertices);
  EXPECT_EQ(fig.scene.annotations.time_stamp, "t = 3.0 s");
  EXPECT_EQ(fig.scene.annotations.banner, "not docked yet");
  set_figure_time(fig, s, {run}, fo, 12.0);
  EXPECT_EQ(fig.scene.annotations.banner.rfind("NOT DOCKED", 0), 0u);
  EXPECT_NEAR(fig.vehicle->p_W.x(), 4.0, 1e-12);
}

TEST(FigureTime, LegendTitleAndNoLegend) {
  const ScenarioDef& s = scenario("paper-2d");
  TrajectoryData run = straight_run(s);
  run.episode = 3;
  run.controller = "baseline";
  FigureOptions fo;
  const Figure with = build_figure(s, {run}, fo);
  EXPECT_EQ(with.scene.annotations.title, "paper-2d · baseline · episode 3");
  std::vector<std::string> texts;
  for (const auto& e : with.scene.annotations.legend) texts.push_back(e.text);
  for (const char* want : {"station", "docking region", "capture volume (docked: nose inside)", "nose path, episode 3",
                           "start", "end: docked", "end: not docked", "vehicle", "workspace"})
    EXPECT_NE(std::find(texts.begin(), texts.end(), want), texts.end()) << want;
  fo.legend = false;
  const Figure without = build_figure(s, {run}, fo);
  EXPECT_TRUE(without.scene.annotations.legend.empty());
  EXPECT_TRUE(without.scene.annotations.title.empty());
  CameraDef cam = figure_camera(with, CameraDef::Kind::kTop, 640, 360);
  cam.samples = 1;
  Renderer renderer;
  const Image a = renderer.render(with.scene, cam), b = renderer.render(without.scene, cam);
  int differ = 0;  // the legend box, bottom right
  for (int r = 240; r < 360; ++r)
    for (int c = 420; c < 640; ++c) differ += a.at(c, r)[0] != b.at(c, r)[0] || a.at(c, r)[2] != b.at(c, r)[2];
  EXPECT_GT(differ, 3000);
}

TEST(FigureTime, Sonar2dDrawsItsObstaclesAndSeabed) {
  const ScenarioDef& s = scenario("sonar-2d");
  ASSERT_EQ(s.obstacle_meshes_W.size(), 2u);
  FigureOptions fo;
  fo.legend = false;
  const Figure fig = build_figure(s, {}, fo);
  FigureOptions none = fo;
  none.obstacles = false;
  const Figure bare = build_figure(s, {}, none);
  EXPECT_EQ(fig.scene.meshes.size(), bare.scene.meshes.size() + 2);
  ASSERT_TRUE(fig.scene.seabed);
  EXPECT_DOUBLE_EQ(fig.scene.seabed->depth_m, 6.0);  // the map's seabed, not the decorative one
  CameraDef cam = figure_camera(fig, CameraDef::Kind::kTop, 640, 360);
  cam.samples = 1;
  Renderer renderer;
  const Image a = renderer.render(fig.scene, cam);
  // The pile (x -2.5, y -8, top at z 1) and the box (centre x 5, y 0, top at z 2): rust-coloured
  // (red above green above blue), where the water is blue-green.
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(-2.5, -8.0, 1.0), Eigen::Vector3d(5.0, 0.9, 2.0)}) {
    const Rgb c = pixel_at(a, project(fig.scene, cam, p));
    EXPECT_TRUE(c.r > c.g + 20 && c.g > c.b) << "obstacle at " << p.transpose() << ": " << c;
    const Rgb w = pixel_at(renderer.render(bare.scene, cam), project(bare.scene, cam, p));
    EXPECT_FALSE(w.r > w.g + 20 && w.g > w.b) << "no obstacle drawn: " << w;
  }
}

TEST(FigureTime, SonarFanFromRecordedRangesOrRecomputed) {
  const ScenarioDef& s = scenario("sonar-2d");
  const std::size_t beams = std::size_t(s.sensors.at(0).sonar.beams);
  TrajectoryData run = straight_run(s);
  FigureOptions fo;
  const Figure recomputed = build_figure(s, {run}, fo);
  const std::size_t moving = recomputed.scene.polylines.size() - recomputed.static_polylines;
  EXPECT_EQ(moving, 1 + beams);  // the path and one ray per beam
  bool said = false;
  for (const auto& e : recomputed.scene.annotations.legend) said |= e.text == "sonar hit (recomputed, noise-free)";
  EXPECT_TRUE(said);
  // Recorded: every beam 3 m at every row; the rays end 3 m from the beam origin.
  TrajectoryData::SonarTrack track;
  track.sensor = 0;
  track.ranges.assign(run.t.size(), std::vector<double>(beams, 3.0));
  run.sonar = {track};
  const Figure recorded = build_figure(s, {run}, fo);
  const Eigen::Vector3d origin = run.p_W.back() + s.sensors[0].sonar.position_B;
  for (std::size_t k = recorded.static_polylines + 1; k < recorded.scene.polylines.size(); ++k) {
    const auto& ray = recorded.scene.polylines[k];
    EXPECT_NEAR((ray.points.back() - origin).norm(), 3.0, 1e-9);
    EXPECT_TRUE(ray.end_marker);  // a hit
    EXPECT_FALSE(ray.fit);
  }
}

TEST(FigureTime, ContactsSizedByImpulseUpToTheTime) {
  const ScenarioDef& s = scenario("paper-2d");
  TrajectoryData run = straight_run(s);
  run.contacts = {{2.0, Eigen::Vector3d(-2, 4, 2), 4.0, 0.3, "outside"}, {8.0, Eigen::Vector3d(1, 4, 2), 40.0, 0.9, "cone"}};
  FigureOptions fo;
  fo.vehicle_time = 5.0;
  const Figure early = build_figure(s, {run}, fo);
  ASSERT_EQ(early.scene.points.size(), 1u);
  fo.vehicle_time.reset();
  const Figure late = build_figure(s, {run}, fo);
  ASSERT_EQ(late.scene.points.size(), 2u);
  const double r4 = late.scene.points[0].radius_px, r40 = late.scene.points[1].radius_px;
  EXPECT_NEAR(r40 / r4, std::sqrt(10.0), 1e-6);  // area proportional to the impulse
}

}  // namespace
}  // namespace docksim
