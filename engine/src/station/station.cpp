#include "docksim/station.h"

#include <cmath>

#include "docksim/kinematics.h"

namespace docksim {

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

bool docking_success(const DockingDef& d, const Vec3& nose_S, double yaw_S, double pitch_S, Mode mode) {
  const Vec3 r = nose_S - d.goal_S;
  const SuccessDef& s = d.success;
  if (!in_docking_region(d, nose_S, mode)) return false;
  if (r.x() < s.x_min || r.x() > s.x_max) return false;
  if (std::fabs(r.y()) > s.y_tolerance) return false;
  if (std::fabs(wrap_angle(yaw_S)) > s.yaw_tolerance) return false;
  if (mode == Mode::kSixDof) {
    if (std::fabs(r.z()) > s.z_tolerance) return false;
    if (std::fabs(pitch_S) > s.pitch_tolerance) return false;
  }
  return true;
}

}  // namespace docksim
