#include "docksim/agents/baseline/current_observer.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "docksim/kinematics.h"

namespace docksim::agents {

CurrentObserver::CurrentObserver(const DockingEnv& env, CurrentObserverConfig config)
    : cfg_(config), hydro_(&env.model().hydro), mode_(env.model().sim.mode), dt_(env.model().sim.control_step) {
  const auto& act = env.actuated();
  allocation_.resize(6, static_cast<Eigen::Index>(act.size()));
  for (std::size_t j = 0; j < act.size(); ++j) {
    allocation_.col(static_cast<Eigen::Index>(j)) = env.model().allocation.col(static_cast<Eigen::Index>(act[j]));
    thrusters_.push_back(env.model().vehicle.thrusters[act[j]]);
  }
}

void CurrentObserver::reset() {
  have_previous_ = false;
  c_S_.setZero();
}

CurrentObserver::Sample CurrentObserver::sample(std::span<const float> o) const {
  const bool six = mode_ == Mode::kSixDof;
  Sample s;
  if (six) {
    s.nose = Vec3(o[0], o[1], o[2]);
    s.euler = Vec3(o[3], o[4], o[5]);
    for (int i = 0; i < 6; ++i) s.nu(i) = o[6 + static_cast<std::size_t>(i)];
  } else {
    s.nose = Vec3(o[0], o[1], 0.0);
    s.euler = Vec3(0.0, 0.0, o[2]);
    s.nu << o[3], o[4], 0.0, 0.0, 0.0, o[5];
  }
  const std::size_t first_rpm = six ? 12 : 6;
  Eigen::VectorXd T(static_cast<Eigen::Index>(thrusters_.size()));
  for (std::size_t j = 0; j < thrusters_.size(); ++j)
    T(static_cast<Eigen::Index>(j)) = thrust_from_rpm(thrusters_[j], o[first_rpm + j] * thrusters_[j].max_rpm);
  s.tau = allocation_ * T;
  return s;
}

Vec6 CurrentObserver::current_body(double phi, double theta, double psi) const {
  const Mat3 R_SB = quat_from_euler(phi, theta, psi).toRotationMatrix();
  Vec6 c = Vec6::Zero();
  c.head<3>() = R_SB.transpose() * c_S_;
  return c;
}

// RK4 of the internal model over one control step; the attitude follows the body rates.
Vec6 CurrentObserver::predict(const Sample& from, const Vec6& tau, const Vec3& c_S) const {
  const bool six = mode_ == Mode::kSixDof;
  const double h = dt_ / cfg_.substeps;
  Vec6 nu = from.nu;
  Vec3 e = from.euler;
  auto deriv = [&](const Vec6& v, const Vec3& att, Vec6& nu_dot, Vec3& att_dot) {
    const Mat3 R_SB = quat_from_euler(att(0), att(1), att(2)).toRotationMatrix();
    HydroInputs in;
    in.nu = v;
    in.nu_c.head<3>() = R_SB.transpose() * c_S;
    in.nu_c_dot.head<3>() = -v.tail<3>().cross(in.nu_c.head<3>());  // a constant current seen from a turning body
    in.down_B = down_from_euler(att(0), att(1));
    const Vec6 total = tau + hydro_wrench(*hydro_, in);
    nu_dot = six ? body_acceleration_6dof(*hydro_, total) : body_acceleration_planar(*hydro_, total);
    const double cp = std::cos(att(0)), sp = std::sin(att(0)), ct = std::cos(att(1)), tt = std::tan(att(1));
    att_dot << v(3) + (sp * v(4) + cp * v(5)) * tt, cp * v(4) - sp * v(5), (sp * v(4) + cp * v(5)) / ct;
  };
  for (int k = 0; k < cfg_.substeps; ++k) {
    Vec6 k1, k2, k3, k4;
    Vec3 a1, a2, a3, a4;
    deriv(nu, e, k1, a1);
    deriv(nu + 0.5 * h * k1, e + 0.5 * h * a1, k2, a2);
    deriv(nu + 0.5 * h * k2, e + 0.5 * h * a2, k3, a3);
    deriv(nu + h * k3, e + h * a3, k4, a4);
    nu += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    e += h / 6.0 * (a1 + 2 * a2 + 2 * a3 + a4);
  }
  return nu;
}

const Vec3& CurrentObserver::update(std::span<const float> obs) {
  const Sample now = sample(obs);
  const bool six = mode_ == Mode::kSixDof;
  const bool near = (now.nose.array() >= cfg_.near_station_min.array()).all() &&
                    (now.nose.array() <= cfg_.near_station_max.array()).all();
  if (have_previous_ && !near) {
    // Rows compared: u, v, r (planar); u, v, w, p, q, r (6 DOF). Unknowns: c_x, c_y (and c_z).
    const std::vector<int> rows = six ? std::vector<int>{0, 1, 2, 3, 4, 5} : std::vector<int>{0, 1, 5};
    const int unknowns = six ? 3 : 2;
    const Vec6 base = predict(previous_, now.tau, c_S_);
    Eigen::MatrixXd S(static_cast<Eigen::Index>(rows.size()), unknowns);
    Eigen::VectorXd innovation(static_cast<Eigen::Index>(rows.size()));
    constexpr double kDelta = 0.01;  // [m/s]
    for (int j = 0; j < unknowns; ++j) {
      Vec3 c = c_S_;
      c(j) += kDelta;
      const Vec6 p = predict(previous_, now.tau, c);
      for (std::size_t i = 0; i < rows.size(); ++i)
        S(static_cast<Eigen::Index>(i), j) = (p(rows[i]) - base(rows[i])) / kDelta;
    }
    double largest = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      innovation(static_cast<Eigen::Index>(i)) = now.nu(rows[i]) - base(rows[i]);
      largest = std::max(largest, std::fabs(innovation(static_cast<Eigen::Index>(i))));
    }
    if (largest < cfg_.max_innovation) {
      const Eigen::MatrixXd StS = S.transpose() * S + 1e-4 * Eigen::MatrixXd::Identity(unknowns, unknowns);
      const Eigen::VectorXd step = StS.ldlt().solve(S.transpose() * innovation);
      for (int j = 0; j < unknowns; ++j) c_S_(j) += cfg_.gain * step(j);
      if (c_S_.norm() > cfg_.max_speed) c_S_ *= cfg_.max_speed / c_S_.norm();
    }
  }
  previous_ = now;
  have_previous_ = true;
  return c_S_;
}

}  // namespace docksim::agents
