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

TEST(Thrusters, StageClipsCommandsAndSumsTheWrench) {
  VehicleDef v = test::deepleng();
  auto A = thrust_allocation(v);
  std::vector<double> cmd = {2.0, 1.0, -1.0, 0.0, 0.0}, rpm(5, 0.0), thrust(5, 0.0);
  Vec6 tau = thruster_stage(v, A, cmd, rpm, thrust, 0.01);
  EXPECT_EQ(rpm[0], 150.0);  // clipped to +1
  EXPECT_NEAR(tau(0), 58.95, 1e-12);
  EXPECT_NEAR(tau(1), 0.0, 1e-12);
  EXPECT_NEAR(tau(5), 58.95 * (-0.857) - 58.95 * 0.998, 1e-12);
}
