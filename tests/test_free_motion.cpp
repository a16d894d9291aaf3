// The free-water path (simulator.h, free_motion.h) gives bit for bit the trajectory of Bullet's
// world: whole episodes with and without it — free water, the approach, the contacts in the
// funnel — compared state by state with memcmp, planar and 6 DOF, with a current; and it is
// taken in free water and left near the station, where steps run substep by substep (free while
// the hull is clear, Bullet when it is near).
#include <gtest/gtest.h>

#include <cstring>

#include "docksim/agents/baseline/los_pid.h"
#include "docksim/env.h"
#include "support/test_scenarios.h"

using namespace docksim;

namespace {

std::shared_ptr<const ScenarioDef> shipped(const std::string& name, bool free_motion) {
  ScenarioDef s = load_scenario(test::source_path("scenarios/" + name + ".yaml"));
  s.sim.free_motion = free_motion;
  return std::make_shared<const ScenarioDef>(std::move(s));
}

bool same_bits(const BodyState& a, const BodyState& b) {
  return std::memcmp(a.p_W.data(), b.p_W.data(), sizeof(double) * 3) == 0 &&
         std::memcmp(a.q_WB.coeffs().data(), b.q_WB.coeffs().data(), sizeof(double) * 4) == 0 &&
         std::memcmp(a.v_half_W.data(), b.v_half_W.data(), sizeof(double) * 3) == 0 &&
         std::memcmp(a.w_half_W.data(), b.w_half_W.data(), sizeof(double) * 3) == 0;
}

struct Count {
  int steps = 0, free = 0, contacts = 0;
  int mixed = 0;  // steps near the station that ran some substeps free and some through Bullet
};

// Baseline episodes (they dock, touching the cone) and random-action episodes, both ways.
Count compare(const std::string& name, bool random_actions) {
  DockingEnv fast(shipped(name, true)), bullet(shipped(name, false));
  agents::BaselineController cf(fast), cb(bullet);
  Rng rng(11);
  Count n;
  for (std::uint64_t seed : {3, 4, 5}) {
    StepResult rf = fast.reset(seed), rb = bullet.reset(seed);
    cf.reset();
    cb.reset();
    std::vector<double> a(fast.action_space().size());
    while (!rf.terminated && !rf.truncated) {
      if (random_actions) {
        for (auto& x : a) x = uniform(rng, -1.0, 1.0);
      } else {
        a = cf.act(rf.obs);
        EXPECT_EQ(a, cb.act(rb.obs));
      }
      rf = fast.step(a);
      rb = bullet.step(a);
      ++n.steps;
      n.free += fast.state().free_step;
      const int substeps = fast.model().substeps_per_control, free_substeps = fast.state().free_substeps;
      if (fast.state().free_step) EXPECT_EQ(free_substeps, substeps);
      n.mixed += free_substeps > 0 && free_substeps < substeps;
      EXPECT_FALSE(bullet.state().free_step);
      EXPECT_EQ(bullet.state().free_substeps, 0);
      EXPECT_TRUE(same_bits(fast.state().body, bullet.state().body)) << name << " seed " << seed << " step " << rf.info.steps;
      EXPECT_EQ(rf.obs, rb.obs);
      EXPECT_EQ(rf.reward, rb.reward);
      if (::testing::Test::HasFailure()) return n;
    }
    EXPECT_EQ(rf.info.contact.onsets, rb.info.contact.onsets);
    EXPECT_EQ(rf.info.reason, rb.info.reason);
    n.contacts += rf.info.contact.onsets;
  }
  return n;
}

}  // namespace

TEST(FreeMotion, BitIdenticalToBulletThroughDockingEpisodes) {
  for (const char* name : {"paper-2d", "pyramid-3d", "cross-current-2d", "currents-gauss-markov"}) {
    const Count n = compare(name, false);
    EXPECT_GT(n.free, n.steps / 3) << name << ": the free path carries the approach";
    EXPECT_LT(n.free, n.steps) << name << ": and Bullet the docking";
    EXPECT_GT(n.mixed, 0) << name << ": near the station, free substeps until the hull is close";
    EXPECT_GT(n.contacts, 0) << name;
  }
}

TEST(FreeMotion, BitIdenticalToBulletWithRandomActions) {
  for (const char* name : {"paper-2d", "pyramid-3d", "sonar-3d"}) {
    const Count n = compare(name, true);
    EXPECT_GT(n.free, 0) << name;
  }
}

// A strong current (2-20 m/s) carries the hull into the funnel, centimetres per substep: the
// substeps near the station chosen free (Simulator::substep_clear, its clearance grown by the
// substep's travel) still give bit for bit Bullet's trajectory, through the contacts.
TEST(FreeMotion, BitIdenticalToBulletWhenAStrongCurrentCarriesTheHullIn) {
  for (double speed : {2.0, 5.0, 10.0, 20.0}) {
    std::shared_ptr<const ScenarioDef> with[2];
    for (int f = 0; f < 2; ++f) {
      ScenarioDef s = *shipped("paper-2d", f == 1);
      s.current.type = CurrentType::kConstant;
      s.current.velocity_W = Vec3(speed, 0.0, 0.0);  // along the docking axis, into the bore
      with[f] = std::make_shared<const ScenarioDef>(std::move(s));
    }
    DockingEnv bullet(with[0]), fast(with[1]);
    const Vec3 start(-5.0 - fast.model().vehicle.nose_B.x(), 0.0, 0.0);  // nose 2.4 m before the mouth
    bullet.reset_to(start, 0.0);
    fast.reset_to(start, 0.0);
    const std::vector<double> idle(fast.action_space().size(), 0.0);
    int mixed = 0, touching = 0;
    for (int k = 0; k < 12; ++k) {
      bullet.step(idle);
      fast.step(idle);
      ASSERT_TRUE(same_bits(fast.state().body, bullet.state().body)) << speed << " m/s, step " << k;
      const int free_substeps = fast.state().free_substeps;
      mixed += free_substeps > 0 && free_substeps < fast.model().substeps_per_control;
      touching += fast.state().contact_time > 0.0;
    }
    EXPECT_GT(mixed, 0) << speed << " m/s: steps near the station ran some substeps free";
    EXPECT_GT(touching, 0) << speed << " m/s: the current pressed the hull against the station";
  }
}
