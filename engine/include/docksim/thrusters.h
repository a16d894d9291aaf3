// docksim — the thrusters: their definition and their law, in this module only (the vehicle
// reader, the baseline controller, its current observer and `docksim validate` call it):
//   n_cmd = c * max_rpm, c in [-1, 1] (clipped)                                [rpm]
//   rotor dynamics (zero order, exact first order, Yoerger)                     [rpm]
//   T = clamp(k n |n|, -T_max, T_max)                                           [N]
//   tau_thrust = sum_i [d_i; p_i x d_i] T_i                                      [N, N m]
// A new thruster model changes this header, thrusters.cpp, the vehicle reader (its keys) and
// the tests.
#pragma once

#include <span>
#include <string>

#include "docksim/types.h"

namespace docksim {

// Rotor dynamics between the commanded and the actual rotor speed n [rpm].
enum class RotorDynamicsType {
  kZeroOrder,   // n = n_cmd
  kFirstOrder,  // dn/dt = (n_cmd - n) / tau, integrated exactly: n += (n_cmd - n)(1 - exp(-dt/tau))
  kYoerger,     // dn/dt = alpha * n_cmd - beta * n |n|   (Yoerger et al. 1990, as in UUV Simulator)
};

struct RotorDynamicsDef {
  RotorDynamicsType type = RotorDynamicsType::kZeroOrder;
  double time_constant = 0.0;  // tau [s], first order only (> 0)
  double alpha = 0.0;          // Yoerger gain [1/s]
  double beta = 0.0;           // Yoerger quadratic decay [1/(rpm s)]
};

struct ThrusterDef {
  std::string name;
  Vec3 position_B = Vec3::Zero();       // p_BoT_B: thruster position in the body frame [m]
  Vec3 direction_B = Vec3::UnitX();     // unit thrust direction for positive rpm, body frame
  double max_rpm = 0.0;                 // command +-1 maps linearly to +-max_rpm [rpm]
  double thrust_coefficient = 0.0;      // k in thrust = k * n |n| [N/rpm^2]
  double max_thrust = 0.0;              // |thrust| clamp [N] (> 0)
  RotorDynamicsDef dynamics;
};

// One rotor advanced by dt [s] towards n_cmd [rpm]; returns the new rotor speed [rpm].
double rotor_step(const RotorDynamicsDef& dyn, double n, double n_cmd, double dt);

// Thrust of one thruster at rotor speed n [rpm], clamped to +-max_thrust [N].
double thrust_from_rpm(const ThrusterDef& t, double n);
// The largest thrust it gives, at full command (+max_rpm): min(k max_rpm^2, max_thrust) [N].
double peak_thrust(const ThrusterDef& t);
// The inverse: the command in [-1, 1] whose steady rotor speed gives `thrust` [N] (clamped to
// +-peak_thrust first): n = sign(T) sqrt(|T| / k), c = n / max_rpm.
double command_for_thrust(const ThrusterDef& t, double thrust);

// Advances every rotor by dt with the commands held, writes rpm (in/out) and thrust (out),
// and returns the body wrench. commands, rpm and thrust have one entry per thruster.
Vec6 thruster_stage(std::span<const ThrusterDef> thrusters, const Eigen::Matrix<double, 6, Eigen::Dynamic>& allocation,
                    std::span<const double> commands, std::span<double> rpm,
                    std::span<double> thrust, double dt);

}  // namespace docksim
