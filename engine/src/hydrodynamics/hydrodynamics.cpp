#include "docksim/hydrodynamics.h"

#include <cmath>

#include <Eigen/LU>

namespace docksim {

Mat6 coriolis_from_mass(const Mat6& M, const Vec6& nu) {
  const Vec3 nu1 = nu.head<3>(), nu2 = nu.tail<3>();
  const Vec3 a = M.topLeftCorner<3, 3>() * nu1 + M.topRightCorner<3, 3>() * nu2;
  const Vec3 b = M.bottomLeftCorner<3, 3>() * nu1 + M.bottomRightCorner<3, 3>() * nu2;
  Mat6 C = Mat6::Zero();
  C.topRightCorner<3, 3>() = -skew(a);
  C.bottomLeftCorner<3, 3>() = -skew(a);
  C.bottomRightCorner<3, 3>() = -skew(b);
  return C;
}

Mat6 coriolis_rigid_body(const Mat6& M_RB, const Vec6& nu) { return coriolis_from_mass(M_RB, nu); }

Mat6 coriolis_added_mass(const Mat6& M_A, const Vec6& nu_r) { return coriolis_from_mass(M_A, nu_r); }

Mat6 damping(const DampingDef& d, const Vec6& nu_r) {
  const double u = nu_r(0);
  const double s = d.forward_speed_term == ForwardSpeedTerm::kSigned ? u : std::fabs(u);
  Mat6 D = d.linear + s * d.forward_speed;
  D += d.quadratic * nu_r.cwiseAbs().asDiagonal();  // D_n,ij = D_q,ij |nu_r,j|
  return D;
}

Vec6 restoring(const Vec3& r_g, const Vec3& r_b, double W, double B, double phi, double theta) {
  const double sph = std::sin(phi), cph = std::cos(phi), sth = std::sin(theta), cth = std::cos(theta);
  const Vec3 m = W * r_g - B * r_b;  // [x_g W - x_b B, y_g W - y_b B, z_g W - z_b B]
  Vec6 g;
  g << (W - B) * sth,
      -(W - B) * cth * sph,
      -(W - B) * cth * cph,
      -m.y() * cth * cph + m.z() * cth * sph,
      m.z() * sth + m.x() * cth * cph,
      -m.x() * cth * sph - m.y() * sth;
  return g;
}

Vec6 restoring_from_down(const Vec3& r_g, const Vec3& r_b, double W, double B, const Vec3& d) {
  const Vec3 m = W * r_g - B * r_b;
  Vec6 g;
  g << -(W - B) * d, -m.cross(d);
  return g;
}

Vec3 down_from_euler(double phi, double theta) {
  return {-std::sin(theta), std::cos(theta) * std::sin(phi), std::cos(theta) * std::cos(phi)};
}

Vec6 coriolis_times(const Mat6& M, const Vec6& nu) {
  const Vec6 Mnu = M * nu;
  const Vec3 a = Mnu.head<3>(), b = Mnu.tail<3>(), nu1 = nu.head<3>(), nu2 = nu.tail<3>();
  Vec6 out;
  out << -a.cross(nu2), -a.cross(nu1) - b.cross(nu2);
  return out;
}

Vec6 damping_times(const DampingDef& d, const Vec6& nu_r) {
  const double u = nu_r(0);
  const double s = d.forward_speed_term == ForwardSpeedTerm::kSigned ? u : std::fabs(u);
  return d.linear * nu_r + s * (d.forward_speed * nu_r) + d.quadratic * nu_r.cwiseAbs().cwiseProduct(nu_r);
}

HydroModel make_hydro_model(const VehicleDef& v, double water_density, double gravity) {
  HydroModel h;
  h.M_RB = rigid_body_mass(v);
  h.M_A = v.added_mass;
  const Mat6 M = h.M_RB + h.M_A;
  h.M_inv = M.inverse();
  const int idx[3] = {0, 1, 5};
  Mat3 M3;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) M3(i, j) = M(idx[i], idx[j]);
  h.M_inv_planar = M3.inverse();
  h.damping = v.damping;
  h.r_g = v.r_BoG_B;
  h.r_b = v.r_BoB_B;
  const Weights w = weight_and_buoyancy(v, water_density, gravity);
  h.W = w.weight;
  h.B = w.buoyancy;
  return h;
}

Vec6 hydro_wrench(const HydroModel& m, const HydroInputs& in) {
  const Vec6 nu_r = in.nu - in.nu_c;
  return -coriolis_times(m.M_RB, in.nu)
         - coriolis_times(m.M_A, nu_r)
         - damping_times(m.damping, nu_r)
         - restoring_from_down(m.r_g, m.r_b, m.W, m.B, in.down_B)
         + m.M_A * in.nu_c_dot;
}

Vec6 body_acceleration_6dof(const HydroModel& m, const Vec6& tau_total) { return m.M_inv * tau_total; }

Vec6 body_acceleration_planar(const HydroModel& m, const Vec6& tau_total) {
  const Vec3 tau3(tau_total(0), tau_total(1), tau_total(5));
  const Vec3 a3 = m.M_inv_planar * tau3;
  Vec6 a = Vec6::Zero();
  a(0) = a3(0);
  a(1) = a3(1);
  a(5) = a3(2);
  return a;
}

}  // namespace docksim
