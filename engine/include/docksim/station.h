// docksim — the docking station: where it is, its mesh, and the docking geometry.
//
// Station frame S: origin at the station's reference point, x along the docking direction
// (a docked vehicle points +x_S, entering from -x_S), y starboard, z down — like a vehicle
// body frame. All docking geometry below is expressed in S and is scenario data:
//   goal:     nose position the rewards lead to (default the origin)
//   region:   in front of the opening, with d = goal_x - x the distance in front of the goal:
//               0 <= d <= length,  |y - goal_y| <= d tan(half_angle_y),
//               and in 6 DOF also  |z - goal_z| <= d tan(half_angle_z)
//             (the paper's "docking triangle" / "docking pyramid"; apex at the goal; shapes the
//             reward, not the success test)
//   capture:  the capture volume, free space inside the station where a docked nose is (for a
//             funnel: its bore), a cylinder along x_S or a box, in S coordinates (not relative
//             to the goal)
//   success:  the success test, one of
//     capture    the nose inside the capture volume (planar: its x range and |y - axis_y| <=
//                radius; 6 DOF: inside the y-z disc too), |yaw| <= yaw_tol (and |pitch| <=
//                pitch_tol in 6 DOF) — the physical test, for a station with walls
//     paper_box  the paper's open-water box: nose inside the region with x_min <= x - goal_x
//                <= x_max, |y - goal_y| <= y_tol, |yaw| <= yaw_tol, and in 6 DOF |z - goal_z|
//                <= z_tol, |pitch| <= pitch_tol — for a station without collisions
//   held for hold_steps consecutive control steps, and with max_arrival_speed set, the nose
//   entered that pose (the first step of the run of steps) no faster than it ("soft docking").
// The pose part is in_success_pose(); hold and arrival speed are counted by the task
// (success_tracker.h).
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "docksim/mesh.h"
#include "docksim/types.h"

namespace docksim {

struct DockingRegionDef {
  double length = 3.5;        // [m] depth of the region in front of the goal
  double half_angle_y = 0.4;  // [rad] horizontal half-angle
  double half_angle_z = 0.3;  // [rad] vertical half-angle (6 DOF)
};

// Free space inside the station that a docked nose occupies (station frame S).
struct CaptureVolumeDef {
  enum class Shape { kNone, kCylinder, kBox };
  Shape shape = Shape::kNone;
  // kCylinder: axis parallel to x_S through (y, z) = axis_yz, x_min <= x <= x_max, radius.
  double x_min = 0.0, x_max = 0.0;         // [m] S
  double radius = 0.0;                     // [m] > 0
  Eigen::Vector2d axis_yz = Eigen::Vector2d::Zero();  // [m] S
  // kBox: min_S <= p <= max_S, axis-aligned in S.
  Vec3 min_S = Vec3::Zero(), max_S = Vec3::Zero();  // [m]

  bool defined() const { return shape != Shape::kNone; }
  // Membership of a point of S, boundary inside. Planar: z is ignored (the disc becomes
  // |y - axis_y| <= radius, the box its x-y rectangle).
  bool contains(const Vec3& p_S, Mode mode) const;
  // Axis-aligned bounds in S (empty if not defined).
  Eigen::AlignedBox3d bounds() const;
  // x range along the docking axis: [x_min, x_max] (box: [min_S.x, max_S.x]).
  double front_x() const { return shape == Shape::kBox ? min_S.x() : x_min; }
  double back_x() const { return shape == Shape::kBox ? max_S.x() : x_max; }
};
const char* to_string(CaptureVolumeDef::Shape s);

enum class SuccessType { kCapture, kPaperBox };
const char* to_string(SuccessType t);

struct SuccessDef {
  SuccessType type = SuccessType::kPaperBox;
  // paper_box only, relative to the goal:
  double x_min = -1.0;        // [m] nose x relative to the goal, lower bound
  double x_max = 0.0;         // [m] upper bound
  double y_tolerance = 1.0;   // [m]
  double z_tolerance = 0.5;   // [m] (6 DOF)
  // both:
  double yaw_tolerance = 0.3;   // [rad] |yaw| relative to S
  double pitch_tolerance = 0.3; // [rad] (6 DOF)
  int hold_steps = 1;           // consecutive control steps in the pose (>= 1)
  double max_arrival_speed = INFINITY;  // [m/s] nose speed when it entered the pose (inf: off)
};

struct DockingDef {
  Vec3 goal_S = Vec3::Zero();  // nose goal in the station frame [m]
  DockingRegionDef region;
  CaptureVolumeDef capture;
  SuccessDef success;
};

struct StationDef {
  Vec3 position_W = Vec3::Zero();     // station frame origin in the world (NED) [m]
  double roll = 0.0, pitch = 0.0, yaw = 0.0;  // station frame orientation (ZYX) [rad]
  std::optional<MeshDef> mesh;        // collision/visual mesh (MeshDef pose is in S; see below)
  bool collisions = true;             // the mesh is a static collision body
  DockingDef docking;
};

// The station frame.
struct StationFrame {
  Vec3 p_WS = Vec3::Zero();
  Mat3 R_WS = Mat3::Identity();
  Vec3 to_station(const Vec3& p_W) const { return R_WS.transpose() * (p_W - p_WS); }
  Vec3 to_world(const Vec3& p_S) const { return p_WS + R_WS * p_S; }
};
StationFrame station_frame(const StationDef& s);

// The mesh's MeshDef with its pose composed into the world frame (MeshDef in a StationDef
// gives the mesh pose relative to S).
MeshDef mesh_in_world(const StationDef& s);

// Region membership of a point in S (boundaries count as inside).
bool in_docking_region(const DockingDef& d, const Vec3& p_S, Mode mode);

// The pose part of the success test (see the top): nose position in S, the vehicle's yaw and
// pitch relative to S. Hold time and arrival speed are not part of it.
bool in_success_pose(const DockingDef& d, const Vec3& nose_S, double yaw_S, double pitch_S, Mode mode);

// One line that says what counts as docked ("nose in the capture volume: cylinder r 0.16 m ...").
std::string describe_success_test(const DockingDef& d, Mode mode);

// The paper box clipped to the docking region, as cross-sections at distances d in front of the
// goal (ascending): half widths piecewise linear in d, kinks where the region's width reaches a
// tolerance, so the sections' corners are the vertices of the (convex) clipped box. Empty when
// the box and the region do not overlap. For drawing it and checking it against the capture
// volume.
struct PaperBoxSection {
  double d = 0.0;        // [m] distance in front of the goal (x = goal_x - d)
  double half_y = 0.0;   // [m]
  double half_z = 0.0;   // [m] (0 in planar mode)
};
std::vector<PaperBoxSection> paper_box_sections(const DockingDef& d, Mode mode);

}  // namespace docksim
