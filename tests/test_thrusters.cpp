#include <gtest/gtest.h>

#include <cmath>

#include "docksim/thrusters.h"
#include "support/test_vehicles.h"

using namespace docksim;

TEST(Thrusters, FirstOrderRotorIsTheExactExponential) {
  RotorDynamicsDef d{RotorDynamicsType::kFirstOrder, 0.3, 0, 0};
  for (double dt : {0.001, 0.01, 0.1}) {
    double n = 0.0;
    const int steps = static_cast<int>(std::lround(1.0 / dt));
    for (int k = 0; k < steps; ++k) n = rotor_step(d, n, 150.0, dt);
    EXPECT_NEAR(n, 150.0 * (1.0 - std::exp(-1.0 / 0.3)), 1e-10) << "dt " << dt;
  }
}

TEST(Thrusters, YoergerSettlesWhereInputBalancesDecay) {
  RotorDynamicsDef d{RotorDynamicsType::kYoerger, 0.0, 2.0, 0.01};
  double n = 0.0;
  for (int k = 0; k < 20000; ++k) n = rotor_step(d, n, 100.0, 0.01);
  EXPECT_NEAR(n, std::sqrt(2.0 * 100.0 / 0.01), 1e-6);  // alpha n_cmd = beta n |n|
  for (int k = 0; k < 20000; ++k) n = rotor_step(d, n, -100.0, 0.01);
  EXPECT_NEAR(n, -std::sqrt(2.0 * 100.0 / 0.01), 1e-6);
}

TEST(Thrusters, ThrustCurveAndClamp) {
  VehicleDef v = test::deepleng();
  EXPECT_NEAR(thrust_from_rpm(v.thrusters[0], 150.0), 58.95, 1e-12);
  EXPECT_NEAR(thrust_from_rpm(v.thrusters[0], -100.0), -26.2, 1e-12);
  v.thrusters[0].max_thrust = 40.0;
  EXPECT_EQ(thrust_from_rpm(v.thrusters[0], 150.0), 40.0);
  EXPECT_EQ(thrust_from_rpm(v.thrusters[0], -150.0), -40.0);
}

// The inverse law (the baseline's allocation uses it): k = 58.95 / 150^2 N/rpm^2, max 150 rpm.
TEST(Thrusters, PeakThrustAndTheInverseLaw) {
  VehicleDef v = test::deepleng();
  ThrusterDef t = v.thrusters[0];
  EXPECT_NEAR(peak_thrust(t), 58.95, 1e-12);
  EXPECT_NEAR(command_for_thrust(t, 26.2), 100.0 / 150.0, 1e-12);   // 26.2 N at 100 rpm
  EXPECT_NEAR(command_for_thrust(t, -26.2), -100.0 / 150.0, 1e-12);
  EXPECT_EQ(command_for_thrust(t, 0.0), 0.0);
  EXPECT_EQ(command_for_thrust(t, 1e6), 1.0);    // beyond the peak: full command
  EXPECT_EQ(command_for_thrust(t, -1e6), -1.0);
  for (double c : {-0.9, -0.3, 0.05, 0.5, 1.0})  // command -> thrust -> command
    EXPECT_NEAR(command_for_thrust(t, thrust_from_rpm(t, c * t.max_rpm)), c, 1e-12) << c;
  t.max_thrust = 40.0;  // the clamp bites first: peak 40 N at sqrt(40 / k) rpm
  EXPECT_EQ(peak_thrust(t), 40.0);
  EXPECT_NEAR(command_for_thrust(t, 100.0), std::sqrt(40.0 / t.thrust_coefficient) / 150.0, 1e-12);
}

TEST(Thrusters, StageClipsCommandsAndSumsTheWrench) {
  VehicleDef v = test::deepleng();
  auto A = thrust_allocation(v);
  std::vector<double> cmd = {2.0, 1.0, -1.0, 0.0, 0.0}, rpm(5, 0.0), thrust(5, 0.0);
  Vec6 tau = thruster_stage(v.thrusters, A, cmd, rpm, thrust, 0.01);
  EXPECT_EQ(rpm[0], 150.0);  // clipped to +1
  EXPECT_NEAR(tau(0), 58.95, 1e-12);
  EXPECT_NEAR(tau(1), 0.0, 1e-12);
  EXPECT_NEAR(tau(5), 58.95 * (-0.857) - 58.95 * 0.998, 1e-12);
}
