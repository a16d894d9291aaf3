// Hydrodynamic terms alone, without Bullet: exact identities and hand-computed values.
#include <gtest/gtest.h>

#include <random>

#include "docksim/hydrodynamics.h"
#include "docksim/kinematics.h"
#include "support/test_vehicles.h"

using namespace docksim;

namespace {

Vec6 random_vec6(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> d(-scale, scale);
  Vec6 v;
  for (int i = 0; i < 6; ++i) v(i) = d(rng);
  return v;
}

Mat6 random_spd(std::mt19937_64& rng) {
  Mat6 A;
  for (int i = 0; i < 6; ++i) A.col(i) = random_vec6(rng, 1.0);
  return A * A.transpose() + Mat6::Identity();
}

}  // namespace

TEST(Hydrodynamics, CoriolisDoesNoWork) {
  std::mt19937_64 rng(7);
  const VehicleDef v = test::deepleng();
  const Mat6 M_RB = rigid_body_mass(v);
  for (int k = 0; k < 200; ++k) {
    const Vec6 nu = random_vec6(rng, 2.0);
    const Mat6 M = random_spd(rng);  // full 6x6, every entry used
    EXPECT_NEAR(nu.dot(coriolis_rigid_body(M_RB, nu) * nu), 0.0, 1e-10 * (1 + nu.squaredNorm() * M_RB.norm()));
    EXPECT_NEAR(nu.dot(coriolis_added_mass(M, nu) * nu), 0.0, 1e-10 * (1 + nu.squaredNorm() * M.norm()));
    const Mat6 C = coriolis_added_mass(M, nu);
    EXPECT_LT((C + C.transpose()).norm(), 1e-12 * (1 + C.norm()));  // skew-symmetric
  }
}

TEST(Hydrodynamics, RigidBodyCoriolisIsKirchhoff) {
  // C_RB(nu) nu = [w x p ; w x L + v x p] with [p; L] = M_RB nu (independent form).
  std::mt19937_64 rng(3);
  const Mat6 M_RB = rigid_body_mass(test::deepleng());
  for (int k = 0; k < 50; ++k) {
    const Vec6 nu = random_vec6(rng, 1.5);
    const Vec6 h = M_RB * nu;
    const Vec3 v = nu.head<3>(), w = nu.tail<3>(), p = h.head<3>(), L = h.tail<3>();
    Vec6 expected;
    expected << w.cross(p), w.cross(L) + v.cross(p);
    EXPECT_LT((coriolis_rigid_body(M_RB, nu) * nu - expected).norm(), 1e-11);
  }
}

TEST(Hydrodynamics, DampingTermsByHand) {
  DampingDef d;
  d.linear.diagonal() << 1, 2, 3, 4, 5, 6;
  d.forward_speed.diagonal() << 10, 0, 0, 0, 0, 20;
  d.quadratic(0, 0) = 100;
  d.quadratic(5, 1) = 7;  // off-diagonal: yaw moment from |v| v
  Vec6 nu;
  nu << -0.5, 0.3, 0, 0, 0, 0.1;
  d.forward_speed_term = ForwardSpeedTerm::kSigned;
  Vec6 f = damping(d, nu) * nu;
  EXPECT_DOUBLE_EQ(f(0), (1 + 10 * -0.5 + 100 * 0.5) * -0.5);
  EXPECT_DOUBLE_EQ(f(5), (6 + 20 * -0.5) * 0.1 + 7 * 0.3 * 0.3);
  d.forward_speed_term = ForwardSpeedTerm::kAbsolute;
  f = damping(d, nu) * nu;
  EXPECT_DOUBLE_EQ(f(0), (1 + 10 * 0.5 + 100 * 0.5) * -0.5);
  EXPECT_DOUBLE_EQ(f(1), 2 * 0.3);
}

TEST(Hydrodynamics, RestoringMatchesRotatedGravityAndBuoyancy) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ang(-1.4, 1.4);
  const Vec3 r_g(0.01, -0.02, 0.03), r_b(-0.02, 0.01, -0.04);
  const double W = 700, B = 720;
  for (int k = 0; k < 100; ++k) {
    const double phi = ang(rng), theta = ang(rng), psi = ang(rng);
    const Mat3 R = quat_from_euler(phi, theta, psi).toRotationMatrix();
    const Vec3 f_g = R.transpose() * Vec3(0, 0, W), f_b = R.transpose() * Vec3(0, 0, -B);
    Vec6 expected;  // g(eta) is on the left-hand side: minus the applied wrench
    expected << -(f_g + f_b), -(r_g.cross(f_g) + r_b.cross(f_b));
    EXPECT_LT((restoring(r_g, r_b, W, B, phi, theta) - expected).norm(), 1e-9);
  }
}

TEST(Hydrodynamics, RestoringRightsATiltedVehicle) {
  const VehicleDef v = test::deepleng();
  const Weights w = weight_and_buoyancy(v, 1028, 9.81);
  EXPECT_DOUBLE_EQ(w.buoyancy, w.weight);  // neutrally_buoyant
  const Vec6 g = restoring(v.r_BoG_B, v.r_BoB_B, w.weight, w.buoyancy, 0.2, 0.0);
  EXPECT_NEAR(g(3), w.weight * 0.05 * std::sin(0.2), 1e-12);  // W * BG * sin(phi), positive = righting
  EXPECT_NEAR(g.head<3>().norm(), 0.0, 1e-12);
  const Vec6 g0 = restoring(v.r_BoG_B, v.r_BoB_B, w.weight, w.buoyancy, 0.0, 0.0);
  EXPECT_EQ(g0.norm(), 0.0);
}

// The forms hydro_wrench uses (no matrices formed, no trigonometry) are the documented ones.
TEST(Hydrodynamics, VectorFormsEqualTheMatrixForms) {
  const VehicleDef v = test::deepleng();
  const Weights w = weight_and_buoyancy(v, 1028, 9.81);
  Mat6 M = Mat6::Random();
  M = (M + M.transpose()).eval();
  DampingDef d = v.damping;
  d.linear += 0.1 * Mat6::Random();  // off-diagonal entries too
  d.quadratic += 0.1 * Mat6::Random();
  for (int k = 0; k < 50; ++k) {
    const Vec6 nu = Vec6::Random();
    EXPECT_LT((coriolis_times(M, nu) - coriolis_from_mass(M, nu) * nu).norm(), 1e-12 * (1 + (M * nu).norm()));
    for (ForwardSpeedTerm t : {ForwardSpeedTerm::kSigned, ForwardSpeedTerm::kAbsolute}) {
      d.forward_speed_term = t;
      EXPECT_LT((damping_times(d, nu) - damping(d, nu) * nu).norm(), 1e-10);
    }
    const double phi = 1.5 * nu(3), theta = 1.5 * nu(4);
    const Vec6 g = restoring(v.r_BoG_B, v.r_BoB_B, w.weight, 0.97 * w.buoyancy, phi, theta);
    EXPECT_LT((restoring_from_down(v.r_BoG_B, v.r_BoB_B, w.weight, 0.97 * w.buoyancy, down_from_euler(phi, theta)) - g)
                  .norm(), 1e-9);
  }
}

TEST(Hydrodynamics, HydroWrenchVanishesWhenDriftingWithTheCurrent) {
  const HydroModel m = make_hydro_model(test::deepleng(), 1028, 9.81);
  HydroInputs in;
  in.nu << 0.3, -0.2, 0.1, 0, 0, 0;
  in.nu_c = in.nu;
  EXPECT_LT(hydro_wrench(m, in).norm(), 1e-12);
}

TEST(Hydrodynamics, PlanarSubModelUsesUVRRowsAndColumns) {
  const HydroModel m = make_hydro_model(test::deepleng(), 1028, 9.81);
  Vec6 tau;
  tau << 10, 5, 99, 99, 99, 2;  // heave, roll, pitch entries must be ignored
  const Vec6 a = body_acceleration_planar(m, tau);
  const Mat6 M = m.M_RB + m.M_A;
  // DeepLeng's {u, v, r} block is diagonal: m + X_udot, m + Y_vdot, I_z + N_rdot.
  EXPECT_NEAR(a(0), 10.0 / M(0, 0), 1e-14);
  EXPECT_NEAR(a(1), 5.0 / M(1, 1), 1e-14);
  EXPECT_NEAR(a(5), 2.0 / M(5, 5), 1e-14);
  EXPECT_EQ(a(2), 0.0);
  EXPECT_EQ(a(3), 0.0);
}
