#include "sim/body_acceleration.h"

#include <algorithm>
#include <cmath>

#include "docksim/hydrodynamics.h"

namespace docksim {

WorldAcceleration world_acceleration(const HydroModel& hydro, Mode mode, const Quat& q_WB, const Vec3& v_W,
                                     const Vec3& w_W, const Vec3& current_W, const Vec6& tau_thrust_B) {
  const Mat3 R = q_WB.toRotationMatrix();
  const bool planar = mode == Mode::kPlanar;
  HydroInputs in;
  in.nu << R.transpose() * v_W, R.transpose() * w_W;
  const Vec3 omega_B = in.nu.tail<3>();
  in.nu_c.head<3>() = R.transpose() * current_W;
  in.nu_c_dot.head<3>() = -omega_B.cross(in.nu_c.head<3>());
  if (planar) {  // the planar sub-model: w = p = q = 0, roll = pitch = 0
    in.nu(2) = in.nu(3) = in.nu(4) = 0.0;
    in.nu_c(2) = 0.0;
    in.nu_c_dot(2) = 0.0;
  } else {
    in.down_B = R.row(2).transpose();  // world down in the body frame
  }
  const Vec6 tau = tau_thrust_B + hydro_wrench(hydro, in);
  const Vec6 nu_dot = planar ? body_acceleration_planar(hydro, tau) : body_acceleration_6dof(hydro, tau);
  WorldAcceleration acc;
  acc.a_W = R * (nu_dot.head<3>() + omega_B.cross(Vec3(in.nu.head<3>())));
  acc.alpha_W = R * nu_dot.tail<3>();
  if (planar) {
    acc.a_W.z() = 0.0;
    acc.alpha_W.x() = acc.alpha_W.y() = 0.0;
  }
  return acc;
}

}  // namespace docksim
