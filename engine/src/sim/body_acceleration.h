// docksim — hydrodynamic stage: Fossen's acceleration of the body, as Bullet must see it.
#pragma once

#include "docksim/model.h"

namespace docksim {

struct WorldAcceleration {
  Vec3 a_W = Vec3::Zero();      // d/dt of the world-frame velocity of the body origin [m/s^2]
  Vec3 alpha_W = Vec3::Zero();  // d/dt of the world-frame angular velocity [rad/s^2]
};

// Given the pose, the world-frame velocities at time t, the current (world frame) and the
// thrust wrench (body frame):
//   nu_c = [R^T v_c; 0],   nu_c_dot = [-(omega x nu_c,lin); 0]     (current fixed in the world)
//   nu_dot = (M_RB + M_A)^-1 (tau_thrust + tau_hydro(nu, nu_c, nu_c_dot, phi, theta))
//   a_W = R (nu_dot_1 + omega x v),   alpha_W = R nu_dot_2
// The time derivative of a Gauss-Markov current itself is not included in nu_c_dot (the
// process is not differentiable); only the rotation of the body through the current is.
WorldAcceleration world_acceleration(const HydroModel& hydro, Mode mode, const Quat& q_WB, const Vec3& v_W, const Vec3& w_W,
                                     const Vec3& current_W, const Vec6& tau_thrust_B);

}  // namespace docksim
