// docksim — classical docking baseline: line-of-sight guidance + PID, from observations only.
//
// Guidance (station frame, nose relative to the goal; the vehicle never sees the world):
//   1. detour: a start behind or beside the station (x > front_x, off the axis) first steers
//      to a point in front of the station on its own side, (-detour_distance, +-detour_y);
//   2. entry: bearing to the entry point (-entry_distance, 0) on the docking axis, slowing near
//      it so that the turn onto the axis is tight;
//   3. axis: line of sight along the axis, psi_d = -atan(y / lookahead), slowing from
//      cruise_speed to final_speed near the goal; when roughly aligned, sway force nulls the
//      lateral offset (PID on y) and the funnel guides the last centimetres. Right in front of
//      the mouth but off the axis, surge waits for the crab.
// Control: PID on surge speed -> X, on heading -> N, on lateral offset -> Y; in 6 DOF also on
// depth -> Z and on pitch -> M; on top, the feed-forward of the hydrodynamic wrench that holds
// the commanded surge speed with no sideways drift in the estimated current (damping on the
// water-relative velocity, the added-mass Munk moment; current_observer.h estimates the current
// from the vehicle's own motion, no oracle). The wrench is allocated to the actuated thrusters
// with the pseudo-inverse of their allocation matrix, the sway force last: when a thruster
// would saturate, the sway part is scaled down so that heading (and depth, pitch, surge) keep
// their authority. Thrusts become commands through T = k n|n|.
// Every gain is in BaselineConfig with its default.
#pragma once

#include <span>
#include <vector>

#include "docksim/agents/baseline/current_observer.h"
#include "docksim/agents/controller.h"
#include "docksim/env.h"
#include "docksim/thrusters.h"

namespace docksim::agents {

struct BaselineConfig {
  double front_x = -3.0;           // [m] nose x (relative to the goal) in front of which the
                                   //     station is clear; behind it, starts go around
  double axis_capture_y = 0.6;     // [m] starts behind with |y| above this take the detour
  double detour_distance = 7.0;    // [m] the detour point is (-detour_distance, +-detour_y)
  double detour_y = 3.5;           // [m]
  double waypoint_radius = 1.5;    // [m] a waypoint counts as reached within this
  double entry_distance = 6.0;     // [m] the entry point on the axis is (-entry_distance, 0)
  double lookahead = 3.0;          // [m] line-of-sight lookahead along the docking axis
  double mouth_half_width = 0.35;  // [m] closer than front_x, hold surge until |y| is below this
  double mouth_x = -2.7;           // [m] nose x of the mouth's plane (with a margin); an off-axis
                                   //     nose past it is beside the cone and backs out
  double back_off_speed = 0.3;     // [m/s]
  double cruise_speed = 1.1;       // [m/s]
  double final_speed = 0.45;       // [m/s] speed at the goal
  double slow_down_distance = 4.0; // [m] speed ramps from cruise to final over this distance
  double kp_surge = 120.0, ki_surge = 10.0;   // X [N] per m/s, per m
  double kp_yaw = 150.0, kd_yaw = 300.0, ki_yaw = 40.0;   // N [N m] per rad, per rad/s, per rad s
  double max_yaw_integral = 70.0;             // [N m] authority of the heading integral
  double kp_sway = 90.0, kd_sway = 150.0, ki_sway = 25.0;  // Y [N] per m, per m/s, per m s
  double max_sway_integral = 100.0;           // [N] authority of the cross-track integral
  double kp_depth = 80.0, kd_depth = 120.0;   // Z [N] per m, per m/s (6 DOF)
  double kp_pitch = 400.0, kd_pitch = 300.0;  // M [N m] per rad, per rad/s (6 DOF)
};

class BaselineController final : public Controller {
 public:
  BaselineController(const DockingEnv& env, BaselineConfig config = {});
  std::string name() const override { return "baseline"; }
  void reset() override;
  // Commands for the actuated thrusters from one observation (DockingEnv layout).
  std::vector<double> act(std::span<const float> obs) override;

 private:
  enum class Phase { kDetour, kToEntry, kAxis };
  BaselineConfig cfg_;
  Mode mode_;
  double dt_;
  Eigen::MatrixXd pinv_;               // actuated thrust -> wrench rows, pseudo-inverse
  std::vector<int> rows_;              // wrench rows used: X Y N (+ Z M in 6 DOF)
  std::vector<ThrusterDef> thrusters_;  // the actuated ones, in action order
  std::vector<double> peak_thrust_;     // their peak_thrust (thrusters.h) [N]
  const HydroModel* hydro_;
  CurrentObserver observer_;
  Phase phase_ = Phase::kToEntry;
  double side_ = 1.0;
  double i_surge_ = 0.0, i_sway_ = 0.0, i_yaw_ = 0.0;
};

}  // namespace docksim::agents
