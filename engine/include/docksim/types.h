// docksim — basic numeric types.
// SI units everywhere. World frame NED (x north, y east, z down; depth is +z).
// Body frame SNAME (x forward, y starboard, z down). Fossen notation:
//   eta = [x y z phi theta psi]  pose of the body origin in the world frame [m, rad]
//   nu  = [u v w p q r]          body-frame velocity of the body origin      [m/s, rad/s]
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace docksim {

using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Quat = Eigen::Quaterniond;

// Mode of motion. Planar: surge, sway and yaw only (roll = pitch = 0, depth fixed).
enum class Mode { kPlanar, kSixDof };

const char* to_string(Mode mode);

}  // namespace docksim
