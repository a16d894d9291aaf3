// Renderer content tests: what is drawn lands where project() says, sizes, determinism, no
// display, PNG round trip, bad sizes.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "docksim/render.h"
#include "render_test_pixels.h"
#include "render_test_scenes.h"

namespace docksim {
namespace {

using render_test::is_blue;
using render_test::is_magenta;
using render_test::is_red;
using render_test::pixel_at;
using V3 = Eigen::Vector3d;

const Eigen::Vector4f kRed{0.9f, 0.1f, 0.1f, 1.f};

// Workspace |x|, |y| <= 10 m, 0..4 m deep: it fixes the view, so adding a small object inside it
// does not move the camera.
RenderScene base_scene() {
  RenderScene scene;
  scene.workspace_W = Eigen::AlignedBox3d(V3(-10, -10, 0), V3(10, 10, 4));
  scene.scale_bar = false;
  return scene;
}

CameraDef top_camera(int w = 800, int h = 600) {
  CameraDef cam;
  cam.kind = CameraDef::Kind::kTop;
  cam.width = w;
  cam.height = h;
  return cam;
}

std::string invalid_argument_message(const CameraDef& cam) {
  try {
    render(base_scene(), cam);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no std::invalid_argument)";
}

TEST(RenderImage, SizeIsHonoured) {
  for (auto [w, h] : {std::pair{1280, 720}, {640, 480}, {333, 777}, {100, 37}, {1, 1}}) {
    CameraDef cam = top_camera(w, h);
    const Image image = render(base_scene(), cam);
    EXPECT_EQ(image.width, w);
    EXPECT_EQ(image.height, h);
    EXPECT_EQ(image.rgba.size(), std::size_t(w) * h * 4);
    const std::string path = ::testing::TempDir() + "/size_" + std::to_string(w) + ".png";
    write_png(image, path);
    const Image back = read_png(path);
    EXPECT_EQ(back.width, w);
    EXPECT_EQ(back.height, h);
  }
}

TEST(RenderImage, BoxAppearsAtItsProjectedPixel) {
  const CameraDef cam = top_camera();
  const Image empty = render(base_scene(), cam);
  for (const V3& c_W : {V3(3, -4, 1), V3(-6, 7, 2.5)}) {
    RenderScene scene = base_scene();
    scene.meshes.push_back(render_test::make_box(c_W, V3(0.4, 0.4, 0.4), kRed));
    const Image image = render(scene, cam);
    SCOPED_TRACE("box at " + std::to_string(c_W.x()) + ", " + std::to_string(c_W.y()));
    // Inside the box's footprint: red. Just outside (1 m east, 1 m south): not.
    EXPECT_TRUE(is_red(pixel_at(image, project(scene, cam, c_W))))
        << pixel_at(image, project(scene, cam, c_W));
    EXPECT_TRUE(is_red(pixel_at(image, project(scene, cam, c_W + V3(0.3, -0.3, 0)))));
    EXPECT_FALSE(is_red(pixel_at(image, project(scene, cam, c_W + V3(0, 1.0, 0)))));
    EXPECT_FALSE(is_red(pixel_at(image, project(scene, cam, c_W + V3(-1.0, 0, 0)))));
    // Well away: exactly the background of the scene without the box.
    const Eigen::Vector2d away = project(scene, cam, c_W + V3(0, 3, 0));
    EXPECT_EQ(pixel_at(image, away), pixel_at(empty, away));
    EXPECT_FALSE(is_red(pixel_at(empty, project(scene, cam, c_W))));
  }
}

TEST(RenderImage, BoxAppearsAtItsProjectedPixelInPerspective) {
  for (auto kind : {CameraDef::Kind::kIso, CameraDef::Kind::kSide}) {
    CameraDef cam = top_camera();
    cam.kind = kind;
    RenderScene scene = base_scene();
    const V3 c_W(2, 5, 1);
    scene.meshes.push_back(render_test::make_box(c_W, V3(0.5, 0.5, 0.5), kRed));
    const Image image = render(scene, cam);
    SCOPED_TRACE(kind == CameraDef::Kind::kIso ? "iso" : "side");
    EXPECT_TRUE(is_red(pixel_at(image, project(scene, cam, c_W))))
        << pixel_at(image, project(scene, cam, c_W));
    EXPECT_FALSE(is_red(pixel_at(image, project(scene, cam, c_W + V3(2, 0, 0)))));
  }
}

TEST(RenderImage, PolylineMarkersAtProjectedEnds) {
  RenderScene scene = base_scene();
  RenderPolyline line;
  line.points = {V3(-6, -6, 2), V3(-2, -5, 2), V3(3, 0, 2), V3(6, 5, 2)};
  line.rgba = {0.1f, 0.3f, 1.f, 1.f};
  line.end_rgba = {1.f, 0.1f, 1.f, 1.f};
  line.width_px = 3;
  line.marker_px = 6;
  scene.polylines.push_back(line);
  const CameraDef cam = top_camera();
  const Image image = render(scene, cam);
  const Eigen::Vector2d start = project(scene, cam, line.points.front());
  const Eigen::Vector2d end = project(scene, cam, line.points.back());
  // Screen directions of the first and last segments.
  const Eigen::Vector2d d0 = (project(scene, cam, line.points[1]) - start).normalized();
  const Eigen::Vector2d d1 = (end - project(scene, cam, line.points[2])).normalized();
  EXPECT_TRUE(is_blue(pixel_at(image, start))) << pixel_at(image, start);
  EXPECT_TRUE(is_blue(pixel_at(image, start - 3 * d0)));    // the disc, behind the line's start
  EXPECT_FALSE(is_blue(pixel_at(image, start - 14 * d0)));  // past the disc: background
  EXPECT_TRUE(is_magenta(pixel_at(image, end))) << pixel_at(image, end);
  EXPECT_TRUE(is_magenta(pixel_at(image, end + 4 * d1)));  // the square, past the line's end
  EXPECT_FALSE(is_magenta(pixel_at(image, end + 14 * d1)));
  EXPECT_FALSE(is_magenta(pixel_at(image, start)));
  // The line itself passes through the projection of a point on its middle segment.
  const Eigen::Vector2d mid = project(scene, cam, 0.5 * (line.points[1] + line.points[2]));
  EXPECT_TRUE(is_blue(pixel_at(image, mid))) << pixel_at(image, mid);
}

TEST(RenderImage, SameSceneSamePixelsMovedObjectDiffers) {
  RenderScene scene = render_test::docking_scene(render_test::pose_on_first_trajectory(0.5));
  for (auto kind : {CameraDef::Kind::kTop, CameraDef::Kind::kIso}) {
    CameraDef cam = top_camera(640, 360);
    cam.kind = kind;
    Renderer renderer;
    const Image a = renderer.render(scene, cam);
    RenderScene moved = scene;
    for (auto& p : moved.meshes.back().vertices) p += V3(0.5, 0, 0);  // the vehicle
    const Image b = renderer.render(moved, cam);
    const Image a_again = renderer.render(scene, cam);  // a kept context leaks no state
    const Image a_fresh = render(scene, cam);           // nor does a new one differ
    EXPECT_EQ(a.rgba, a_again.rgba);
    EXPECT_EQ(a.rgba, a_fresh.rgba);
    EXPECT_NE(a.rgba, b.rgba);
  }
}

TEST(RenderImage, OneRendererPerThreadRendersInParallel) {
  const RenderScene scene = render_test::docking_scene(render_test::pose_on_first_trajectory(0.6));
  CameraDef cam = top_camera(320, 180);
  cam.kind = CameraDef::Kind::kIso;
  const Image expected = render(scene, cam);
  std::vector<Image> got(2);
  std::vector<std::thread> threads;
  for (auto& image : got)
    threads.emplace_back([&scene, &cam, &image] {
      Renderer renderer;
      for (int i = 0; i < 3; ++i) image = renderer.render(scene, cam);
    });
  for (auto& t : threads) t.join();
  for (const auto& image : got) EXPECT_EQ(image.rgba, expected.rgba);
}

TEST(RenderImage, RunsWithoutADisplay) {
  ::unsetenv("DISPLAY");
  ::unsetenv("WAYLAND_DISPLAY");
  ASSERT_EQ(std::getenv("DISPLAY"), nullptr);
  RenderScene scene = base_scene();
  scene.meshes.push_back(render_test::make_box(V3(0, 0, 1), V3(1, 1, 1), kRed));
  const CameraDef cam = top_camera(320, 240);
  const Image image = render(scene, cam);
  EXPECT_TRUE(is_red(pixel_at(image, project(scene, cam, V3(0, 0, 1)))));
  ::setenv("DISPLAY", ":4711", 1);  // a display that does not exist is ignored as well
  EXPECT_EQ(render(scene, cam).rgba, image.rgba);
  ::unsetenv("DISPLAY");
}

TEST(RenderImage, BadSizesAreRejectedWithTheSize) {
  struct Bad {
    int w, h, samples;
    const char* says;
  };
  for (const Bad& bad :
       {Bad{0, 720, 1, "0x720"}, Bad{-5, 100, 1, "-5x100"}, Bad{8193, 100, 1, "8193x100"},
        Bad{100, 100000, 1, "100x100000"}, Bad{640, 0, 1, "640x0"}, Bad{640, 480, 0, "samples 0"},
        Bad{640, 480, 5, "samples 5"}}) {
    CameraDef cam = top_camera(bad.w, bad.h);
    cam.samples = bad.samples;
    EXPECT_NE(invalid_argument_message(cam).find(bad.says), std::string::npos)
        << invalid_argument_message(cam);
    EXPECT_THROW(project(base_scene(), cam, V3::Zero()), std::invalid_argument);
  }
  CameraDef cam = top_camera(8192, 100);  // the largest size is fine (samples reduced to fit)
  cam.samples = 4;
  EXPECT_NO_THROW(project(base_scene(), cam, V3::Zero()));
}

TEST(RenderImage, PngRoundTripKeepsPixels) {
  const Image image = render(render_test::docking_scene(render_test::pose_on_first_trajectory(0.3)),
                             top_camera(400, 300));
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "docksim_png";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "round_trip.png").string();
  write_png(image, path);
  write_png(image, path);  // overwriting is fine
  const Image back = read_png(path);
  EXPECT_EQ(back.width, image.width);
  EXPECT_EQ(back.height, image.height);
  EXPECT_EQ(back.rgba, image.rgba);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1)
      << "temporary file left";
  try {
    write_png(image, "/nonexistent-dir/x.png");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.png"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_png((dir / "missing.png").string()), std::runtime_error);
}

// llvmpipe splits the frame into tiles over LP_NUM_THREADS threads; pixels must not depend on
// it. The child writes the frame in a fresh process with a given thread count.
const char* kChildEnv = "DOCKSIM_RENDER_CHILD_OUT";

Image standard_frame() {
  CameraDef cam = top_camera(640, 360);
  cam.kind = CameraDef::Kind::kIso;
  return render(render_test::docking_scene(render_test::pose_on_first_trajectory(0.7)), cam);
}

TEST(RenderDeterminism, ChildWritesStandardFrame) {
  const char* out = std::getenv(kChildEnv);
  if (!out) GTEST_SKIP() << "runs as the child of IdenticalAcrossLlvmpipeThreadCounts";
  write_png(standard_frame(), out);
}

TEST(RenderDeterminism, IdenticalAcrossLlvmpipeThreadCounts) {
  if (std::getenv(kChildEnv)) GTEST_SKIP();
  const Image here = standard_frame();
  const std::string exe = std::filesystem::read_symlink("/proc/self/exe").string();
  for (int threads : {1, 2, 3}) {
    const std::string out = ::testing::TempDir() + "/threads_" + std::to_string(threads) + ".png";
    const std::string cmd =
        "LP_NUM_THREADS=" + std::to_string(threads) + " " + kChildEnv + "=" + out + " '" + exe +
        "' --gtest_filter=RenderDeterminism.ChildWritesStandardFrame > /dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    EXPECT_EQ(read_png(out).rgba, here.rgba) << "LP_NUM_THREADS=" << threads;
  }
}

}  // namespace
}  // namespace docksim
