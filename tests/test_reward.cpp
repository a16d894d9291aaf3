// Rewards and the docking region at hand-computed states (facts.md weights).
#include <gtest/gtest.h>

#include <cmath>

#include "docksim/reward.h"
#include "docksim/station.h"

using namespace docksim;

namespace {

const double kT = std::tan(0.4), kTz = std::tan(0.3);

struct Case {
  Vec3 nose;
  double yaw = 0, pitch = 0;
  std::vector<double> n = {0, 0, 0};
  bool success = false, left = false;
  Mode mode = Mode::kPlanar;
};

double eval(const RewardDef& def, const Case& c, std::vector<RewardTerm>* out = nullptr) {
  DockingDef d;  // paper geometry: goal at the origin
  RewardInputs in;
  in.nose_rel_S = c.nose;
  in.yaw = c.yaw;
  in.pitch = c.pitch;
  in.n_norm = c.n;
  std::vector<double> thrust(c.n.size());
  for (std::size_t i = 0; i < c.n.size(); ++i) thrust[i] = 0.00262 * 150 * 150 * c.n[i] * std::fabs(c.n[i]);
  in.thrust = thrust;
  in.inside_region = in_docking_region(d, c.nose, c.mode);
  in.success = c.success;
  in.left_workspace = c.left;
  in.mode = c.mode;
  auto terms = reward_terms(def, c.mode);
  const double r = reward(def, in, terms);
  double sum = 0;
  for (const auto& t : terms) sum += t.value;
  EXPECT_DOUBLE_EQ(sum, r) << "terms add up to the reward";
  if (out) *out = terms;
  return r;
}

RewardDef continuous() { return RewardDef{}; }

}  // namespace

TEST(Region, TriangleMembershipOnTheBoundary) {
  DockingDef d;
  EXPECT_TRUE(in_docking_region(d, Vec3(-2, 2 * kT, 0), Mode::kPlanar));          // on the edge
  EXPECT_FALSE(in_docking_region(d, Vec3(-2, 2 * kT + 1e-9, 0), Mode::kPlanar));  // just outside
  EXPECT_TRUE(in_docking_region(d, Vec3(0, 0, 0), Mode::kPlanar));                // the apex
  EXPECT_FALSE(in_docking_region(d, Vec3(1e-9, 0, 0), Mode::kPlanar));            // behind the goal
  EXPECT_TRUE(in_docking_region(d, Vec3(-3.5, 0, 0), Mode::kPlanar));             // far end
  EXPECT_FALSE(in_docking_region(d, Vec3(-3.5 - 1e-9, 0, 0), Mode::kPlanar));
  EXPECT_TRUE(in_docking_region(d, Vec3(-3.5, -3.5 * kT, 0), Mode::kPlanar));     // far corner
  EXPECT_TRUE(in_docking_region(d, Vec3(-1, 0, 5), Mode::kPlanar));               // z ignored in 2D
}

TEST(Region, PyramidMembershipOnTheBoundary) {
  DockingDef d;
  EXPECT_TRUE(in_docking_region(d, Vec3(-2, 0, 2 * kTz), Mode::kSixDof));
  EXPECT_FALSE(in_docking_region(d, Vec3(-2, 0, 2 * kTz + 1e-9), Mode::kSixDof));
  EXPECT_TRUE(in_docking_region(d, Vec3(-2, -2 * kT, -2 * kTz), Mode::kSixDof));
  EXPECT_FALSE(in_docking_region(d, Vec3(-1, 0, 5), Mode::kSixDof));
}

TEST(Region, SuccessBox) {
  DockingDef d;
  EXPECT_TRUE(in_success_pose(d, Vec3(-1.0, 0.0, 0), 0.3, 0, Mode::kPlanar));   // every bound inclusive
  EXPECT_TRUE(in_success_pose(d, Vec3(0.0, 0.0, 0), -0.3, 0, Mode::kPlanar));
  EXPECT_FALSE(in_success_pose(d, Vec3(-1.0 - 1e-9, 0.0, 0), 0, 0, Mode::kPlanar));
  EXPECT_FALSE(in_success_pose(d, Vec3(-0.5, 0.0, 0), 0.3 + 1e-9, 0, Mode::kPlanar));
  EXPECT_FALSE(in_success_pose(d, Vec3(-0.5, 0.3, 0), 0, 0, Mode::kPlanar));   // |y| <= 0.5 tan .4 fails: outside triangle
  EXPECT_TRUE(in_success_pose(d, Vec3(-0.9, 0.3, 0), 0, 0, Mode::kPlanar));
  EXPECT_TRUE(in_success_pose(d, Vec3(-0.9, 0.0, 0.2), 0, 0.3, Mode::kSixDof));
  EXPECT_FALSE(in_success_pose(d, Vec3(-0.9, 0.0, 0.2), 0, 0.31, Mode::kSixDof));  // pitch
  EXPECT_TRUE(in_success_pose(d, Vec3(-0.9, 0.0, 0.27), 0, 0, Mode::kSixDof));   // 0.9 tan .3 = 0.2786: inside
  EXPECT_FALSE(in_success_pose(d, Vec3(-0.9, 0.0, 0.28), 0, 0, Mode::kSixDof));  // outside the pyramid
}

TEST(RewardContinuous, OutsideTheTriangle) {
  // d = |(-5, 3)| = 5.8310, w_d = 30, thrust 2*1 + 5*0.5 + 5*0.5 = 7
  EXPECT_NEAR(eval(continuous(), {Vec3(-5, 3, 0), 0.4, 0, {1, 0.5, -0.5}}), -30 * std::sqrt(34.0) - 7, 1e-12);
}

TEST(RewardContinuous, InsideTheTriangle) {
  // d = |(-2, 0.5)|, w_d = 5, thrust 2*0.5, align -1.2*0.5 - 1.3*0.1
  EXPECT_NEAR(eval(continuous(), {Vec3(-2, 0.5, 0), 0.1, 0, {0.5, 0, 0}}),
              -5 * std::sqrt(4.25) - 1.0 - 0.6 - 0.13, 1e-12);
}

TEST(RewardContinuous, OnTheEdgeCountsInside) {
  const double y = 2 * kT, d = std::hypot(2.0, y);
  EXPECT_NEAR(eval(continuous(), {Vec3(-2, y, 0), -0.2, 0, {0, 0, 0}}), -5 * d - 1.2 * y - 1.3 * 0.2, 1e-12);
  EXPECT_NEAR(eval(continuous(), {Vec3(-2, y + 1e-6, 0), -0.2, 0, {0, 0, 0}}), -30 * std::hypot(2.0, y + 1e-6), 1e-9);
}

TEST(RewardContinuous, BehindTheStationIsOutside) {
  EXPECT_NEAR(eval(continuous(), {Vec3(3, 0, 0), 3.0, 0, {0, 1, 1}}), -30 * 3 - 10, 1e-12);
}

TEST(RewardContinuous, YawErrorWrapsAroundPi) {
  // yaw 2*pi - 0.1 is 0.1 away from the goal heading
  EXPECT_NEAR(eval(continuous(), {Vec3(-1, 0, 0), 2 * M_PI - 0.1, 0, {0, 0, 0}}), -5 * 1 - 1.3 * 0.1, 1e-12);
}

TEST(RewardContinuous, SuccessStepAddsTheGoalReward) {
  std::vector<RewardTerm> terms;
  const double r = eval(continuous(), {Vec3(-0.5, 0.05, 0), 0.2, 0, {0.3, 0, 0}, true}, &terms);
  EXPECT_NEAR(r, 15000 - 5 * std::hypot(0.5, 0.05) - 0.6 - 1.2 * 0.05 - 1.3 * 0.2, 1e-9);
  EXPECT_EQ(terms[4].name, "r_goal");
  EXPECT_EQ(terms[4].value, 15000);
}

TEST(RewardContinuous, ViolationReplacesTheStepReward) {
  std::vector<RewardTerm> terms;
  EXPECT_EQ(eval(continuous(), {Vec3(-9.1, 3, 0), 1, 0, {1, 1, 1}, false, true}, &terms), -25000.0);
  EXPECT_EQ(terms.back().name, "r_violation");
}

TEST(RewardContinuous, SixDofAddsDepthAndPitchInsideThePyramid) {
  RewardDef def;
  def.w_thrust = {2, 5, 5, 5, 5};
  const Vec3 nose(-3, 0.4, 0.5);  // |z| <= 3 tan .3 = 0.928: inside
  const double d = nose.norm();
  EXPECT_NEAR(eval(def, {nose, 0.1, -0.2, {0, 0, 0, 0.5, -0.5}, false, false, Mode::kSixDof}),
              -5 * d - 5 - 1.2 * 0.4 - 1.3 * 0.1 - 1.2 * 0.5 - 1.3 * 0.2, 1e-12);
  const Vec3 above(-3, 0.4, 1.0);  // outside the pyramid in z: w_d 30, no align terms
  EXPECT_NEAR(eval(def, {above, 0.1, -0.2, {0, 0, 0, 0, 0}, false, false, Mode::kSixDof}), -30 * above.norm(), 1e-12);
}

TEST(RewardDistance, OnlyTheWeightedDistance) {
  RewardDef def;
  def.type = RewardType::kDistance;
  def.w_distance = 2.0;
  EXPECT_NEAR(eval(def, {Vec3(-2, 0.5, 0), 0.3, 0, {1, 1, 1}}), -2 * std::sqrt(4.25), 1e-12);
  EXPECT_NEAR(eval(def, {Vec3(-0.5, 0, 0), 0, 0, {1, 1, 1}, true}), -1.0 + 15000, 1e-12);
  EXPECT_EQ(eval(def, {Vec3(-0.5, 0, 0), 0, 0, {1, 1, 1}, false, true}), -25000.0);
}

TEST(RewardAnderlini, StepDockedAndViolation) {
  RewardDef def;
  def.type = RewardType::kAnderlini;
  DockingDef d;
  RewardInputs in;
  in.nose_rel_S = Vec3(-2, 1, 0);
  in.yaw = 0.5;
  in.nu << 0.6, 0.1, 0, 0, 0, 0.05;
  std::vector<double> n = {1, 0, 0}, T = {58.95, 10, -10};
  in.n_norm = n;
  in.thrust = T;
  auto terms = reward_terms(def, Mode::kPlanar);
  const double pose = -(0.4 * 4 + 1.2 * 1 + 0.4 * 0.25);
  const double speed = -0.5 * std::hypot(0.6, 0.1) / 5.0;
  const double thrust = -0.05 * (58.95 * 58.95 + 100 + 100);
  EXPECT_NEAR(reward(def, in, terms), pose + speed + thrust, 1e-9);
  in.success = true;
  in.nose_rel_S = Vec3(-0.1, 0.05, 0);  // |.|^2 = 0.0125 < 0.05: the speed term uses 0.05
  const double pose2 = -(0.4 * 0.01 + 1.2 * 0.0025 + 0.4 * 0.25);
  const double speed2 = -0.5 * std::hypot(0.6, 0.1) / 0.05;
  const double docked = 10000 + 10000 / 0.01 + 1000 / 0.01 + 1000 / 0.01 + 500 / 0.01 + 500 / 0.01;  // r^2 = 0.0025 < 0.01
  EXPECT_NEAR(reward(def, in, terms), pose2 + speed2 + thrust + docked, 1e-6);
  in.success = false;
  in.left_workspace = true;
  EXPECT_EQ(reward(def, in, terms), -20000.0);
}

// The docking-axis potential at hand-computed points: -weight * the angle off the axis seen from the goal.
TEST(Shaping, DockingAxisPotentialAtHandComputedPoints) {
  ShapingDef s;
  EXPECT_EQ(shaping_potential(s, Vec3(-1, 1, 0), Mode::kPlanar), 0.0) << "no shaping, no potential";
  s.type = ShapingType::kDockingAxis;
  s.weight = 100.0;
  EXPECT_DOUBLE_EQ(shaping_potential(s, Vec3(-5, 0, 0), Mode::kPlanar), 0.0);                 // on the axis
  EXPECT_DOUBLE_EQ(shaping_potential(s, Vec3(-1, 1, 0), Mode::kPlanar), -25.0 * M_PI);        // 45 deg
  EXPECT_DOUBLE_EQ(shaping_potential(s, Vec3(-1, -1, 7), Mode::kPlanar), -25.0 * M_PI);       // z ignored in 2D
  EXPECT_DOUBLE_EQ(shaping_potential(s, Vec3(0, 0.3, 0), Mode::kPlanar), -50.0 * M_PI);       // level with the goal
  EXPECT_DOUBLE_EQ(shaping_potential(s, Vec3(2, 1e-12, 0), Mode::kPlanar), -100.0 * std::atan2(1e-12, -2.0));
  EXPECT_NEAR(shaping_potential(s, Vec3(2, 0, 0), Mode::kPlanar), -100.0 * M_PI, 1e-12);     // behind
  EXPECT_DOUBLE_EQ(shaping_potential(s, Vec3(-4, 0, 3), Mode::kSixDof), -100.0 * std::atan2(3.0, 4.0));
  EXPECT_DOUBLE_EQ(shaping_potential(s, Vec3(-4, 3, 0), Mode::kSixDof), -100.0 * std::atan2(3.0, 4.0));
  // F = gamma Phi' - Phi, Phi' = 0 at a terminal state.
  EXPECT_DOUBLE_EQ(shaping_reward(s, -10.0, -4.0, false), 0.99 * -4.0 + 10.0);
  EXPECT_DOUBLE_EQ(shaping_reward(s, -10.0, -4.0, true), 10.0);
}

TEST(Shaping, IsOneMoreTermOfEveryRewardType) {
  for (RewardType t : {RewardType::kContinuous, RewardType::kAnderlini, RewardType::kDistance})
    for (Mode m : {Mode::kPlanar, Mode::kSixDof}) {
      RewardDef def;
      def.type = t;
      const auto plain = reward_term_names(def, m);
      def.shaping.type = ShapingType::kDockingAxis;
      def.shaping.weight = 10;
      const auto shaped = reward_term_names(def, m);
      ASSERT_EQ(shaped.size(), plain.size() + 1);
      EXPECT_EQ(shaped.back(), "r_shaping");
      Case c;
      c.nose = Vec3(-2, 0.5, 0.1);
      c.mode = m;
      if (m == Mode::kSixDof) c.n = {0, 0, 0, 0, 0};
      def.shaping.type = ShapingType::kNone;
      const double r0 = eval(def, c);
      def.shaping.type = ShapingType::kDockingAxis;
      DockingDef d;
      RewardInputs in;
      in.nose_rel_S = c.nose;
      in.n_norm = c.n;
      std::vector<double> thrust(c.n.size(), 0.0);
      in.thrust = thrust;
      in.inside_region = in_docking_region(d, c.nose, m);
      in.mode = m;
      in.shaping = -3.25;
      auto terms = reward_terms(def, m);
      EXPECT_DOUBLE_EQ(reward(def, in, terms), r0 - 3.25) << to_string(t);
      EXPECT_EQ(terms.back().value, -3.25);
    }
}
