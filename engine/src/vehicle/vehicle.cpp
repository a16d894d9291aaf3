#include <cmath>

#include "docksim/kinematics.h"  // skew
#include "docksim/vehicle.h"

namespace docksim {

Mat6 rigid_body_mass(const VehicleDef& v) {
  const Mat3 S = skew(v.r_BoG_B);
  const double m = v.mass;
  Mat6 M = Mat6::Zero();
  M.topLeftCorner<3, 3>() = m * Mat3::Identity();
  M.topRightCorner<3, 3>() = -m * S;
  M.bottomLeftCorner<3, 3>() = m * S;
  M.bottomRightCorner<3, 3>() = v.inertia_G - m * S * S;
  return M;
}

Weights weight_and_buoyancy(const VehicleDef& v, double water_density, double gravity) {
  Weights w;
  w.weight = v.mass * gravity;
  w.buoyancy = v.neutrally_buoyant ? w.weight : water_density * gravity * v.volume;
  return w;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> thrust_allocation(const VehicleDef& v) {
  Eigen::Matrix<double, 6, Eigen::Dynamic> A(6, static_cast<Eigen::Index>(v.thrusters.size()));
  for (std::size_t i = 0; i < v.thrusters.size(); ++i) {
    const auto& t = v.thrusters[i];
    A.col(static_cast<Eigen::Index>(i)) << t.direction_B, t.position_B.cross(t.direction_B);
  }
  return A;
}

double steady_surge_speed(const VehicleDef& v, double thrust) {
  // thrust = a u^2 + b u with a = D_u,11 + D_q,11 (u > 0, so |u| = u) and b = D_l,11.
  const double a = v.damping.forward_speed(0, 0) + v.damping.quadratic(0, 0);
  const double b = v.damping.linear(0, 0);
  if (a <= 0.0) return b > 0.0 ? thrust / b : INFINITY;
  return (-b + std::sqrt(b * b + 4.0 * a * thrust)) / (2.0 * a);
}

}  // namespace docksim
