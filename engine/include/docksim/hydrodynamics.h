// docksim — hydrodynamic terms of Fossen's equations of motion, as pure Eigen functions.
//
// Fossen (2011), Handbook of Marine Craft Hydrodynamics and Motion Control, eq. 7.190:
//   (M_RB + M_A) nu_dot + C_RB(nu) nu + C_A(nu_r) nu_r + D(nu_r) nu_r + g(eta)
//       = tau_thrust + tau_contact + M_A nu_c_dot
// with nu_r = nu - nu_c the velocity relative to the water and nu_c the current expressed in
// the body frame (irrotational: its angular part is zero). All quantities are about the body
// origin, in the SNAME body frame. Signs as in vehicle.h: matrices positive on the left side.
#pragma once

#include "docksim/kinematics.h"  // skew
#include "docksim/types.h"
#include "docksim/vehicle.h"

namespace docksim {

// Coriolis-centripetal matrix of a symmetric 6x6 mass matrix M (Fossen 2011, eq. 3.46/6.43):
//   C(nu) = [ 0_3x3              -S(M11 nu1 + M12 nu2) ]
//           [ -S(M11 nu1 + M12 nu2)  -S(M21 nu1 + M22 nu2) ]
// with nu1 = [u v w], nu2 = [p q r]. C is skew-symmetric, so nu^T C(nu) nu = 0.
Mat6 coriolis_from_mass(const Mat6& M, const Vec6& nu);

// C_RB(nu): rigid-body Coriolis and centripetal matrix, from M_RB (vehicle.h).
Mat6 coriolis_rigid_body(const Mat6& M_RB, const Vec6& nu);

// C_A(nu_r): added-mass Coriolis matrix from the full 6x6 M_A (all entries used).
Mat6 coriolis_added_mass(const Mat6& M_A, const Vec6& nu_r);

// D(nu_r) = D_l + s(u_r) D_u + D_n(nu_r), with s(u) = u (signed) or |u| (absolute) and
//   D_n(nu_r)_ij = D_q,ij |nu_r,j|   (UUV Simulator's diagonal form when D_q is diagonal)
Mat6 damping(const DampingDef& d, const Vec6& nu_r);

// g(eta): restoring forces of weight W at r_g and buoyancy B at r_b (Fossen 2011, eq. 4.6),
// for roll phi and pitch theta:
//   g = [ (W-B) s(th)
//        -(W-B) c(th) s(ph)
//        -(W-B) c(th) c(ph)
//        -(y_g W - y_b B) c(th) c(ph) + (z_g W - z_b B) c(th) s(ph)
//         (z_g W - z_b B) s(th)       + (x_g W - x_b B) c(th) c(ph)
//        -(x_g W - x_b B) c(th) s(ph) - (y_g W - y_b B) s(th) ]
Vec6 restoring(const Vec3& r_g, const Vec3& r_b, double W, double B, double phi, double theta);

// g(eta) from the direction of world down in the body frame, d = R_WB^T e_z =
// [-sin(theta), cos(theta) sin(phi), cos(theta) cos(phi)] (no trigonometry):
//   g = [ -(W - B) d ;  -(W r_g - B r_b) x d ]        (the same numbers as restoring())
Vec6 restoring_from_down(const Vec3& r_g, const Vec3& r_b, double W, double B, const Vec3& down_B);
// d for roll phi and pitch theta.
Vec3 down_from_euler(double phi, double theta);

// The products the hydrodynamic wrench needs, without forming the matrices (same equations):
//   C(nu) nu = [ -a x nu2 ; -a x nu1 - b x nu2 ],  [a; b] = M nu      (coriolis_from_mass)
//   D(nu_r) nu_r = (D_l + s(u_r) D_u) nu_r + D_q (|nu_r| .* nu_r)       (damping)
Vec6 coriolis_times(const Mat6& M, const Vec6& nu);
Vec6 damping_times(const DampingDef& d, const Vec6& nu_r);

// The hydrodynamic part of the generalised force, everything but thrust and contact:
//   tau_hydro = -C_RB(nu) nu - C_A(nu_r) nu_r - D(nu_r) nu_r - g(eta) + M_A nu_c_dot
struct HydroInputs {
  Vec6 nu = Vec6::Zero();         // body velocity [m/s, rad/s]
  Vec6 nu_c = Vec6::Zero();       // current in the body frame (angular part zero)
  Vec6 nu_c_dot = Vec6::Zero();   // time derivative of nu_c seen in the body frame
  Vec3 down_B = Vec3::UnitZ();    // world down in the body frame (down_from_euler(phi, theta))
};
struct HydroModel {
  Mat6 M_RB = Mat6::Zero();
  Mat6 M_A = Mat6::Zero();
  Mat6 M_inv = Mat6::Zero();      // (M_RB + M_A)^-1
  Mat3 M_inv_planar = Mat3::Zero();  // inverse of rows/columns {u, v, r} of M_RB + M_A
  DampingDef damping;
  Vec3 r_g = Vec3::Zero(), r_b = Vec3::Zero();
  double W = 0.0, B = 0.0;        // weight, buoyancy [N]
};
HydroModel make_hydro_model(const VehicleDef& v, double water_density, double gravity);
Vec6 hydro_wrench(const HydroModel& m, const HydroInputs& in);

// Body acceleration nu_dot = (M_RB + M_A)^-1 (tau_thrust + tau_hydro) in 6 DOF, and the
// planar (surge, sway, yaw) sub-model: rows and columns {u, v, r} of the mass matrix with
// w = p = q = 0 and phi = theta = 0; the returned vector has zeros in w, p, q.
Vec6 body_acceleration_6dof(const HydroModel& m, const Vec6& tau_total);
Vec6 body_acceleration_planar(const HydroModel& m, const Vec6& tau_total);

}  // namespace docksim
