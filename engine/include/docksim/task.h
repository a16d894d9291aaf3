// docksim — task definition: workspace, spawn distribution, termination and reward choice.
// Positions are in the station frame S (station.h); the workspace is checked on the nose.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "docksim/types.h"

namespace docksim {

enum class SpawnType {
  kBand,         // |x| and |y| each uniform in [band_min, band_max], random signs (4 quadrants)
  kUniformRing,  // radius uniform in [ring_min, ring_max] (area-uniform), bearing uniform
  kFixed,        // position and yaw as given
};

struct SpawnDef {
  SpawnType type = SpawnType::kBand;
  double band_min = 7.0, band_max = 8.6;   // [m] kBand
  double ring_min = 6.0, ring_max = 8.0;   // [m] kUniformRing
  Vec3 position_S = Vec3(-8.0, 0.0, 0.0);  // [m] kFixed: body origin
  double yaw = 0.0;                        // [rad] kFixed: heading in S
  double yaw_noise = 0.2;                  // [rad] std of N(0, .) added to "pointing at the goal"
  double depth_min = 0.0, depth_max = 0.0; // [m] z offset in S, uniform (6 DOF; 0 in planar)
};

enum class RewardType { kContinuous, kAnderlini, kDistance };

// Reward weights (task issue; defaults = the paper's final code, facts.md).
// Potential-based shaping added to any reward (Ng, Harada & Russell 1999): F = gamma Phi(s') - Phi(s),
// Phi(s') = 0 when s' ends the episode (docked, left the workspace, collision); at the time limit
// Phi(s') is kept (the agent bootstraps there). Over any episode that ends in a terminal state
// the discounted shaping sums to -Phi(s_0), whatever the policy: the optimal policy of the
// discounted task is unchanged when gamma is the agent's discount factor.
//   docking_axis: Phi = -weight * alpha, alpha in [0, pi] the angle at the goal between the docking
//   axis out of the mouth (-x_S) and the nose (atan2(rho, -x), rho = |y| in 2D, |(y, z)| in 6 DOF):
//   0 on the axis in front of the station, pi/2 level with the goal (beside the tube), pi behind it.
enum class ShapingType { kNone, kDockingAxis };

struct ShapingDef {
  ShapingType type = ShapingType::kNone;
  double weight = 0.0;  // per radian
  double gamma = 0.99;  // must equal the agent's discount factor for the invariance
};

struct RewardDef {
  RewardType type = RewardType::kContinuous;
  ShapingDef shaping;
  double w_distance_outside = 30.0;   // w_d outside the region
  double w_distance_inside = 5.0;     // w_d inside the region
  std::vector<double> w_thrust = {2.0, 5.0, 5.0};  // per action, on |n_i| (normalised rpm)
  double w_y = 1.2, w_yaw = 1.3;      // R_align inside the region
  double w_z = 1.2, w_pitch = 1.3;    // R_align, 6 DOF only
  double goal = 15000.0;              // added on the success step
  double violation = -25000.0;        // replaces the step reward when the workspace is left
  double w_distance = 1.0;            // kDistance: -w_distance * d
};

struct TaskDef {
  int max_steps = 150;                       // episode length limit (truncation)
  std::vector<std::string> actuated;         // thruster names in action order (empty: all)
  Vec3 workspace_min_S = Vec3(-9, -9, -INFINITY); // [m] nose must stay inside (z ignored in planar;
  Vec3 workspace_max_S = Vec3(9, 9, INFINITY);    //     6 DOF needs finite z bounds)
  SpawnDef spawn;
  bool terminate_on_collision = false;       // end the episode at the first contact
  bool observe_sonar = false;                // append every sensor's normalised ranges to the
                                             // observation (env.h); needs sensors
  RewardDef reward;
};

}  // namespace docksim
