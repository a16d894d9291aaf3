// docksim — thruster stage: normalised command -> rotor speed -> thrust -> body wrench.
//   n_cmd = c * max_rpm, c in [-1, 1] (clipped)                                [rpm]
//   rotor dynamics (vehicle.h: zero order, exact first order, Yoerger)          [rpm]
//   T = clamp(k n |n|, -T_max, T_max)                                           [N]
//   tau_thrust = sum_i [d_i; p_i x d_i] T_i                                      [N, N m]
#pragma once

#include <span>

#include "docksim/types.h"
#include "docksim/vehicle.h"

namespace docksim {

// One rotor advanced by dt [s] towards n_cmd [rpm]; returns the new rotor speed [rpm].
double rotor_step(const RotorDynamicsDef& dyn, double n, double n_cmd, double dt);

// Thrust of one thruster at rotor speed n [rpm], clamped to +-max_thrust [N].
double thrust_from_rpm(const ThrusterDef& t, double n);

// Advances every rotor by dt with the commands held, writes rpm (in/out) and thrust (out),
// and returns the body wrench. commands, rpm and thrust have one entry per thruster.
Vec6 thruster_stage(const VehicleDef& v, const Eigen::Matrix<double, 6, Eigen::Dynamic>& allocation,
                    std::span<const double> commands, std::span<double> rpm,
                    std::span<double> thrust, double dt);

}  // namespace docksim
