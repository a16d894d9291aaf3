// The thrusters' impulse and energy (state.h thrust_impulse / thrust_energy) against answers
// computed from the trajectory alone: with a constant thrust F along a straight path the work
// through the water is F times the distance travelled through the water, Δx − v_c Δt, and the
// impulse is |F| Δt.
#include <gtest/gtest.h>

#include <cmath>

#include "docksim/kinematics.h"
#include "docksim/simulator.h"
#include "support/test_vehicles.h"

using namespace docksim;

namespace {

struct Case {
  Mode mode;
  Vec3 current_W;
};

class ThrustEnergy : public ::testing::TestWithParam<Case> {};

// DeepLeng at full surge thrust, heading 0.7 rad, starting at the water's velocity (so it moves
// through the water in pure surge and stays on a straight line). The zero-order rotor holds a
// constant thrust F from t = 0 (the command's jump at the first substep included); the thrust
// work from the start, and between two later steps, must be F · R_BW (Δp_W − v_c Δt), from
// positions only.
TEST_P(ThrustEnergy, ConstantThrustWorkIsForceTimesDistanceThroughTheWater) {
  VehicleDef v = test::deepleng();
  if (GetParam().mode == Mode::kSixDof) v.r_BoG_B = v.r_BoB_B = Vec3::Zero();
  CurrentDef c;
  if (GetParam().current_W.norm() > 0) {
    c.type = CurrentType::kConstant;
    c.velocity_W = GetParam().current_W;
  }
  SimDef sim_def;
  sim_def.mode = GetParam().mode;
  sim_def.control_step = 0.5;
  sim_def.physics_step = 0.01;
  Simulator sim(compile_model(v, c, sim_def));
  Vec6 eta0 = Vec6::Zero(), nu0 = Vec6::Zero();
  eta0 << 0, 0, 2, 0, 0, 0.7;
  const Eigen::Matrix3d R_WB = Eigen::AngleAxisd(0.7, Vec3::UnitZ()).toRotationMatrix();
  nu0.head<3>() = R_WB.transpose() * GetParam().current_W;
  State s = sim.reset(eta0, nu0, 1);
  const std::vector<double> cmd = {1, 0, 0, 0, 0};
  const Vec3 p0 = s.body.p_W;
  for (int k = 0; k < 2; ++k) sim.step(s, cmd);
  const Vec3 p1 = s.body.p_W;
  const double t1 = s.t, E1 = s.thrust_energy, I1 = s.thrust_impulse;
  const Vec3 F_B = s.tau_thrust_B.head<3>();
  const double from_start = F_B.dot(R_WB.transpose() * (p1 - p0 - GetParam().current_W * t1));
  EXPECT_GT(from_start, 1.0);
  EXPECT_NEAR(E1, from_start, 1e-9 * from_start);
  for (int k = 0; k < 40; ++k) sim.step(s, cmd);
  const Vec3 through_water_W = s.body.p_W - p1 - GetParam().current_W * (s.t - t1);
  const double expected = F_B.dot(R_WB.transpose() * through_water_W);
  EXPECT_GT(through_water_W.norm(), 10.0) << "it went somewhere";
  EXPECT_NEAR(s.thrust_energy - E1, expected, 1e-9 * std::abs(expected));
  EXPECT_NEAR(s.thrust_impulse - I1, 0.00262 * 150 * 150 * (s.t - t1), 1e-9);  // one thruster at full rpm
  EXPECT_NEAR(eta(s)(5), 0.7, 1e-9) << "the path stayed straight";
}

INSTANTIATE_TEST_SUITE_P(Cases, ThrustEnergy,
                         ::testing::Values(Case{Mode::kPlanar, Vec3::Zero()}, Case{Mode::kPlanar, Vec3(0.3, -0.2, 0)},
                                           Case{Mode::kSixDof, Vec3(0.3, -0.2, 0)}),
                         [](const auto& info) {
                           return std::string(info.param.mode == Mode::kPlanar ? "Planar" : "SixDof") +
                                  (info.param.current_W.norm() > 0 ? "InACurrent" : "StillWater");
                         });

// Braking: thrust against the motion through the water does negative work.
TEST(ThrustEnergy, ThrustAgainstTheMotionDoesNegativeWork) {
  SimDef sim_def;
  sim_def.control_step = 0.5;
  sim_def.physics_step = 0.01;
  Simulator sim(compile_model(test::deepleng(), {}, sim_def));
  Vec6 nu0 = Vec6::Zero();
  nu0(0) = 1.0;
  Vec6 eta0 = Vec6::Zero();
  eta0(2) = 2;
  State s = sim.reset(eta0, nu0, 1);
  for (int k = 0; k < 2; ++k) sim.step(s, std::vector<double>{-1, 0, 0, 0, 0});
  EXPECT_LT(s.thrust_energy, 0.0);
  EXPECT_GT(s.thrust_impulse, 0.0);
}

}  // namespace
