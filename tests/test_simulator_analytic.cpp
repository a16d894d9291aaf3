// The Bullet path against exact answers: terminal velocity, the rotor exponential, rest,
// drifting with the current, the metacentric roll period, planar constraints, divergence.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "docksim/kinematics.h"
#include "docksim/simulator.h"
#include "support/test_vehicles.h"

using namespace docksim;

namespace {

std::shared_ptr<const Model> make(const VehicleDef& v, Mode mode, CurrentDef current = {}, double control = 0.5,
                                  double physics = 0.01) {
  SimDef sim;
  sim.mode = mode;
  sim.control_step = control;
  sim.physics_step = physics;
  return compile_model(v, current, sim);
}

Vec6 pose(double x, double y, double z, double phi, double theta, double psi) {
  Vec6 e;
  e << x, y, z, phi, theta, psi;
  return e;
}

}  // namespace

class SteadySurge : public ::testing::TestWithParam<Mode> {};

// In 6 DOF DeepLeng's CG below the origin couples surge acceleration into pitch and the Munk
// moment (Z_wdot - X_udot) u w then makes pitch unstable at speed (real physics of this
// finless model, also in the reference integrator); with r_g = r_b = 0 pure surge stays pure.
TEST_P(SteadySurge, FullThrustReachesTheDampingBalance) {
  VehicleDef v = test::deepleng();
  if (GetParam() == Mode::kSixDof) v.r_BoG_B = v.r_BoB_B = Vec3::Zero();
  Simulator sim(make(v, GetParam()));
  State s = sim.reset(pose(0, 0, 2, 0, 0, 0), Vec6::Zero(), 1);
  const std::vector<double> cmd = {1, 0, 0, 0, 0};
  for (int k = 0; k < 240; ++k) sim.step(s, cmd);
  const double u_exact = steady_surge_speed(v, 0.00262 * 150 * 150);  // 1.29179 m/s
  EXPECT_NEAR(nu(sim.model(), s)(0), u_exact, 1e-9);
  EXPECT_NEAR(u_exact, 1.2918, 1e-4);
  EXPECT_NEAR(eta(s)(1), 0.0, 1e-9);
  EXPECT_NEAR(eta(s)(5), 0.0, 1e-9);
}
INSTANTIATE_TEST_SUITE_P(Modes, SteadySurge, ::testing::Values(Mode::kPlanar, Mode::kSixDof),
                         [](const auto& info) { return std::string(to_string(info.param)) == "6dof" ? "SixDof" : "Planar"; });

TEST(SimulatorAnalytic, FirstOrderRotorFollowsTheExponential) {
  VehicleDef v = test::deepleng();
  for (auto& t : v.thrusters) t.dynamics = {RotorDynamicsType::kFirstOrder, 0.4, 0, 0};
  Simulator sim(make(v, Mode::kPlanar));
  State s = sim.reset(pose(0, 0, 2, 0, 0, 0), Vec6::Zero(), 1);
  const std::vector<double> cmd = {1, -0.5, 0, 0, 0};
  for (int k = 1; k <= 10; ++k) {
    sim.step(s, cmd);
    EXPECT_NEAR(s.rpm[0], 150.0 * (1 - std::exp(-s.t / 0.4)), 1e-9);
    EXPECT_NEAR(s.rpm[1], -75.0 * (1 - std::exp(-s.t / 0.4)), 1e-9);
  }
}

TEST(SimulatorAnalytic, NeutrallyBuoyantBodyAtRestStaysAtRest) {
  Simulator sim(make(test::deepleng(), Mode::kSixDof));
  const Vec6 e0 = pose(1, -2, 5, 0, 0, 0.7);
  State s = sim.reset(e0, Vec6::Zero(), 1);
  const std::vector<double> zero(5, 0.0);
  for (int k = 0; k < 120; ++k) sim.step(s, zero);
  EXPECT_LT((eta(s) - e0).norm(), 1e-12);
  EXPECT_LT(nu(sim.model(), s).norm(), 1e-12);
}

TEST(SimulatorAnalytic, BodyMovingWithTheCurrentFeelsNoDrag) {
  CurrentDef c;
  c.type = CurrentType::kConstant;
  c.velocity_W = Vec3(0.3, 0.2, 0.05);
  for (Mode mode : {Mode::kSixDof, Mode::kPlanar}) {
    if (mode == Mode::kPlanar) c.velocity_W.z() = 0.0;
    Simulator sim(make(test::deepleng(), mode, c));
    const Vec6 e0 = pose(0, 0, 2, 0, 0, 0.7);
    const Mat3 R = quat_from_euler(0, 0, 0.7).toRotationMatrix();
    Vec6 nu0 = Vec6::Zero();
    nu0.head<3>() = R.transpose() * c.velocity_W;
    State s = sim.reset(e0, nu0, 1);
    const std::vector<double> zero(5, 0.0);
    for (int k = 0; k < 120; ++k) sim.step(s, zero);
    EXPECT_LT((eta(s).head<3>() - (e0.head<3>() + 60.0 * c.velocity_W)).norm(), 1e-9) << to_string(mode);
    EXPECT_LT((nu(sim.model(), s) - nu0).norm(), 1e-12) << to_string(mode);
    EXPECT_NEAR(eta(s)(5), 0.7, 1e-12);
  }
}

// Small roll oscillation of an undamped body about its origin, CG below CB. Linearised, the
// sway-roll coupling of M_RB (-m z_g) gives (m + Y_vdot) v_dot = m z_g p_dot, so
//   (I_xx,o + K_pdot - (m z_g)^2 / (m + Y_vdot)) phi_ddot + W (z_g - z_b) phi = 0.
TEST(SimulatorAnalytic, RollOscillatesWithTheMetacentricPeriod) {
  const VehicleDef v = test::vehicle_from_yaml("undamped.yaml", test::kUndampedTorpedo);
  const double m = v.mass, zg = v.r_BoG_B.z(), zb = v.r_BoB_B.z(), W = m * 9.81;
  const double I_eff = v.inertia_G(0, 0) + m * zg * zg + v.added_mass(3, 3) - (m * zg) * (m * zg) / (m + v.added_mass(1, 1));
  const double period = 2 * std::numbers::pi * std::sqrt(I_eff / (W * (zg - zb)));
  Simulator sim(make(v, Mode::kSixDof, {}, 0.02, 0.01));
  const double phi0 = 0.02;
  State s = sim.reset(pose(0, 0, 5, phi0, 0, 0), Vec6::Zero(), 1);
  std::vector<double> crossings;  // downward zero crossings of roll
  double prev = phi0, prev_t = 0, peak = 0;
  const std::vector<double> zero(1, 0.0);
  while (s.t < 12 * period) {
    sim.step(s, zero);
    const double phi = eta(s)(3);
    if (prev > 0 && phi <= 0) crossings.push_back(prev_t + (s.t - prev_t) * prev / (prev - phi));
    peak = std::max(peak, std::fabs(phi));
    prev = phi;
    prev_t = s.t;
  }
  ASSERT_GE(crossings.size(), 10u);
  const double measured = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  EXPECT_NEAR(measured / period, 1.0, 2e-3) << "measured " << measured << " s, theory " << period << " s";
  EXPECT_NEAR(peak, phi0, 0.01 * phi0);  // undamped: the amplitude is kept
}

TEST(SimulatorAnalytic, RestoringMomentRightsTheDampedVehicle) {
  Simulator sim(make(test::deepleng(), Mode::kSixDof));
  State s = sim.reset(pose(0, 0, 2, 0.3, 0.1, 0), Vec6::Zero(), 1);
  const std::vector<double> zero(5, 0.0);
  for (int k = 0; k < 240; ++k) sim.step(s, zero);
  EXPECT_LT(std::fabs(eta(s)(3)), 1e-3);
  EXPECT_LT(std::fabs(eta(s)(4)), 1e-3);
}

TEST(SimulatorAnalytic, PlanarModeKeepsDepthRollAndPitchExactly) {
  Simulator sim(make(test::deepleng(), Mode::kPlanar));
  State s = sim.reset(pose(0, 0, 2, 0.4, 0.2, 0), Vec6::Zero(), 1);  // roll/pitch dropped
  const std::vector<double> cmd = {1, -1, 1, 1, 1};                           // vertical thrust ignored
  for (int k = 0; k < 120; ++k) sim.step(s, cmd);
  EXPECT_EQ(eta(s)(2), 2.0);
  EXPECT_EQ(eta(s)(3), 0.0);
  EXPECT_EQ(eta(s)(4), 0.0);
  EXPECT_EQ(nu(sim.model(), s)(2), 0.0);
  EXPECT_GT(std::fabs(eta(s)(5)), 1.0);  // it did turn
}

TEST(SimulatorAnalytic, BadCommandsAreRejected) {
  Simulator sim(make(test::deepleng(), Mode::kPlanar));
  State s = sim.reset(pose(0, 0, 2, 0, 0, 0), Vec6::Zero(), 1);
  std::vector<double> cmd = {NAN, 0, 0, 0, 0};
  EXPECT_THROW(sim.step(s, cmd), std::invalid_argument);
  std::vector<double> short_cmd = {0, 0};
  EXPECT_THROW(sim.step(s, short_cmd), std::invalid_argument);
  std::vector<double> big = {5, -5, 0, 0, 0};  // clipped, not rejected
  sim.step(s, big);
  EXPECT_EQ(s.commands[0], 1.0);
  EXPECT_EQ(s.commands[1], -1.0);
}

// UUV Simulator's signed forward-speed term with DeepLeng's numbers runs away in reverse
// (facts.md). The simulator must notice, stop, and keep a finite state.
TEST(SimulatorAnalytic, RunawayStateIsReportedNotPropagated) {
  VehicleDef v = test::deepleng();
  v.damping.forward_speed_term = ForwardSpeedTerm::kSigned;
  Simulator sim(make(v, Mode::kPlanar));
  State s = sim.reset(pose(0, 0, 2, 0, 0, 0), Vec6::Zero(), 1);
  const std::vector<double> reverse = {-1, 0, 0, 0, 0};
  double u_at_5s = 0;
  for (int k = 0; k < 400 && s.status == SimStatus::kOk; ++k) {
    sim.step(s, reverse);
    if (k == 9) u_at_5s = nu(sim.model(), s)(0);
  }
  EXPECT_LT(u_at_5s, -3.0);  // facts.md: an independent integration reaches -3.9 m/s after 5 s
  EXPECT_EQ(s.status, SimStatus::kDiverged);
  EXPECT_NE(s.warning.find("diverged"), std::string::npos);
  EXPECT_TRUE(eta(s).allFinite());
}
