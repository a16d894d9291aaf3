#include "docksim/agents/baseline/los_pid.h"

#include <algorithm>
#include <cmath>

#include <Eigen/SVD>

#include "docksim/kinematics.h"

namespace docksim::agents {

BaselineController::BaselineController(const DockingEnv& env, BaselineConfig config)
    : cfg_(config), mode_(env.model().sim.mode), dt_(env.model().sim.control_step), hydro_(&env.model().hydro),
      observer_(env) {
  rows_ = mode_ == Mode::kSixDof ? std::vector<int>{0, 1, 2, 4, 5} : std::vector<int>{0, 1, 5};
  const auto& act = env.actuated();
  Eigen::MatrixXd A(static_cast<Eigen::Index>(rows_.size()), static_cast<Eigen::Index>(act.size()));
  for (std::size_t j = 0; j < act.size(); ++j) {
    for (std::size_t i = 0; i < rows_.size(); ++i)
      A(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          env.model().allocation(rows_[i], static_cast<Eigen::Index>(act[j]));
    thrusters_.push_back(env.model().vehicle.thrusters[act[j]]);
    peak_thrust_.push_back(peak_thrust(thrusters_.back()));
  }
  pinv_ = A.completeOrthogonalDecomposition().pseudoInverse();
}

void BaselineController::reset() {
  phase_ = Phase::kToEntry;
  i_surge_ = i_sway_ = i_yaw_ = 0.0;
  observer_.reset();
}

std::vector<double> BaselineController::act(std::span<const float> obs) {
  const bool six = mode_ == Mode::kSixDof;
  // Observation layout (env.h).
  const double x = obs[0], y = obs[1], z = six ? obs[2] : 0.0;
  const double theta = six ? obs[4] : 0.0, psi = six ? obs[5] : obs[2];
  const double u = six ? obs[6] : obs[3], v = six ? obs[7] : obs[4], w = six ? obs[8] : 0.0;
  const double q = six ? obs[10] : 0.0, r = six ? obs[11] : obs[5];
  const double phi = six ? obs[3] : 0.0;
  observer_.update(obs);

  // --- Guidance: phase, target heading and speed.
  if (phase_ == Phase::kToEntry && x > cfg_.front_x && std::fabs(y) > cfg_.axis_capture_y) {
    phase_ = Phase::kDetour;  // behind or beside the station: go around it first
    side_ = y >= 0 ? 1.0 : -1.0;
  }
  if (phase_ == Phase::kToEntry && x < cfg_.front_x - 0.5 && std::fabs(y) < cfg_.axis_capture_y &&
      std::fabs(wrap_angle(psi)) < 0.8)
    phase_ = Phase::kAxis;  // already on the axis and facing the station
  double psi_d = 0.0, u_d = cfg_.cruise_speed;
  bool crab = false;  // null the lateral offset with sway force
  if (phase_ == Phase::kDetour) {
    const double tx = -cfg_.detour_distance, ty = side_ * cfg_.detour_y;
    psi_d = std::atan2(ty - y, tx - x);
    if (std::hypot(tx - x, ty - y) < cfg_.waypoint_radius || x < tx) phase_ = Phase::kToEntry;
  } else if (phase_ == Phase::kToEntry) {
    // Bearing to the entry point on the axis; slow down near it so the turn onto the axis is tight.
    const double ex = -cfg_.entry_distance;
    const double d = std::hypot(ex - x, y);
    psi_d = std::atan2(-y, ex - x);
    u_d = cfg_.final_speed + (cfg_.cruise_speed - cfg_.final_speed) * std::clamp((d - 1.0) / 3.0, 0.0, 1.0);
    if (d < cfg_.waypoint_radius || (std::fabs(y) < 0.5 * cfg_.axis_capture_y && x < ex + 1.0)) phase_ = Phase::kAxis;
  } else {
    // Line of sight along the docking axis (y = 0, heading +x), crabbing onto it when aligned.
    psi_d = -std::atan(y / cfg_.lookahead);
    const double dist = std::hypot(x, y);
    const double ramp = std::clamp((dist - 1.0) / cfg_.slow_down_distance, 0.0, 1.0);
    u_d = cfg_.final_speed + (cfg_.cruise_speed - cfg_.final_speed) * ramp;
    crab = std::fabs(wrap_angle(psi)) < 0.6;
    // Off the axis right in front of the mouth: hold position and crab onto the axis; already
    // beside the cone (the nose past the mouth's plane), back out first.
    if (x > cfg_.front_x && std::fabs(y) > cfg_.mouth_half_width) u_d = x > cfg_.mouth_x ? -cfg_.back_off_speed : 0.0;
  }
  // --- Control: wrench [X, Y, (Z,) (M,) N].
  const double e_psi = wrap_angle(psi_d - psi);
  // Slow down while turning hard so the turn stays tight.
  const double u_cmd = u_d * std::clamp(1.0 - std::fabs(e_psi) / 1.0, 0.3, 1.0);
  const double e_u = u_cmd - u;
  i_surge_ = std::clamp(i_surge_ + e_u * dt_, -2.0, 2.0);
  // Feed-forward: the hydrodynamic wrench at the commanded surge speed with no sideways drift,
  // in the estimated current (level attitude: restoring is left to the depth/pitch loops).
  HydroInputs hold;
  hold.nu(0) = u_cmd;
  hold.nu_c = observer_.current_body(phi, theta, psi);
  const Vec6 ff = -hydro_wrench(*hydro_, hold);
  const double X = cfg_.kp_surge * e_u + cfg_.ki_surge * i_surge_ + ff(0);
  if (phase_ == Phase::kAxis) {
    const double lim = cfg_.max_yaw_integral / cfg_.ki_yaw;
    i_yaw_ = std::clamp(i_yaw_ + e_psi * dt_, -lim, lim);
  }
  const double N = cfg_.kp_yaw * e_psi - cfg_.kd_yaw * r + cfg_.ki_yaw * i_yaw_ + ff(5);
  double Y = ff(1);
  if (crab) {
    // Lateral velocity in the station frame from body velocities (small heading error).
    const double vy_S = u * std::sin(psi) + v * std::cos(psi);
    const double lim = cfg_.max_sway_integral / cfg_.ki_sway;
    i_sway_ = std::clamp(i_sway_ + y * dt_, -lim, lim);
    Y -= (cfg_.kp_sway * y + cfg_.kd_sway * vy_S + cfg_.ki_sway * i_sway_) * std::cos(psi);
  }
  Eigen::VectorXd wrench(static_cast<Eigen::Index>(rows_.size()));
  if (six) {
    const double Z = -(cfg_.kp_depth * z + cfg_.kd_depth * w) + ff(2);
    const double M = -(cfg_.kp_pitch * theta + cfg_.kd_pitch * q) + ff(4);
    wrench << X, 0.0, Z, M, N;
  } else {
    wrench << X, 0.0, N;
  }
  // Allocation, the sway force last: the largest share a in [0, 1] of it that saturates no
  // thruster on top of the rest of the wrench.
  Eigen::VectorXd sway = Eigen::VectorXd::Zero(wrench.size());
  sway(1) = Y;
  const Eigen::VectorXd T0 = pinv_ * wrench, T1 = pinv_ * sway;
  double a = 1.0;
  for (Eigen::Index i = 0; i < T0.size(); ++i) {
    const double lim = peak_thrust_[static_cast<std::size_t>(i)];
    if (std::fabs(T0(i) + a * T1(i)) <= lim) continue;
    if (std::fabs(T0(i)) >= lim || T1(i) == 0.0) {
      a = 0.0;
    } else {
      a = std::min(a, ((T1(i) > 0 ? lim : -lim) - T0(i)) / T1(i));
    }
  }
  const Eigen::VectorXd T = T0 + std::clamp(a, 0.0, 1.0) * T1;
  std::vector<double> cmd(static_cast<std::size_t>(T.size()));
  for (std::size_t i = 0; i < cmd.size(); ++i) cmd[i] = command_for_thrust(thrusters_[i], T(static_cast<Eigen::Index>(i)));
  return cmd;
}

}  // namespace docksim::agents
