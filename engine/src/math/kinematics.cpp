#include "docksim/kinematics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace docksim {

Mat3 skew(const Vec3& a) {
  Mat3 S;
  S << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return S;
}

Quat quat_from_euler(double phi, double theta, double psi) {
  return Quat(Eigen::AngleAxisd(psi, Vec3::UnitZ()) * Eigen::AngleAxisd(theta, Vec3::UnitY()) *
              Eigen::AngleAxisd(phi, Vec3::UnitX()));
}

Vec3 euler_from_quat(const Quat& q) {
  const Mat3 R = q.normalized().toRotationMatrix();
  // R = Rz(psi) Ry(theta) Rx(phi): R(2,0) = -sin(theta), R(2,1) = cos(theta) sin(phi), ...
  const double theta = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double phi = std::atan2(R(2, 1), R(2, 2));
  const double psi = std::atan2(R(1, 0), R(0, 0));
  return {phi, theta, psi};
}

double wrap_angle(double a) {
  const double two_pi = 2.0 * std::numbers::pi;
  a = std::fmod(a + std::numbers::pi, two_pi);
  if (a <= 0.0) a += two_pi;
  return a - std::numbers::pi;
}

}  // namespace docksim
