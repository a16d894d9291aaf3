// Procedural meshes and the sample docking scene. See render_test_scenes.h.
#include "render_test_scenes.h"

#include <algorithm>
#include <cmath>

namespace docksim::render_test {
namespace {

// Catmull-Rom through the waypoints (ends clamped), `per` samples per segment.
std::vector<Eigen::Vector3d> spline(const std::vector<Eigen::Vector3d>& w, int per) {
  std::vector<Eigen::Vector3d> out;
  const int n = int(w.size());
  for (int i = 0; i + 1 < n; ++i) {
    const auto& p0 = w[std::max(i - 1, 0)];
    const auto& p1 = w[i];
    const auto& p2 = w[i + 1];
    const auto& p3 = w[std::min(i + 2, n - 1)];
    for (int k = 0; k < per; ++k) {
      const double t = double(k) / per, t2 = t * t, t3 = t2 * t;
      out.push_back(0.5 * (2 * p1 + (p2 - p0) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t2 +
                           (3 * p1 - p0 - 3 * p2 + p3) * t3));
    }
  }
  out.push_back(w.back());
  return out;
}

std::vector<std::vector<Eigen::Vector3d>> waypoints() {
  using V = Eigen::Vector3d;
  return {
      {V(7.8, 7.6, 2.0), V(3.0, 6.2, 2.1), V(-3.0, 4.6, 2.2), V(-5.6, 1.6, 2.1), V(-3.6, 0.1, 2.0),
       V(-0.4, 0, 2.0)},
      {V(-7.5, 8.1, 2.0), V(-6.8, 4.5, 1.9), V(-5.0, 0.6, 2.0), V(-2.5, 0.05, 2.0),
       V(-0.4, 0, 2.0)},
      {V(-8.0, -7.4, 2.0), V(-7.6, -3.0, 1.8), V(-5.2, -0.5, 2.0), V(-2.6, 0.0, 2.0),
       V(-0.4, 0, 2.0)},
      {V(7.3, -8.2, 2.0), V(4.0, -6.3, 2.1), V(0.0, -4.6, 2.3), V(-3.2, -3.9, 2.4),
       V(-4.8, -6.2, 2.5), V(-4.6, -8.3, 2.6)},
  };
}

}  // namespace

RenderMesh make_revolution(const std::vector<Eigen::Vector2d>& profile, int sides,
                           const Eigen::Isometry3d& X_WS, const Eigen::Vector4f& rgba) {
  return docksim::make_revolution(profile, sides, X_WS.linear(), X_WS.translation(), rgba);
}

RenderScene docking_scene(const Eigen::Isometry3d& X_WB) {
  RenderScene scene;
  const Eigen::Vector3d station_W(0, 0, 2);
  const Eigen::Isometry3d X_WS{Eigen::Translation3d(station_W)};
  // Funnel station (as assets/stations/funnel_station.obj): mouth, cone, tube, back plate.
  scene.meshes.push_back(
      make_revolution({{-2.6, 0.57}, {-1.8, 0.19}, {0.0, 0.19}, {0.02, 0.19}, {0.02, 0.0}}, 64,
                      X_WS, {0.80f, 0.82f, 0.84f, 1.f}));
  // Legs and a skid to the seabed.
  const Eigen::Vector4f steel{0.55f, 0.57f, 0.60f, 1.f};
  for (double x : {-2.0, -0.3})
    for (double y : {-0.45, 0.45})
      scene.meshes.push_back(make_box({x, y, 3.6}, {0.04, 0.04, 1.4}, steel));
  for (double y : {-0.45, 0.45})
    scene.meshes.push_back(make_box({-1.15, y, 4.95}, {1.1, 0.06, 0.05}, steel));
  // Vehicle hull: DeepLeng-like, 3.0 m long, 0.28 m diameter, nose 1.35 m ahead of the centre.
  scene.meshes.push_back(make_revolution({{-1.65, 0.0},
                                          {-1.5, 0.09},
                                          {-1.25, 0.14},
                                          {1.1, 0.14},
                                          {1.26, 0.12},
                                          {1.33, 0.07},
                                          {1.35, 0.0}},
                                         48, X_WB, {1.0f, 0.6f, 0.1f, 1.f}));
  scene.translucent.push_back(
      make_docking_pyramid(station_W, 3.5, 0.4, 0.3, {0.25f, 0.95f, 0.55f, 0.22f}));
  const Eigen::Vector4f colours[4] = {{1.0f, 0.62f, 0.1f, 1.f},
                                      {0.98f, 0.88f, 0.3f, 1.f},
                                      {1.0f, 0.5f, 0.72f, 1.f},
                                      {0.55f, 0.9f, 1.0f, 1.f}};
  const auto w = waypoints();
  for (std::size_t i = 0; i < w.size(); ++i) {
    RenderPolyline line;
    line.points = spline(w[i], 24);
    line.rgba = colours[i];
    line.end_rgba =
        i == 3 ? Eigen::Vector4f(0.95f, 0.2f, 0.2f, 1.f) : Eigen::Vector4f(0.3f, 0.95f, 0.4f, 1.f);
    scene.polylines.push_back(line);
  }
  scene.seabed = RenderSeabed{};
  scene.seabed->depth_m = 5.0;
  scene.workspace_W = Eigen::AlignedBox3d(Eigen::Vector3d(-9, -9, 0), Eigen::Vector3d(9, 9, 4));
  scene.current = RenderArrow{};
  scene.current->origin_W = Eigen::Vector3d(6.5, -3.0, 2.0);
  scene.current->vector_W = Eigen::Vector3d(-0.8, 2.4, 0.0);
  scene.current->label = "0.25 m/s";
  return scene;
}

Eigen::Isometry3d pose_on_first_trajectory(double t) {
  const auto pts = spline(waypoints()[0], 24);
  const int i = std::clamp(int(t * (pts.size() - 2)), 0, int(pts.size()) - 2);
  const Eigen::Vector3d h = (pts[i + 1] - pts[i]).normalized();
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() =
      Eigen::AngleAxisd(std::atan2(h.y(), h.x()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_WB.translation() = pts[i] - 1.35 * X_WB.linear().col(0);  // the trajectory is the nose
  return X_WB;
}

}  // namespace docksim::render_test
