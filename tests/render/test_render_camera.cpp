// Camera geometry through project(): orientations documented in render.h, fitting, explicit
// bounds, chase placement. No GL context needed.
#include <gtest/gtest.h>

#include <cmath>

#include "docksim/render.h"
#include "render_test_scenes.h"

namespace docksim {
namespace {

using V3 = Eigen::Vector3d;

RenderScene workspace_scene() {
  RenderScene scene;
  scene.workspace_W = Eigen::AlignedBox3d(V3(-9, -6, 0), V3(9, 6, 4));
  return scene;
}

CameraDef camera(CameraDef::Kind kind, int w = 1280, int h = 720) {
  CameraDef cam;
  cam.kind = kind;
  cam.width = w;
  cam.height = h;
  return cam;
}

TEST(RenderCamera, TopViewIsAMapNorthUpEastRight) {
  const RenderScene scene = workspace_scene();
  const CameraDef cam = camera(CameraDef::Kind::kTop);
  const Eigen::Vector2d o = project(scene, cam, V3(0, 0, 2));
  const Eigen::Vector2d north = project(scene, cam, V3(1, 0, 2));
  const Eigen::Vector2d east = project(scene, cam, V3(0, 1, 2));
  EXPECT_NEAR(o.x(), 640, 1e-9);  // the fitted centre is the image centre
  EXPECT_NEAR(o.y(), 360, 1e-9);
  EXPECT_NEAR(north.x(), o.x(), 1e-9);
  EXPECT_LT(north.y(), o.y());  // north is up
  EXPECT_NEAR(east.y(), o.y(), 1e-9);
  EXPECT_GT(east.x(), o.x());                              // east is right
  EXPECT_NEAR(o.y() - north.y(), east.x() - o.x(), 1e-9);  // square pixels
  // Orthographic: depth does not move a point.
  EXPECT_LT((project(scene, cam, V3(0, 0, 3.9)) - o).norm(), 1e-9);
}

TEST(RenderCamera, SideViewNorthRightDepthDown) {
  const RenderScene scene = workspace_scene();
  const CameraDef cam = camera(CameraDef::Kind::kSide);
  const Eigen::Vector2d o = project(scene, cam, V3(0, 0, 2));
  const Eigen::Vector2d north = project(scene, cam, V3(1, 0, 2));
  const Eigen::Vector2d deeper = project(scene, cam, V3(0, 0, 3));
  EXPECT_GT(north.x(), o.x());
  EXPECT_NEAR(north.y(), o.y(), 1e-9);
  EXPECT_GT(deeper.y(), o.y());
  EXPECT_NEAR(deeper.x(), o.x(), 1e-9);
  EXPECT_LT((project(scene, cam, V3(0, 5, 2)) - o).norm(), 1e-9);  // looking along y
}

TEST(RenderCamera, IsoViewKeepsWorldUpAndLooksNorthEast) {
  const RenderScene scene = workspace_scene();
  const CameraDef cam = camera(CameraDef::Kind::kIso);
  const Eigen::Vector2d o = project(scene, cam, V3(0, 0, 2));
  EXPECT_LT(project(scene, cam, V3(0, 0, 1)).y(), o.y());  // shallower is higher in the image
  // Looking north-east: north-west is to the left, south-east to the right, north-east up.
  EXPECT_LT(project(scene, cam, V3(1, -1, 2)).x(), o.x());
  EXPECT_GT(project(scene, cam, V3(-1, 1, 2)).x(), o.x());
  EXPECT_LT(project(scene, cam, V3(1, 1, 2)).y(), o.y());
}

TEST(RenderCamera, ViewsFitTheSceneWithTheMargin) {
  const RenderScene scene = workspace_scene();
  for (auto kind : {CameraDef::Kind::kTop, CameraDef::Kind::kSide, CameraDef::Kind::kIso})
    for (auto [w, h] : {std::pair{1280, 720}, {480, 800}}) {
      const CameraDef cam = camera(kind, w, h);
      double lo_c = 1e9, hi_c = -1e9, lo_r = 1e9, hi_r = -1e9;
      for (int i = 0; i < 8; ++i) {
        const auto& b = *scene.workspace_W;
        const Eigen::Vector2d p =
            project(scene, cam,
                    V3((i & 1) ? b.max().x() : b.min().x(), (i & 2) ? b.max().y() : b.min().y(),
                       (i & 4) ? b.max().z() : b.min().z()));
        lo_c = std::min(lo_c, p.x()), hi_c = std::max(hi_c, p.x());
        lo_r = std::min(lo_r, p.y()), hi_r = std::max(hi_r, p.y());
      }
      SCOPED_TRACE(::testing::Message() << "kind " << int(kind) << " size " << w << "x" << h);
      EXPECT_GE(lo_c, 0);
      EXPECT_LE(hi_c, w);
      EXPECT_GE(lo_r, 0);
      EXPECT_LE(hi_r, h);
      // Tight in the limiting direction: the margin (6% of the largest extent each side, so a
      // little more along a shorter side) and no more.
      const double fill = std::max((hi_c - lo_c) / w, (hi_r - lo_r) / h);
      EXPECT_GT(fill, 0.84);
      EXPECT_LT(fill, 1.0 / 1.12 + 1e-6);
    }
}

TEST(RenderCamera, ExplicitBoundsOverrideTheScene) {
  const RenderScene scene = workspace_scene();
  CameraDef cam = camera(CameraDef::Kind::kTop, 1000, 1000);
  cam.margin = 0;
  cam.view_bounds_W = Eigen::AlignedBox3d(V3(-1, 2, 0), V3(1, 4, 3));
  const Eigen::Vector2d c = project(scene, cam, V3(0, 3, 1));
  EXPECT_NEAR(c.x(), 500, 1e-9);
  EXPECT_NEAR(c.y(), 500, 1e-9);
  const Eigen::Vector2d ne = project(scene, cam, V3(1, 4, 1));
  EXPECT_NEAR(ne.x(), 1000, 1e-9);  // the bounds fill the square image exactly
  EXPECT_NEAR(ne.y(), 0, 1e-9);
}

TEST(RenderCamera, ChaseSitsBehindAndAboveTheVehicle) {
  const RenderScene scene = render_test::docking_scene(render_test::pose_on_first_trajectory(0.3));
  CameraDef cam = camera(CameraDef::Kind::kChase);
  const double yaw = 0.7;
  cam.p_WB = V3(2, -3, 2);
  cam.R_WB = Eigen::AngleAxisd(yaw, V3::UnitZ()).toRotationMatrix();
  const V3 h(std::cos(yaw), std::sin(yaw), 0);
  // The look-at point ahead of the vehicle is the image centre; the vehicle is below it.
  const Eigen::Vector2d target = project(scene, cam, V3(2, -3, 2) + cam.chase_look_ahead_m * h);
  EXPECT_NEAR(target.x(), 640, 1e-6);
  EXPECT_NEAR(target.y(), 360, 1e-6);
  const Eigen::Vector2d vehicle = project(scene, cam, V3(2, -3, 2));
  EXPECT_NEAR(vehicle.x(), 640, 1e-6);
  EXPECT_GT(vehicle.y(), 360);
  EXPECT_LT(vehicle.y(), 720);
  // Starboard (body +y) is to the right; a point behind the camera does not project.
  EXPECT_GT(project(scene, cam, V3(2, -3, 2) + V3(-std::sin(yaw), std::cos(yaw), 0)).x(), 640);
  EXPECT_TRUE(project(scene, cam, V3(2, -3, 2) - 20 * h).hasNaN());
  // Roll and pitch of the vehicle (ZYX Euler angles) do not tilt the camera.
  CameraDef tilted = cam;
  tilted.R_WB =
      cam.R_WB * Eigen::AngleAxisd(0.2, V3::UnitY()) * Eigen::AngleAxisd(0.3, V3::UnitX());
  EXPECT_LT((project(scene, tilted, V3(5, 5, 3)) - project(scene, cam, V3(5, 5, 3))).norm(), 1e-9);
}

TEST(RenderCamera, EmptySceneStillHasAView) {
  const RenderScene empty;
  for (auto kind : {CameraDef::Kind::kTop, CameraDef::Kind::kSide, CameraDef::Kind::kIso,
                    CameraDef::Kind::kChase})
    EXPECT_TRUE(project(empty, camera(kind), V3::Zero()).allFinite());
}

}  // namespace
}  // namespace docksim
