#include "docksim/thrusters.h"

#include <algorithm>
#include <cmath>

#include "docksim/error.h"

namespace docksim {

double rotor_step(const RotorDynamicsDef& dyn, double n, double n_cmd, double dt) {
  switch (dyn.type) {
    case RotorDynamicsType::kZeroOrder:
      return n_cmd;
    case RotorDynamicsType::kFirstOrder:
      // Exact solution of dn/dt = (n_cmd - n) / tau over dt with n_cmd held.
      return n_cmd + (n - n_cmd) * std::exp(-dt / dyn.time_constant);
    case RotorDynamicsType::kYoerger:
      // dn/dt = alpha n_cmd - beta n |n|, semi-implicit in the decay term (stable for any dt).
      return (n + dt * dyn.alpha * n_cmd) / (1.0 + dt * dyn.beta * std::fabs(n));
  }
  return n_cmd;
}

double thrust_from_rpm(const ThrusterDef& t, double n) {
  return std::clamp(t.thrust_coefficient * n * std::fabs(n), -t.max_thrust, t.max_thrust);
}

double peak_thrust(const ThrusterDef& t) { return thrust_from_rpm(t, t.max_rpm); }

double command_for_thrust(const ThrusterDef& t, double thrust) {
  const double peak = peak_thrust(t);
  const double T = std::clamp(thrust, -peak, peak);
  const double n = std::copysign(std::sqrt(std::fabs(T) / t.thrust_coefficient), T);
  return std::clamp(n / t.max_rpm, -1.0, 1.0);
}

Vec6 thruster_stage(std::span<const ThrusterDef> thrusters, const Eigen::Matrix<double, 6, Eigen::Dynamic>& allocation,
                    std::span<const double> commands, std::span<double> rpm, std::span<double> thrust,
                    double dt) {
  DOCKSIM_DEMAND(commands.size() == thrusters.size() && rpm.size() == commands.size() &&
                 thrust.size() == commands.size());
  Vec6 tau = Vec6::Zero();
  for (std::size_t i = 0; i < commands.size(); ++i) {
    const ThrusterDef& t = thrusters[i];
    const double n_cmd = std::clamp(commands[i], -1.0, 1.0) * t.max_rpm;
    rpm[i] = rotor_step(t.dynamics, rpm[i], n_cmd, dt);
    thrust[i] = thrust_from_rpm(t, rpm[i]);
    tau += allocation.col(static_cast<Eigen::Index>(i)) * thrust[i];
  }
  return tau;
}

}  // namespace docksim
