// Real text and the annotations (FreeType): a legend, a title, a time stamp, a banner and the axis
// triad change the pixels where they are drawn and nowhere else; different text draws different
// pixels; the same scene draws the same pixels.
#include <gtest/gtest.h>

#include <cstdlib>

#include "docksim/render.h"
#include "docksim/render_shapes.h"
#include "render_test_pixels.h"

namespace docksim {
namespace {

RenderScene plain_scene() {
  RenderScene s;
  s.meshes.push_back(make_box(Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(2, 3, 0.5), {0.8f, 0.8f, 0.8f, 1.f}));
  s.scale_bar = false;
  return s;
}

// Pixels that differ between two images inside [c0, c1) x [r0, r1).
int differing(const Image& a, const Image& b, int c0, int r0, int c1, int r1) {
  int n = 0;
  for (int r = r0; r < r1; ++r)
    for (int c = c0; c < c1; ++c)
      for (int k = 0; k < 3; ++k)
        if (a.at(c, r)[k] != b.at(c, r)[k]) {
          ++n;
          break;
        }
  return n;
}

CameraDef camera(int w = 640, int h = 360) {
  CameraDef cam;
  cam.width = w;
  cam.height = h;
  cam.samples = 1;
  return cam;
}

TEST(RenderAnnotations, LegendDrawsInTheBottomRightOnly) {
  Renderer renderer;
  RenderScene bare = plain_scene(), with = bare;
  with.annotations.legend = {{LegendEntry::Swatch::kPatch, {0.8f, 0.8f, 0.8f, 1.f}, "station", 0},
                             {LegendEntry::Swatch::kLine, {1.f, 0.5f, 0.1f, 1.f}, "nose path, episode 3", 0},
                             {LegendEntry::Swatch::kDisc, {1.f, 0.3f, 0.85f, 0.9f}, "contact", 7}};
  const Image a = renderer.render(bare, camera()), b = renderer.render(with, camera());
  EXPECT_GT(differing(a, b, 400, 240, 640, 360), 2000);  // the box of three lines
  EXPECT_EQ(differing(a, b, 0, 0, 640, 200), 0);           // nothing above it
  EXPECT_EQ(differing(a, b, 0, 0, 300, 360), 0);           // nor left of it
}

TEST(RenderAnnotations, TitleAndTimeStampAreTextAtTheTop) {
  Renderer renderer;
  RenderScene bare = plain_scene(), titled = bare, other = bare;
  titled.annotations.title = "paper-2d · baseline · episode 3";
  titled.annotations.time_stamp = "t = 12.5 s";
  other.annotations.title = "sonar-2d · baseline · episode 3";
  other.annotations.time_stamp = "t = 12.5 s";
  const Image a = renderer.render(bare, camera()), b = renderer.render(titled, camera()),
              c = renderer.render(other, camera());
  EXPECT_GT(differing(a, b, 0, 0, 320, 40), 300);    // title, top left
  EXPECT_GT(differing(a, b, 480, 0, 640, 40), 100);  // time stamp, top right
  EXPECT_EQ(differing(a, b, 0, 60, 640, 360), 0);
  EXPECT_GT(differing(b, c, 0, 0, 320, 40), 50);     // another word, other pixels
  EXPECT_EQ(differing(b, c, 480, 0, 640, 40), 0);    // the same time stamp
  // Text is white on a dark halo: both extremes appear where the title is.
  int white = 0, dark = 0;
  for (int r = 0; r < 40; ++r)
    for (int col = 0; col < 320; ++col) {
      const auto* p = b.at(col, r);
      white += p[0] > 230 && p[1] > 230 && p[2] > 230;
      dark += p[0] < 30 && p[1] < 40 && p[2] < 45;
    }
  EXPECT_GT(white, 100);
  EXPECT_GT(dark, 100);
  EXPECT_EQ(renderer.render(titled, camera()).rgba, b.rgba);  // deterministic
}

TEST(RenderAnnotations, BannerAndAxesDraw) {
  Renderer renderer;
  RenderScene bare = plain_scene(), banner = bare, axes = bare;
  banner.annotations.banner = "DOCKED";
  banner.annotations.banner_rgba = {0.13f, 0.55f, 0.22f, 0.92f};
  axes.annotations.axes = true;
  const Image a = renderer.render(bare, camera()), b = renderer.render(banner, camera()),
              c = renderer.render(axes, camera());
  int green = 0;
  for (int r = 0; r < 60; ++r)
    for (int col = 480; col < 640; ++col) green += render_test::is_green({b.at(col, r)[0], b.at(col, r)[1], b.at(col, r)[2]});
  EXPECT_GT(green, 300);  // the banner's box, top right
  EXPECT_GT(differing(a, c, 0, 200, 200, 360), 300);  // the triad, bottom left
  EXPECT_GT(differing(a, c, 0, 0, 640, 40), 300);     // the view direction in words
}

}  // namespace
}  // namespace docksim
