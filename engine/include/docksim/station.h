// docksim — the docking station: where it is, its mesh, and the docking geometry.
//
// Station frame S: origin at the station's reference point, x along the docking direction
// (a docked vehicle points +x_S, entering from -x_S), y starboard, z down — like a vehicle
// body frame. All docking geometry below is expressed in S and is scenario data:
//   goal:    nose position when docked (default the origin)
//   region:  in front of the opening, with d = goal_x - x the distance in front of the goal:
//              0 <= d <= length,  |y - goal_y| <= d tan(half_angle_y),
//              and in 6 DOF also  |z - goal_z| <= d tan(half_angle_z)
//            (the paper's "docking triangle" / "docking pyramid"; apex at the goal)
//   success: nose inside the region with x_min <= x - goal_x <= x_max, |y - goal_y| <= y_tol,
//            |yaw - yaw_goal| <= yaw_tol, and in 6 DOF |z - goal_z| <= z_tol, |pitch| <= pitch_tol
#pragma once

#include <optional>

#include "docksim/mesh.h"
#include "docksim/types.h"

namespace docksim {

struct DockingRegionDef {
  double length = 3.5;        // [m] depth of the region in front of the goal
  double half_angle_y = 0.4;  // [rad] horizontal half-angle
  double half_angle_z = 0.3;  // [rad] vertical half-angle (6 DOF)
};

struct SuccessDef {
  double x_min = -1.0;        // [m] nose x relative to the goal, lower bound
  double x_max = 0.0;         // [m] upper bound
  double y_tolerance = 1.0;   // [m]
  double z_tolerance = 0.5;   // [m] (6 DOF)
  double yaw_tolerance = 0.3;   // [rad]
  double pitch_tolerance = 0.3; // [rad] (6 DOF)
};

struct DockingDef {
  Vec3 goal_S = Vec3::Zero();  // nose goal in the station frame [m]
  DockingRegionDef region;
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

// Success test of the nose position (in S) and the vehicle's yaw and pitch relative to S.
bool docking_success(const DockingDef& d, const Vec3& nose_S, double yaw_S, double pitch_S, Mode mode);

}  // namespace docksim
