// docksim tests — independent RK4 reference integrator of Fossen's equations (see the header).
// Written from the equations; uses only the data in docksim::VehicleDef.
#include "reference_fossen.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace docksim::reference {

namespace {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;
using Eigen::Vector4d;

// Cross-product matrix: cross_matrix(a) b = a x b.
Matrix3d cross_matrix(const Vector3d& a) {
  Matrix3d S;
  S << 0.0, -a.z(), a.y(),
       a.z(), 0.0, -a.x(),
       -a.y(), a.x(), 0.0;
  return S;
}

// Rotation matrix of a (not necessarily unit) quaternion [w x y z], written out.
Matrix3d rotation_of(const Vector4d& q_in) {
  const Vector4d q = q_in / q_in.norm();
  const double w = q(0), x = q(1), y = q(2), z = q(3);
  Matrix3d R;
  R << 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
       2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
       2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y);
  return R;
}

Vector4d as_vec4(const Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }
Quaterniond as_quat(const Vector4d& v) { return Quaterniond(v(0), v(1), v(2), v(3)); }

// q_dot = 1/2 q (x) [0, w]  (Hamilton product, w in the body frame).
Vector4d quat_rate(const Vector4d& q, const Vector3d& w) {
  const double qw = q(0), qx = q(1), qy = q(2), qz = q(3);
  return 0.5 * Vector4d(-qx * w.x() - qy * w.y() - qz * w.z(),
                         qw * w.x() + qy * w.z() - qz * w.y(),
                         qw * w.y() + qz * w.x() - qx * w.z(),
                         qw * w.z() + qx * w.y() - qy * w.x());
}

// Kirchhoff's Coriolis-centripetal term for momentum h = [p; L] and velocity [v; w]:
//   [w x p; w x L + v x p]
Vec6 kirchhoff(const Vec6& h, const Vec6& vel) {
  const Vector3d p = h.head<3>(), L = h.tail<3>();
  const Vector3d v = vel.head<3>(), w = vel.tail<3>();
  Vec6 c;
  c.head<3>() = w.cross(p);
  c.tail<3>() = w.cross(L) + v.cross(p);
  return c;
}

constexpr int kPlanarDof[3] = {0, 1, 5};

}  // namespace

// ---- Euler angles -------------------------------------------------------------------------

double wrap_pi(double a) {
  constexpr double kPi = std::numbers::pi;
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

Eigen::Vector3d euler_zyx(const Eigen::Quaterniond& q_WB) {
  const Matrix3d R = rotation_of(as_vec4(q_WB));
  // R = Rz(psi) Ry(theta) Rx(phi):
  //   R(2,0) = -sin(theta), R(2,1) = cos(theta) sin(phi), R(2,2) = cos(theta) cos(phi),
  //   R(1,0) = sin(psi) cos(theta), R(0,0) = cos(psi) cos(theta)
  const double s_theta = std::clamp(-R(2, 0), -1.0, 1.0);
  const double theta = std::asin(s_theta);
  const double phi = std::atan2(R(2, 1), R(2, 2));
  const double psi = std::atan2(R(1, 0), R(0, 0));
  return {phi, theta, psi};
}

Eigen::Quaterniond quat_from_euler_zyx(double phi, double theta, double psi) {
  // q = qz(psi) (x) qy(theta) (x) qx(phi), written out.
  const double cr = std::cos(0.5 * phi), sr = std::sin(0.5 * phi);
  const double cp = std::cos(0.5 * theta), sp = std::sin(0.5 * theta);
  const double cy = std::cos(0.5 * psi), sy = std::sin(0.5 * psi);
  return Quaterniond(cy * cp * cr + sy * sp * sr,
                     cy * cp * sr - sy * sp * cr,
                     cy * sp * cr + sy * cp * sr,
                     sy * cp * cr - cy * sp * sr);
}

// ---- Model -------------------------------------------------------------------------------

ReferenceFossen::ReferenceFossen(const VehicleDef& vehicle, RefOptions options)
    : v_(vehicle), opt_(options) {
  if (!(opt_.dt > 0.0)) throw std::invalid_argument("RefOptions.dt must be > 0");
  const double m = v_.mass;
  const Matrix3d S = cross_matrix(v_.r_BoG_B);
  M_RB_.setZero();
  M_RB_.topLeftCorner<3, 3>() = m * Matrix3d::Identity();
  M_RB_.topRightCorner<3, 3>() = -m * S;
  M_RB_.bottomLeftCorner<3, 3>() = m * S;
  M_RB_.bottomRightCorner<3, 3>() = v_.inertia_G - m * S * S;
  M_A_ = v_.added_mass;
  M_ = M_RB_ + M_A_;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) M_planar_(i, j) = M_(kPlanarDof[i], kPlanarDof[j]);
  W_ = m * opt_.g;
  B_ = v_.neutrally_buoyant ? W_ : opt_.rho * opt_.g * v_.volume;
}

RefState ReferenceFossen::initial_state(const Vec6& eta0, const Vec6& nu0) const {
  RefState s;
  s.p_W = eta0.head<3>();
  s.nu = nu0;
  double phi = eta0(3), theta = eta0(4);
  if (opt_.planar) {
    phi = theta = 0.0;
    s.nu(2) = s.nu(3) = s.nu(4) = 0.0;
  }
  s.q_WB = quat_from_euler_zyx(phi, theta, eta0(5));
  s.rpm.assign(v_.thrusters.size(), 0.0);
  s.t = 0.0;
  return s;
}

Vec6 ReferenceFossen::eta(const RefState& s) {
  Vec6 e;
  e.head<3>() = s.p_W;
  e.tail<3>() = euler_zyx(s.q_WB);
  return e;
}

double ReferenceFossen::thrust(std::size_t i, double n) const {
  const ThrusterDef& th = v_.thrusters[i];
  return std::clamp(th.thrust_coefficient * n * std::abs(n), -th.max_thrust, th.max_thrust);
}

Vec6 ReferenceFossen::generalised_force(const Quaterniond& q_WB, const Vec6& nu,
                                        std::span<const double> rpm) const {
  const Matrix3d R = rotation_of(as_vec4(q_WB));
  const Vector3d w = nu.tail<3>();

  // Current: body-frame velocity and its rate for a constant world current.
  Vec6 nu_c = Vec6::Zero();
  nu_c.head<3>() = R.transpose() * opt_.current_W;
  Vec6 nu_c_dot = Vec6::Zero();
  nu_c_dot.head<3>() = -w.cross(nu_c.head<3>());
  const Vec6 nu_r = nu - nu_c;

  // Thrust.
  Vec6 tau_thrust = Vec6::Zero();
  for (std::size_t i = 0; i < v_.thrusters.size(); ++i) {
    const ThrusterDef& th = v_.thrusters[i];
    const Vector3d f = th.direction_B * thrust(i, rpm[i]);
    tau_thrust.head<3>() += f;
    tau_thrust.tail<3>() += th.position_B.cross(f);
  }

  // Restoring: gravity and buoyancy rotated into the body frame, moments about the origin.
  const Vector3d f_g = R.transpose() * Vector3d(0.0, 0.0, W_);
  const Vector3d f_b = R.transpose() * Vector3d(0.0, 0.0, -B_);
  Vec6 tau_restoring;
  tau_restoring.head<3>() = f_g + f_b;
  tau_restoring.tail<3>() = v_.r_BoG_B.cross(f_g) + v_.r_BoB_B.cross(f_b);

  // Coriolis via momenta: rigid body with nu, added mass with nu_r.
  const Vec6 c_rb = kirchhoff(M_RB_ * nu, nu);
  const Vec6 c_a = kirchhoff(M_A_ * nu_r, nu_r);

  // Damping.
  const DampingDef& d = v_.damping;
  const double s_u =
      d.forward_speed_term == ForwardSpeedTerm::kSigned ? nu_r(0) : std::abs(nu_r(0));
  Mat6 D = d.linear + s_u * d.forward_speed;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) D(i, j) += d.quadratic(i, j) * std::abs(nu_r(j));
  const Vec6 tau_damping = D * nu_r;

  return tau_thrust + tau_restoring - c_rb - c_a - tau_damping + M_A_ * nu_c_dot;
}

Vec6 ReferenceFossen::nu_dot(const Quaterniond& q_WB, const Vec6& nu,
                             std::span<const double> rpm) const {
  const Vec6 tau = generalised_force(q_WB, nu, rpm);
  Vec6 a = Vec6::Zero();
  if (opt_.planar) {
    const Eigen::Vector3d rhs(tau(0), tau(1), tau(5));
    const Eigen::Vector3d x = M_planar_.partialPivLu().solve(rhs);
    for (int i = 0; i < 3; ++i) a(kPlanarDof[i]) = x(i);
  } else {
    a = M_.partialPivLu().solve(tau);
  }
  return a;
}

// ---- Integration -------------------------------------------------------------------------

struct ReferenceFossen::Deriv {
  Vector3d p_dot;
  Vector4d q_dot;
  Vec6 nu_dot;
  Eigen::VectorXd n_dot;
};

void ReferenceFossen::rk4_step(RefState& s, std::span<const double> n_cmd, double h) const {
  const std::size_t k = v_.thrusters.size();
  const Eigen::VectorXd n_cmd_v = Eigen::Map<const Eigen::VectorXd>(n_cmd.data(), k);

  auto rotor_rate = [&](const Eigen::VectorXd& n) {
    Eigen::VectorXd r = Eigen::VectorXd::Zero(k);
    for (std::size_t i = 0; i < k; ++i) {
      const RotorDynamicsDef& dyn = v_.thrusters[i].dynamics;
      switch (dyn.type) {
        case RotorDynamicsType::kZeroOrder: r(i) = 0.0; break;  // n == n_cmd all along
        case RotorDynamicsType::kFirstOrder: r(i) = (n_cmd_v(i) - n(i)) / dyn.time_constant; break;
        case RotorDynamicsType::kYoerger:
          r(i) = dyn.alpha * n_cmd_v(i) - dyn.beta * n(i) * std::abs(n(i));
          break;
      }
    }
    return r;
  };
  auto f = [&](const Vector4d& q, const Vec6& nu, const Eigen::VectorXd& n) {
    Deriv d;
    const Matrix3d R = rotation_of(q);
    d.p_dot = R * nu.head<3>();
    d.q_dot = quat_rate(q, nu.tail<3>());
    d.nu_dot = nu_dot(as_quat(q), nu, std::span<const double>(n.data(), k));
    d.n_dot = rotor_rate(n);
    return d;
  };

  const Vector3d p0 = s.p_W;
  const Vector4d q0 = as_vec4(s.q_WB);
  const Vec6 nu0 = s.nu;
  const Eigen::VectorXd n0 = Eigen::Map<const Eigen::VectorXd>(s.rpm.data(), k);

  const Deriv k1 = f(q0, nu0, n0);
  const Deriv k2 = f(q0 + 0.5 * h * k1.q_dot, nu0 + 0.5 * h * k1.nu_dot, n0 + 0.5 * h * k1.n_dot);
  const Deriv k3 = f(q0 + 0.5 * h * k2.q_dot, nu0 + 0.5 * h * k2.nu_dot, n0 + 0.5 * h * k2.n_dot);
  const Deriv k4 = f(q0 + h * k3.q_dot, nu0 + h * k3.nu_dot, n0 + h * k3.n_dot);

  s.p_W = p0 + h / 6.0 * (k1.p_dot + 2.0 * k2.p_dot + 2.0 * k3.p_dot + k4.p_dot);
  Vector4d q = q0 + h / 6.0 * (k1.q_dot + 2.0 * k2.q_dot + 2.0 * k3.q_dot + k4.q_dot);
  q /= q.norm();
  s.q_WB = as_quat(q);
  s.nu = nu0 + h / 6.0 * (k1.nu_dot + 2.0 * k2.nu_dot + 2.0 * k3.nu_dot + k4.nu_dot);
  const Eigen::VectorXd n = n0 + h / 6.0 * (k1.n_dot + 2.0 * k2.n_dot + 2.0 * k3.n_dot + k4.n_dot);
  for (std::size_t i = 0; i < k; ++i) s.rpm[i] = n(i);
  s.t += h;
}

void ReferenceFossen::advance(RefState& s, std::span<const double> commands,
                              double duration) const {
  const std::size_t k = v_.thrusters.size();
  if (commands.size() != k)
    throw std::invalid_argument("ReferenceFossen::advance: expected " + std::to_string(k) +
                                " commands, got " + std::to_string(commands.size()));
  if (s.rpm.size() != k) s.rpm.assign(k, 0.0);
  std::vector<double> n_cmd(k);
  for (std::size_t i = 0; i < k; ++i) {
    if (!std::isfinite(commands[i]))
      throw std::invalid_argument("ReferenceFossen::advance: non-finite command");
    n_cmd[i] = std::clamp(commands[i], -1.0, 1.0) * v_.thrusters[i].max_rpm;
    if (v_.thrusters[i].dynamics.type == RotorDynamicsType::kZeroOrder) s.rpm[i] = n_cmd[i];
  }
  if (duration <= 0.0) return;
  const long steps = std::max(1L, std::lround(duration / opt_.dt));
  const double h = duration / static_cast<double>(steps);
  const double t_end = s.t + duration;
  for (long i = 0; i < steps; ++i) rk4_step(s, n_cmd, h);
  s.t = t_end;
}

}  // namespace docksim::reference
