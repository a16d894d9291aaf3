// The start-distance curriculum's environment side (Env::set_start_scale): DockingEnv draws the
// scenario's start and moves its body origin toward the goal by the factor, bearing and heading
// kept; a moved start whose hull cuts a solid is drawn again; environments without a start
// distance refuse any factor but 1.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "docksim/env.h"
#include "docksim/hull_placement.h"
#include "docksim/kinematics.h"
#include "docksim/scenario.h"
#include "docksim/station.h"
#include "support/test_scenarios.h"

using namespace docksim;

namespace {

std::shared_ptr<const ScenarioDef> paper_2d() {
  static auto s = std::make_shared<const ScenarioDef>(load_scenario(test::source_path("scenarios/paper-2d.yaml")));
  return s;
}

Vec3 origin_rel_goal(const DockingEnv& env) {
  const StationFrame frame = station_frame(env.scenario().station);
  return frame.to_station(env.state().body.p_W) - env.scenario().station.docking.goal_S;
}

TEST(StartScale, StartsMoveTowardTheGoalOrAreDrawnAgainIfTheHullWouldCutTheStation) {
  DockingEnv scaled(paper_2d()), plain(paper_2d());
  const HullPlacement placement(*paper_2d());
  const StationFrame frame = station_frame(paper_2d()->station);
  const Vec3 goal = paper_2d()->station.docking.goal_S;
  for (const double f : {0.6, 0.15}) {
    ASSERT_TRUE(scaled.set_start_scale(f));
    int moved = 0, redrawn = 0;
    for (std::uint64_t seed = 0; seed < 40; ++seed) {
      scaled.reset(seed);
      plain.reset(seed);
      const Vec3 a = origin_rel_goal(scaled), b = origin_rel_goal(plain);
      const double yaw_a = euler_from_quat(scaled.state().body.q_WB).z(), yaw_b = euler_from_quat(plain.state().body.q_WB).z();
      // Wherever it came from, the start is clear of the station and no farther than f times the band.
      EXPECT_FALSE(placement.solid_at(scaled.state().body.p_W, scaled.state().body.q_WB)) << "seed " << seed;
      EXPECT_LE(a.head<2>().cwiseAbs().maxCoeff(), f * 8.6 + 1e-9) << "seed " << seed;
      const Vec3 want = f * b;  // the plain start moved toward the goal, same heading
      const bool blocked = placement.solid_at(frame.to_world(goal + want), plain.state().body.q_WB).has_value();
      if (!blocked && (a - want).norm() < 1e-12 && yaw_a == yaw_b) ++moved;
      else if (blocked) ++redrawn;
      else ADD_FAILURE() << "seed " << seed << ": start " << a.transpose() << ", expected " << want.transpose();
    }
    if (f == 0.6) EXPECT_EQ(moved, 40) << "4.2-5.2 m from the goal no start needs drawing again";
    if (f == 0.15) EXPECT_GT(redrawn, 0) << "1.05-1.29 m from the goal some hulls cut the station";
    EXPECT_EQ(moved + redrawn, 40);
  }
  // Back to the scenario's starts, bit for bit.
  scaled.set_start_scale(1.0);
  EXPECT_EQ(scaled.reset(5).obs, plain.reset(5).obs);
  // So close that every hull cuts the station: one clear error after 1000 draws.
  scaled.set_start_scale(0.02);
  try {
    scaled.reset(3);
    ADD_FAILURE() << "no start 0.14-0.17 m from the goal is clear of the station";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at 0.02 of its distance from the goal (a start-distance curriculum) in a row put "
                                         "the vehicle's hull into a solid"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("start the curriculum farther out (train.curriculum_start)"), std::string::npos);
  }
  EXPECT_THROW(scaled.set_start_scale(0.0), std::invalid_argument);
  EXPECT_THROW(scaled.set_start_scale(1.5), std::invalid_argument);
}

}  // namespace
