#include "docksim/station.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "docksim/kinematics.h"

namespace docksim {

const char* to_string(CaptureVolumeDef::Shape s) {
  switch (s) {
    case CaptureVolumeDef::Shape::kNone: return "none";
    case CaptureVolumeDef::Shape::kCylinder: return "cylinder";
    case CaptureVolumeDef::Shape::kBox: return "box";
  }
  return "?";
}

const char* to_string(SuccessType t) {
  switch (t) {
    case SuccessType::kCapture: return "capture";
    case SuccessType::kPaperBox: return "paper_box";
  }
  return "?";
}

bool CaptureVolumeDef::contains(const Vec3& p, Mode mode) const {
  const bool six = mode == Mode::kSixDof;
  switch (shape) {
    case Shape::kNone: return false;
    case Shape::kCylinder: {
      if (p.x() < x_min || p.x() > x_max) return false;
      const double dy = p.y() - axis_yz.x(), dz = six ? p.z() - axis_yz.y() : 0.0;
      return dy * dy + dz * dz <= radius * radius;
    }
    case Shape::kBox:
      return p.x() >= min_S.x() && p.x() <= max_S.x() && p.y() >= min_S.y() && p.y() <= max_S.y() &&
             (!six || (p.z() >= min_S.z() && p.z() <= max_S.z()));
  }
  return false;
}

Eigen::AlignedBox3d CaptureVolumeDef::bounds() const {
  switch (shape) {
    case Shape::kNone: return {};
    case Shape::kCylinder:
      return {Vec3(x_min, axis_yz.x() - radius, axis_yz.y() - radius),
              Vec3(x_max, axis_yz.x() + radius, axis_yz.y() + radius)};
    case Shape::kBox: return {min_S, max_S};
  }
  return {};
}

StationFrame station_frame(const StationDef& s) {
  StationFrame f;
  f.p_WS = s.position_W;
  f.R_WS = quat_from_euler(s.roll, s.pitch, s.yaw).toRotationMatrix();
  return f;
}

MeshDef mesh_in_world(const StationDef& s) {
  MeshDef m = *s.mesh;
  const StationFrame f = station_frame(s);
  const Quat q_WM = Quat(f.R_WS) * quat_from_euler(m.roll, m.pitch, m.yaw);
  const Vec3 e = euler_from_quat(q_WM);
  m.position_W = f.to_world(m.position_W);
  m.roll = e(0);
  m.pitch = e(1);
  m.yaw = e(2);
  return m;
}

bool in_docking_region(const DockingDef& d, const Vec3& p_S, Mode mode) {
  const Vec3 r = p_S - d.goal_S;
  const double depth = -r.x();  // distance in front of the goal
  if (depth < 0.0 || depth > d.region.length) return false;
  if (std::fabs(r.y()) > depth * std::tan(d.region.half_angle_y)) return false;
  if (mode == Mode::kSixDof && std::fabs(r.z()) > depth * std::tan(d.region.half_angle_z)) return false;
  return true;
}

bool in_success_pose(const DockingDef& d, const Vec3& nose_S, double yaw_S, double pitch_S, Mode mode) {
  const SuccessDef& s = d.success;
  const bool six = mode == Mode::kSixDof;
  if (std::fabs(wrap_angle(yaw_S)) > s.yaw_tolerance) return false;
  if (six && std::fabs(pitch_S) > s.pitch_tolerance) return false;
  if (s.type == SuccessType::kCapture) return d.capture.contains(nose_S, mode);
  const Vec3 r = nose_S - d.goal_S;
  if (!in_docking_region(d, nose_S, mode)) return false;
  if (r.x() < s.x_min || r.x() > s.x_max) return false;
  if (std::fabs(r.y()) > s.y_tolerance) return false;
  if (six && std::fabs(r.z()) > s.z_tolerance) return false;
  return true;
}

std::string describe_success_test(const DockingDef& d, Mode mode) {
  const SuccessDef& s = d.success;
  const bool six = mode == Mode::kSixDof;
  std::string where;
  if (s.type == SuccessType::kCapture) {
    const CaptureVolumeDef& c = d.capture;
    if (c.shape == CaptureVolumeDef::Shape::kCylinder)
      where = fmt::format("capture: nose in the cylinder x [{:g}, {:g}] m, radius {:g} m about (y, z) = ({:g}, {:g}){}",
                          c.x_min, c.x_max, c.radius, c.axis_yz.x(), c.axis_yz.y(), six ? "" : " (planar: |y| only)");
    else
      where = fmt::format("capture: nose in the box x [{:g}, {:g}], y [{:g}, {:g}]{} m", c.min_S.x(), c.max_S.x(),
                          c.min_S.y(), c.max_S.y(), six ? fmt::format(", z [{:g}, {:g}]", c.min_S.z(), c.max_S.z()) : "");
  } else {
    where = fmt::format("paper_box: nose in the region with x - goal in [{:g}, {:g}], |y| <= {:g}{} m", s.x_min, s.x_max,
                        s.y_tolerance, six ? fmt::format(", |z| <= {:g}", s.z_tolerance) : "");
  }
  std::string out = where + fmt::format(", |yaw| <= {:g} rad", s.yaw_tolerance);
  if (six) out += fmt::format(", |pitch| <= {:g} rad", s.pitch_tolerance);
  out += fmt::format(", held {} step{}", s.hold_steps, s.hold_steps == 1 ? "" : "s");
  if (std::isfinite(s.max_arrival_speed)) out += fmt::format(", arriving at <= {:g} m/s", s.max_arrival_speed);
  return out;
}

std::vector<PaperBoxSection> paper_box_sections(const DockingDef& dock, Mode mode) {
  const bool planar = mode == Mode::kPlanar;
  const SuccessDef& s = dock.success;
  const double len = dock.region.length, ty = std::tan(dock.region.half_angle_y),
               tz = std::tan(dock.region.half_angle_z);
  const double d0 = std::max(0.0, -s.x_max), d1 = std::min(len, -s.x_min);
  if (!(d1 >= d0)) return {};
  std::vector<double> ds = {d0, d1};
  if (ty > 0 && s.y_tolerance / ty > d0 && s.y_tolerance / ty < d1) ds.push_back(s.y_tolerance / ty);
  if (!planar && tz > 0 && s.z_tolerance / tz > d0 && s.z_tolerance / tz < d1) ds.push_back(s.z_tolerance / tz);
  std::sort(ds.begin(), ds.end());
  ds.erase(std::unique(ds.begin(), ds.end()), ds.end());
  std::vector<PaperBoxSection> out;
  for (double d : ds)
    out.push_back({d, std::min(d * ty, s.y_tolerance), planar ? 0.0 : std::min(d * tz, s.z_tolerance)});
  return out;
}

}  // namespace docksim
