// docksim render — camera fitting and matrices. See camera.h and the camera table in render.h.
#include "camera.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace docksim::render_detail {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxSizePx = 8192;                    // [px] largest output width/height accepted
constexpr double kIsoAzimuth = 45.0 * kPi / 180;    // [rad] iso camera looks north-east ...
constexpr double kIsoElevation = 35.0 * kPi / 180;  // ... and this far down

// gluLookAt in local coordinates: rows s, u, -f.
Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& f_unit,
                        const Eigen::Vector3d& up) {
  Eigen::Vector3d s = f_unit.cross(up);
  if (s.norm() < 1e-9) s = f_unit.cross(Eigen::Vector3d::UnitX());
  if (s.norm() < 1e-9) s = f_unit.cross(Eigen::Vector3d::UnitY());
  s.normalize();
  const Eigen::Vector3d u = s.cross(f_unit);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f_unit.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f_unit.dot(eye);
  return m;
}

// glOrtho(-hw, hw, -hh, hh, n, f).
Eigen::Matrix4d ortho(double hw, double hh, double n, double f) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = 1.0 / hw;
  m(1, 1) = 1.0 / hh;
  m(2, 2) = -2.0 / (f - n);
  m(2, 3) = -(f + n) / (f - n);
  m(3, 3) = 1.0;
  return m;
}

// gluPerspective(fovy, aspect, n, f).
Eigen::Matrix4d perspective(double fovy_rad, double aspect, double n, double f) {
  const double c = 1.0 / std::tan(fovy_rad / 2);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = c / aspect;
  m(1, 1) = c;
  m(2, 2) = (f + n) / (n - f);
  m(2, 3) = 2 * f * n / (n - f);
  m(3, 2) = -1.0;
  return m;
}

void add_point(Eigen::AlignedBox3d& box, const Eigen::Vector3d& p) {
  if (p.allFinite()) box.extend(p);
}

std::array<Eigen::Vector3d, 8> corners(const Eigen::AlignedBox3d& b) {
  std::array<Eigen::Vector3d, 8> c;
  for (int i = 0; i < 8; ++i)
    c[i] = Eigen::Vector3d((i & 1) ? b.max().x() : b.min().x(), (i & 2) ? b.max().y() : b.min().y(),
                           (i & 4) ? b.max().z() : b.min().z());
  return c;
}

// Smallest and largest distance along f (unit) from eye of the points.
template <class Points>
std::pair<double, double> depth_range(const Points& pts, const Eigen::Vector3d& eye,
                                      const Eigen::Vector3d& f) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& p : pts) {
    const double d = f.dot(p - eye);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  return {lo, hi};
}

// Fog from a little before the nearest content (so content gets a light tint) to visibility
// past it.
// Automatic visibility: 2.5 x `depth_m` (the depth range the camera sees) + 5 m.
void set_fog(ViewSetup& v, const RenderScene& scene, double nearest, double depth_m) {
  const double vis = scene.fog_visibility_m > 0 ? scene.fog_visibility_m : 2.5 * depth_m + 5.0;
  v.fog_start = nearest - 0.2 * vis;
  v.fog_end = nearest + vis;
}

}  // namespace

void check_camera(const CameraDef& camera) {
  if (camera.width < 1 || camera.height < 1 || camera.width > kMaxSizePx ||
      camera.height > kMaxSizePx)
    throw std::invalid_argument(
        "render: image size " + std::to_string(camera.width) + "x" + std::to_string(camera.height) +
        " px is invalid (width and height must be 1.." + std::to_string(kMaxSizePx) + ")");
  if (camera.samples < 1 || camera.samples > 4)
    throw std::invalid_argument("render: samples " + std::to_string(camera.samples) +
                                " is invalid (expected 1..4)");
  if (!(camera.margin >= 0 && camera.margin < 1))
    throw std::invalid_argument("render: margin " + std::to_string(camera.margin) +
                                " is invalid (expected 0 <= margin < 1)");
  if (!(camera.fov_y_deg > 1 && camera.fov_y_deg < 170))
    throw std::invalid_argument("render: fov_y_deg " + std::to_string(camera.fov_y_deg) +
                                " is invalid (expected 1..170)");
}

double nice_floor(double x) {
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  const double m = x / p;
  return (m >= 5 ? 5 : m >= 2 ? 2 : 1) * p;
}

Eigen::AlignedBox3d scene_bounds(const RenderScene& scene) {
  Eigen::AlignedBox3d box;  // empty
  for (const auto* list : {&scene.meshes, &scene.translucent})
    for (const auto& m : *list)
      for (const auto& p : m.vertices) add_point(box, p);
  for (const auto& l : scene.polylines)
    if (l.fit)
      for (const auto& p : l.points) add_point(box, p);
  if (scene.workspace_W) {
    add_point(box, scene.workspace_W->min());
    add_point(box, scene.workspace_W->max());
  }
  if (scene.current) {
    add_point(box, scene.current->origin_W);
    add_point(box, scene.current->origin_W + scene.current->vector_W);
  }
  if (scene.fit_extra_W && !scene.fit_extra_W->isEmpty()) {
    add_point(box, scene.fit_extra_W->min());
    add_point(box, scene.fit_extra_W->max());
  }
  if (box.isEmpty())
    box = Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Ones());
  return box;
}

ViewSetup make_view(const RenderScene& scene, const CameraDef& cam) {
  check_camera(cam);
  ViewSetup v;
  v.width = cam.width;
  v.height = cam.height;
  const double aspect = double(cam.width) / cam.height;
  const Eigen::AlignedBox3d all_W = scene_bounds(scene);
  const Eigen::AlignedBox3d box_W = cam.view_bounds_W ? *cam.view_bounds_W : all_W;
  v.content_W = box_W;
  v.origin_W = box_W.center();
  const double e = std::max(box_W.sizes().maxCoeff(), 1e-6);
  v.extent_m = e;
  const Eigen::Vector3d up_W(0, 0, -1);  // world up in NED

  // Depth range the near/far planes must hold: all content, and the seabed.
  Eigen::AlignedBox3d depth_W = box_W.merged(all_W);
  if (scene.seabed) {
    depth_W.extend(Eigen::Vector3d(depth_W.min().x(), depth_W.min().y(), scene.seabed->depth_m));
  }

  if (cam.kind == CameraDef::Kind::kTop || cam.kind == CameraDef::Kind::kSide) {
    // ---- orthographic: fit the two image axes, match the aspect ratio ----
    const bool top = cam.kind == CameraDef::Kind::kTop;
    const Eigen::Vector3d size = box_W.sizes().cwiseMax(0.02 * e);
    double w_m = top ? size.y() : size.x();  // image right: east (top) / north (side)
    double h_m = top ? size.x() : size.z();  // image up: north (top) / -depth (side)
    const double m = cam.margin * std::max(w_m, h_m);
    w_m += 2 * m;
    h_m += 2 * m;
    if (w_m / h_m < aspect)
      w_m = h_m * aspect;
    else
      h_m = w_m / aspect;
    const double pad = 0.1 * e + 1.0;
    const Eigen::Vector3d lo = depth_W.min() - v.origin_W, hi = depth_W.max() - v.origin_W;
    if (top) {
      v.forward_W = Eigen::Vector3d::UnitZ();
      v.eye_W = v.origin_W + Eigen::Vector3d(0, 0, lo.z() - pad);
      v.view = look_at(v.eye_W - v.origin_W, v.forward_W, Eigen::Vector3d::UnitX());
    } else {
      v.forward_W = -Eigen::Vector3d::UnitY();
      v.eye_W = v.origin_W + Eigen::Vector3d(0, hi.y() + pad, 0);
      v.view = look_at(v.eye_W - v.origin_W, v.forward_W, up_W);
    }
    const double far = (top ? hi.z() - lo.z() : hi.y() - lo.y()) + 2 * pad;
    v.proj = ortho(w_m / 2, h_m / 2, 0.0, far);
    v.orthographic = true;
    v.metres_per_px = w_m / cam.width;
    v.extent_m = std::max(w_m, h_m);
    v.seabed_centre_W = v.origin_W.head<2>();
    v.seabed_half_m.setConstant(std::max(w_m, h_m));
    // Side view: the slab's near face stands just in front of the content, so the ground below
    // the seabed line shows as a filled band.
    if (!top) v.seabed_half_m.y() = 0.5 * (hi.y() - lo.y()) + 0.5 * pad;
    const auto seen = depth_range(corners(depth_W), v.eye_W, v.forward_W);
    set_fog(v, scene, depth_range(corners(all_W), v.eye_W, v.forward_W).first,
            seen.second - seen.first);
    return v;
  }

  // ---- perspective: iso (fitted) or chase (at the vehicle) ----
  const double fovy = cam.fov_y_deg * kPi / 180;
  const double r = 0.5 * box_W.diagonal().norm() + 1e-3;
  double d_eye;  // [m] eye to the look-at point
  if (cam.kind == CameraDef::Kind::kIso) {
    v.forward_W =
        Eigen::Vector3d(std::cos(kIsoElevation) * std::cos(kIsoAzimuth),
                        std::cos(kIsoElevation) * std::sin(kIsoAzimuth), std::sin(kIsoElevation));
    // Smallest distance at which every corner of the box lies inside the margin-shrunk frame,
    // then move the look-at point sideways so the projected box is centred; a few rounds.
    const auto pts = corners(box_W);
    const double lim = 1.0 / (1.0 + 2 * cam.margin), c = 1.0 / std::tan(fovy / 2);
    Eigen::Vector3d target = Eigen::Vector3d::Zero();  // local
    auto ndc_box = [&](double d, Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
      const Eigen::Matrix4d V = look_at(target - d * v.forward_W, v.forward_W, up_W);
      lo.setConstant(1e300);
      hi.setConstant(-1e300);
      for (const auto& p : pts) {
        const Eigen::Vector3d q = (V * (p - v.origin_W).homogeneous()).head<3>();
        if (-q.z() < 1e-3 * d) return false;
        const Eigen::Vector2d n(c / aspect * q.x() / -q.z(), c * q.y() / -q.z());
        lo = lo.cwiseMin(n);
        hi = hi.cwiseMax(n);
      }
      return true;
    };
    auto fits = [&](double d) {
      Eigen::Vector2d lo, hi;
      return ndc_box(d, lo, hi) && lo.minCoeff() >= -lim && hi.maxCoeff() <= lim;
    };
    const double half_min = std::min(fovy, 2 * std::atan(aspect * std::tan(fovy / 2))) / 2;
    d_eye = 2 * r / std::sin(half_min);
    for (int round = 0; round < 4; ++round) {
      double d_lo = 0, d_hi = 2 * r / std::sin(half_min) + r;
      while (!fits(d_hi)) d_hi *= 2;
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (d_lo + d_hi);
        (fits(mid) ? d_hi : d_lo) = mid;
      }
      d_eye = d_hi;
      if (round == 3) break;  // the last distance was fitted for the last target
      Eigen::Vector2d lo, hi;
      ndc_box(d_eye, lo, hi);
      const Eigen::Vector2d mid = 0.5 * (lo + hi);
      const Eigen::Matrix4d V = look_at(target - d_eye * v.forward_W, v.forward_W, up_W);
      target += V.block<1, 3>(0, 0).transpose() * (mid.x() * d_eye * aspect / c) +
                V.block<1, 3>(1, 0).transpose() * (mid.y() * d_eye / c);
    }
    v.origin_W += target;
    v.eye_W = v.origin_W - d_eye * v.forward_W;
    v.seabed_centre_W = v.origin_W.head<2>();
  } else {
    const Eigen::Vector3d p_W = cam.p_WB;
    Eigen::Vector3d h = cam.R_WB.col(0);
    h.z() = 0;
    h = h.norm() > 1e-9 ? h.normalized() : Eigen::Vector3d::UnitX();
    v.origin_W = p_W;
    v.eye_W = p_W - cam.chase_distance_m * h + cam.chase_height_m * up_W;
    const Eigen::Vector3d target_W = p_W + cam.chase_look_ahead_m * h;
    v.forward_W = (target_W - v.eye_W).normalized();
    d_eye = (target_W - v.eye_W).norm();
    v.seabed_centre_W = p_W.head<2>();
  }
  v.view = look_at(v.eye_W - v.origin_W, v.forward_W, up_W);
  v.seabed_half_m.setConstant(3 * r + 2 * d_eye);
  std::vector<Eigen::Vector3d> pts;
  for (const auto& p : corners(depth_W)) pts.push_back(p);
  if (scene.seabed)
    for (int i = 0; i < 4; ++i)
      pts.emplace_back(v.seabed_centre_W.x() + ((i & 1) ? 1 : -1) * v.seabed_half_m.x(),
                       v.seabed_centre_W.y() + ((i & 2) ? 1 : -1) * v.seabed_half_m.y(),
                       scene.seabed->depth_m);
  const auto [d_min, d_max] = depth_range(pts, v.eye_W, v.forward_W);
  const double far = std::max(d_max, d_eye) * 1.05 + 1.0;
  const double near = std::max({1e-3 * far, 0.02, 0.5 * std::max(d_min, 0.0)});
  v.proj = perspective(fovy, aspect, std::min(near, 0.5 * d_eye), far);
  v.orthographic = false;
  v.extent_m = 2 * r;
  const auto box_depth = depth_range(corners(box_W), v.eye_W, v.forward_W);
  set_fog(v, scene, std::max(box_depth.first, 0.0), v.extent_m);
  return v;
}

Eigen::Vector2d to_pixel(const ViewSetup& v, const Eigen::Vector3d& p_W) {
  const Eigen::Vector4d clip = v.proj * v.view * (p_W - v.origin_W).homogeneous();
  if (!v.orthographic && clip.w() <= 0)
    return Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  const double x = clip.x() / clip.w(), y = clip.y() / clip.w();
  return {(x + 1) / 2 * v.width, (1 - y) / 2 * v.height};
}

}  // namespace docksim::render_detail
