// Sample images of the docking scene from every camera, written for a human to look at
// (DOCKSIM_RENDER_SAMPLE_DIR), with light content checks so a blank image fails.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <set>

#include "docksim/render.h"
#include "render_test_scenes.h"

namespace docksim {
namespace {

struct Sample {
  const char* name;
  CameraDef::Kind kind;
  bool close_up = false;  // fit the station and docking region only
};

class RenderSamples : public ::testing::TestWithParam<Sample> {};

TEST_P(RenderSamples, DockingSceneLooksPopulated) {
  ::unsetenv("DISPLAY");
  const std::filesystem::path dir = DOCKSIM_RENDER_SAMPLE_DIR;
  std::filesystem::create_directories(dir);
  const Eigen::Isometry3d X_WB = render_test::pose_on_first_trajectory(0.8);
  const RenderScene scene = render_test::docking_scene(X_WB);
  CameraDef cam;
  cam.kind = GetParam().kind;
  cam.p_WB = X_WB.translation();
  cam.R_WB = X_WB.linear();
  if (GetParam().close_up)
    cam.view_bounds_W =
        Eigen::AlignedBox3d(Eigen::Vector3d(-4.0, -1.4, 0.9), Eigen::Vector3d(0.3, 1.4, 5.0));
  const Image image = render(scene, cam);
  const std::string path = (dir / (std::string("docking_") + GetParam().name + ".png")).string();
  write_png(image, path);
  const Image back = read_png(path);
  ASSERT_EQ(back.width, 1280);
  ASSERT_EQ(back.height, 720);
  // Many distinct colours: shading, lines, markers, fog; a blank or single-colour image fails.
  std::set<std::uint32_t> colours;
  for (std::size_t i = 0; i < back.rgba.size(); i += 4)
    colours.insert(back.rgba[i] << 16 | back.rgba[i + 1] << 8 | back.rgba[i + 2]);
  EXPECT_GT(colours.size(), 500u) << path;
}

INSTANTIATE_TEST_SUITE_P(Cameras, RenderSamples,
                         ::testing::Values(Sample{"top", CameraDef::Kind::kTop},
                                           Sample{"side", CameraDef::Kind::kSide},
                                           Sample{"iso", CameraDef::Kind::kIso},
                                           Sample{"chase", CameraDef::Kind::kChase},
                                           Sample{"iso_station", CameraDef::Kind::kIso, true},
                                           Sample{"top_station", CameraDef::Kind::kTop, true}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace docksim
