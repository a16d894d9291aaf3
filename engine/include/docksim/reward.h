// docksim — rewards of the docking task (weights from the scenario, task.h RewardDef).
//
// continuous (the paper's R_continuous, final-code weights; facts.md):
//   d = |nose - goal| (x, y; and z in 6 DOF)
//   R = -w_d d - sum_i w_thrust,i |n_i| + R_align,   w_d = w_distance_inside in the region,
//       w_distance_outside outside it (30 outside, 5 inside: the paper's Table I prints them the
//       other way round; its text and code say 5 inside)
//   R_align = -w_y |y| - w_yaw |psi - psi_goal| (- w_z |z| - w_pitch |theta| in 6 DOF) inside, 0 outside
//   success step: goal + R;  leaving the workspace: violation (replaces R)
// anderlini (as reconstructed from the paper authors' code; Anderlini et al. 2019 is not
//   reproduced in the paper), weights fixed:
//   r = -(0.4 x^2 + 1.2 y^2 + 1.2 z^2 + 0.2 theta^2 + 0.4 psi^2) - 0.5 |v| / max(x^2+y^2+z^2, 0.05)
//       - 0.05 sum T_i^2   (T_i thrust [N], |v| linear speed)
//   docked: r + 10000 + 10000/max(e_u^2, .01) + 1000/max(v^2, .01) + 1000/max(w^2, .01)
//           + 500/max(q^2, .01) + 500/max(r^2, .01),  e_u = u - 0.5;   out of the workspace: -20000
// distance (the paper's first experiment): R = -w_distance d; success adds goal, leaving the
//   workspace gives violation.
// shaping (task.h ShapingDef, any type): the term r_shaping = in.shaping, computed by the
//   environment with shaping_reward(); present in the terms only when shaping is on.
// n_i are the actuated thrusters' rotor speeds normalised by max_rpm, at the end of the step.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "docksim/task.h"
#include "docksim/types.h"

namespace docksim {

struct RewardInputs {
  Vec3 nose_rel_S = Vec3::Zero();  // nose minus goal, station frame [m]
  double yaw = 0.0, pitch = 0.0;   // relative to the station frame [rad] (yaw_goal = 0)
  Vec6 nu = Vec6::Zero();          // body velocity
  std::span<const double> n_norm;  // actuated rotor speeds / max_rpm
  std::span<const double> thrust;  // actuated thrusts [N]
  bool inside_region = false;
  bool success = false;
  bool left_workspace = false;
  Mode mode = Mode::kPlanar;
  double shaping = 0.0;            // the shaping term of this step (shaping_reward())
};

struct RewardTerm {
  std::string name;
  double value = 0.0;
};

// Names of the terms reward() returns for a reward type (the same list every step).
std::vector<std::string> reward_term_names(const RewardDef& def, Mode mode);

// The terms with their names and zero values, to pass to reward().
std::vector<RewardTerm> reward_terms(const RewardDef& def, Mode mode);

// The step reward; `terms` (from reward_terms(), same type and mode) receives each component,
// and their sum is the returned value. Does not allocate.
double reward(const RewardDef& def, const RewardInputs& in, std::vector<RewardTerm>& terms);

const char* to_string(RewardType t);
const char* to_string(ShapingType t);

// The shaping potential Phi of a nose position (relative to the goal, station frame); 0 without shaping.
double shaping_potential(const ShapingDef& def, const Vec3& nose_rel_S, Mode mode);

// F = gamma Phi(s') - Phi(s), with Phi(s') = 0 if s' is terminal.
double shaping_reward(const ShapingDef& def, double phi, double phi_next, bool terminal);

}  // namespace docksim
