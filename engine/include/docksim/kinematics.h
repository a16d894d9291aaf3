// docksim — the maths ground floor (engine/src/math): attitude kinematics and the cross-product
// matrix, used by every layer above. Euler angles are ZYX (yaw psi, pitch theta, roll phi):
//   R_WB = Rz(psi) Ry(theta) Rx(phi),  v_W = R_WB v_B   (Fossen 2011, eq. 2.18)
// Orientation is stored as a unit quaternion; Euler angles are derived for output only.
#pragma once

#include "docksim/types.h"

namespace docksim {

// Skew-symmetric cross-product matrix: S(a) b = a x b.
Mat3 skew(const Vec3& a);

Quat quat_from_euler(double phi, double theta, double psi);
// Returns [phi, theta, psi]; theta in [-pi/2, pi/2], phi and psi in (-pi, pi].
Vec3 euler_from_quat(const Quat& q_WB);
// Wraps an angle to (-pi, pi].
double wrap_angle(double a);

}  // namespace docksim
