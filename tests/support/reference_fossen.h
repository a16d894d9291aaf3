// docksim tests — an independent reference integrator of Fossen's 6-DOF equations of motion.
//
// Purpose: the proof obligation of DESIGN.md ("Added mass on top of Bullet"). The engine runs
// Fossen's model through Bullet with a leapfrog substep; this file integrates the same vehicle
// with classical fixed-step RK4 and a small step, written from the equations and NOT from the
// engine's code. It shares only the data struct docksim::VehicleDef (vehicle.h) with the engine:
// nothing from hydrodynamics.h, thrusters.h, kinematics.h, current.h, nor rigid_body_mass /
// thrust_allocation is called here.
//
// Equations (body origin o, SNAME body frame B, NED world frame W; Kirchhoff form):
//   state x = (p_W, q_WB, nu = [v; w], n_1..n_k)
//   p_W_dot  = R v                       R = R_WB(q_WB)
//   q_WB_dot = 1/2 q_WB (x) [0, w]       (quaternion product; re-normalised after every step)
//   M nu_dot = tau_thrust + tau_restoring - c(h_RB, nu) - c(h_A, nu_r) - D(nu_r) nu_r
//              + M_A nu_c_dot
//   with
//     M      = M_RB + M_A,  M_RB = [m I, -m S(r_g); m S(r_g), I_g - m S(r_g)^2]
//     nu_c   = [R^T v_c_W; 0] (constant, irrotational world current), nu_r = nu - nu_c
//     nu_c_dot = [-w x nu_c,lin; 0]     (body-frame rate of change of R^T v_c_W)
//     h_RB   = M_RB nu,  h_A = M_A nu_r   (momenta [p; L])
//     c([p; L], [v; w]) = [w x p; w x L + v x p]    (Kirchhoff's equations: C(nu) nu)
//     D(nu_r) = D_l + s(u_r) D_u + D_n,  s(u) = u (kSigned) or |u| (kAbsolute),
//               D_n(i, j) = D_q(i, j) |nu_r(j)|
//     f_g = R^T [0, 0, W], f_b = R^T [0, 0, -B],  W = m g, B = rho g V (B = W if neutral)
//     tau_restoring = [f_g + f_b; r_g x f_g + r_b x f_b]
//     tau_thrust = sum_i [d_i T_i; p_i x d_i T_i],  T_i = clamp(k_i n_i |n_i|, -T_max, T_max)
//   rotor dynamics, with n_cmd = clip(c, -1, 1) * max_rpm held over each advance() call:
//     zero order  n = n_cmd
//     first order n_dot = (n_cmd - n) / tau
//     Yoerger     n_dot = alpha n_cmd - beta n |n|
//   Planar mode: only x, y, psi, u, v, r evolve (w = p = q = 0, roll = pitch = 0, depth fixed);
//   the 3x3 system of rows/columns {0, 1, 5} of M is solved with rows {0, 1, 5} of the same
//   right-hand side.
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "docksim/vehicle.h"

namespace docksim::reference {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

struct RefOptions {
  bool planar = false;                                       // surge-sway-yaw only
  Eigen::Vector3d current_W = Eigen::Vector3d::Zero();      // constant world current [m/s]
  double dt = 1e-3;          // RK4 step [s]; each advance() uses duration / round(duration/dt)
  double rho = 1028.0;       // water density [kg/m^3]
  double g = 9.81;           // gravity [m/s^2]
};

struct RefState {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();            // body origin, NED [m]
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity(); // body to world
  Vec6 nu = Vec6::Zero();                                   // [u v w p q r] [m/s, rad/s]
  std::vector<double> rpm;                                  // rotor speeds [rpm]
  double t = 0.0;                                           // [s]
};

// Euler ZYX: R = Rz(psi) Ry(theta) Rx(phi). Returns [phi, theta, psi] [rad].
Eigen::Vector3d euler_zyx(const Eigen::Quaterniond& q_WB);
Eigen::Quaterniond quat_from_euler_zyx(double phi, double theta, double psi);
// Wraps an angle to (-pi, pi] [rad].
double wrap_pi(double a);

class ReferenceFossen {
 public:
  ReferenceFossen(const VehicleDef& vehicle, RefOptions options);

  // A state at pose eta0 = [x y z phi theta psi] with body velocity nu0, rotors at rest, t = 0.
  // Planar mode zeroes roll, pitch, w, p, q.
  RefState initial_state(const Vec6& eta0, const Vec6& nu0) const;

  // Integrates `duration` [s] with the normalised commands (one per thruster) held.
  void advance(RefState& s, std::span<const double> commands, double duration) const;

  // eta = [x y z phi theta psi] of a state.
  static Vec6 eta(const RefState& s);

  // nu_dot at (q_WB, nu, rpm) — the right-hand side of the ODE, exposed for tests.
  Vec6 nu_dot(const Eigen::Quaterniond& q_WB, const Vec6& nu, std::span<const double> rpm) const;

  // The generalised forces on the right-hand side of M nu_dot = tau (6-DOF, before projection).
  Vec6 generalised_force(const Eigen::Quaterniond& q_WB, const Vec6& nu,
                         std::span<const double> rpm) const;

  // Kinetic energy 0.5 nu^T M nu [J] (M = M_RB + M_A).
  double kinetic_energy(const Vec6& nu) const { return 0.5 * nu.dot(M_ * nu); }

  const Mat6& mass_rigid_body() const { return M_RB_; }
  const Mat6& mass_total() const { return M_; }
  const RefOptions& options() const { return opt_; }
  double weight() const { return W_; }
  double buoyancy() const { return B_; }

  // Thrust of thruster i at rotor speed n [rpm] -> [N] (clamped).
  double thrust(std::size_t i, double n) const;

 private:
  struct Deriv;
  void rk4_step(RefState& s, std::span<const double> n_cmd, double h) const;

  VehicleDef v_;
  RefOptions opt_;
  Mat6 M_RB_, M_A_, M_;
  Eigen::Matrix3d M_planar_;
  double W_ = 0.0, B_ = 0.0;
};

}  // namespace docksim::reference
