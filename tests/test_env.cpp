// The environment API: spaces, spawns, Gymnasium termination semantics, seeding, and that
// each step's reward can be recomputed from what the step reports.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include <nlohmann/json.hpp>

#include "docksim/agents/baseline/los_pid.h"
#include "docksim/env.h"
#include "docksim/free_surface.h"
#include "docksim/agents/rollout.h"
#include "support/test_scenarios.h"

using namespace docksim;

namespace {

std::shared_ptr<const ScenarioDef> shipped(const std::string& name) {
  return std::make_shared<const ScenarioDef>(load_scenario(test::source_path("scenarios/" + name + ".yaml")));
}

std::uint64_t hash_obs(std::uint64_t h, const std::vector<float>& obs) {
  for (float x : obs) {
    std::uint32_t b;
    std::memcpy(&b, &x, 4);
    h = (h ^ b) * 0x100000001b3ull;
  }
  return h;
}

}  // namespace

TEST(Env, SpacesOfBothTasks) {
  DockingEnv planar(shipped("paper-2d"));
  EXPECT_EQ(planar.observation_space().size(), 9u);
  EXPECT_EQ(planar.observation_space().names,
            (std::vector<std::string>{"x", "y", "psi", "u", "v", "r", "n_surge", "n_lat_rear", "n_lat_front"}));
  EXPECT_EQ(planar.action_space().size(), 3u);
  DockingEnv six(shipped("pyramid-3d"));
  EXPECT_EQ(six.observation_space().size(), 17u);
  EXPECT_EQ(six.action_space().size(), 5u);
  for (const Box* b : {&planar.action_space(), &six.action_space()})
    for (std::size_t i = 0; i < b->size(); ++i) {
      EXPECT_EQ(b->low[i], -1.0f);
      EXPECT_EQ(b->high[i], 1.0f);
    }
}

TEST(Env, EveryObservationLiesInItsSpaceOver10000RandomSteps) {
  for (const char* name : {"paper-2d", "pyramid-3d"}) {
    DockingEnv env(shipped(name));
    Rng rng(5);
    StepResult r = env.reset(1);
    int episodes = 0;
    for (int k = 0; k < 10000; ++k) {
      ASSERT_TRUE(env.observation_space().contains(r.obs)) << name << " step " << k;
      std::vector<double> a(env.action_space().size());
      for (auto& x : a) x = uniform(rng, -1.0, 1.0);
      r = env.step(a);
      ASSERT_TRUE(env.observation_space().contains(r.obs)) << name << " step " << k;
      if (r.terminated || r.truncated) {
        r = env.reset();
        ++episodes;
      }
    }
    EXPECT_GT(episodes, 10) << name;
  }
}

TEST(Env, SpawnsLieInTheBandAndPointAtTheStation) {
  auto s = shipped("paper-2d");
  Rng rng(11);
  int quadrant[4] = {0, 0, 0, 0};
  for (int k = 0; k < 10000; ++k) {
    const Spawn sp = draw_spawn(s->task.spawn, s->station.docking.goal_S, Mode::kPlanar, rng);
    ASSERT_GE(std::fabs(sp.p_S.x()), 7.0);
    ASSERT_LE(std::fabs(sp.p_S.x()), 8.6);
    ASSERT_GE(std::fabs(sp.p_S.y()), 7.0);
    ASSERT_LE(std::fabs(sp.p_S.y()), 8.6);
    ASSERT_EQ(sp.p_S.z(), 0.0);
    quadrant[(sp.p_S.x() > 0) * 2 + (sp.p_S.y() > 0)]++;
    const double bearing = std::atan2(-sp.p_S.y(), -sp.p_S.x());
    ASSERT_LT(std::fabs(std::remainder(sp.yaw_S - bearing, 2 * M_PI)), 5 * 0.2);  // 5 sigma
  }
  for (int q : quadrant) EXPECT_NEAR(q, 2500, 200);  // all four quadrants
  auto s3 = shipped("pyramid-3d");
  double zmin = 1e9, zmax = -1e9;
  for (int k = 0; k < 2000; ++k) {
    const Spawn sp = draw_spawn(s3->task.spawn, s3->station.docking.goal_S, Mode::kSixDof, rng);
    zmin = std::min(zmin, sp.p_S.z());
    zmax = std::max(zmax, sp.p_S.z());
  }
  EXPECT_GE(zmin, -2.0);
  EXPECT_LE(zmax, 2.0);
  EXPECT_LT(zmin, -1.9);
  EXPECT_GT(zmax, 1.9);
}

TEST(Env, ResetStartsOutsideTheStationAndFixesThePose) {
  DockingEnv env(shipped("paper-2d"));
  StepResult r = env.reset(4);
  EXPECT_EQ(r.info.steps, 0);
  EXPECT_FALSE(r.terminated || r.truncated);
  EXPECT_GT(r.info.distance, 7.0);
  EXPECT_EQ(env.state().body.p_W.z(), 2.0);  // the station's depth
}

TEST(Env, TimeLimitTruncatesAndDockingTerminates) {
  DockingEnv env(shipped("paper-2d"));
  env.reset(2);
  const std::vector<double> zero(3, 0.0);
  StepResult r;
  for (int k = 0; k < 150; ++k) {
    r = env.step(zero);
    if (k < 149) ASSERT_FALSE(r.truncated || r.terminated);
  }
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
  EXPECT_EQ(r.info.reason, EndReason::kTimeLimit);
  agents::BaselineController c(env);
  const auto rec = agents::run_episode(env, c, 3);
  EXPECT_TRUE(rec.success);
  EXPECT_EQ(rec.reason, EndReason::kDocked);
}

TEST(Env, LeavingTheWorkspaceTerminatesWithTheViolationReward) {
  DockingEnv env(shipped("paper-2d"));
  env.reset_to(Vec3(-7.0, 0.0, 0.0), M_PI);  // pointing away from the station, 1.35 m to the edge... drive out
  const std::vector<double> full = {1.0, 0.0, 0.0};
  StepResult r;
  for (int k = 0; k < 50 && !r.terminated; ++k) r = env.step(full);
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(r.info.reason, EndReason::kLeftWorkspace);
  EXPECT_EQ(r.reward, -25000.0);
}

// docksim has no free surface (free_surface.h): the highest point of the capsule hull, exactly.
TEST(FreeSurface, TheHullsHighestPointIsExact) {
  HullDef hull{.length = 3.0, .diameter = 0.28, .center_B = Vec3(-0.15, 0.0, 0.0)};
  const Vec3 p(1.0, 2.0, 5.0);
  // Level: the centre's depth minus the radius (the body offset is along x: no depth change).
  EXPECT_DOUBLE_EQ(hull_top_z(hull, p, Quat::Identity()), 5.0 - 0.14);
  // Nose straight up (pitch +90 deg: body x points to -z): the hull centre, 0.15 m behind the
  // origin, sinks by 0.15 m, and the top is half the length above it.
  const Quat up(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY()));
  EXPECT_NEAR(hull_top_z(hull, p, up), 5.0 + 0.15 - 1.5, 1e-12);
  // Pitch 30 deg nose down (body x to +z): the centre rises by 0.15 sin 30, and the tail end of
  // the axis, (L/2 - r) sin 30 above the centre, is the highest, a radius below the top.
  const Quat down(Eigen::AngleAxisd(-M_PI / 6, Vec3::UnitY()));
  const double centre_z = 5.0 - 0.15 * std::sin(M_PI / 6);
  EXPECT_NEAR(hull_top_z(hull, p, down), centre_z - (1.5 - 0.14) * 0.5 - 0.14, 1e-12);
  // Rolling a level hull changes nothing.
  EXPECT_NEAR(hull_top_z(hull, p, Quat(Eigen::AngleAxisd(1.0, Vec3::UnitX()))), 5.0 - 0.14, 1e-12);
  EXPECT_FALSE(hull_breaks_surface(hull, Vec3(0, 0, 0.141), Quat::Identity()));
  EXPECT_TRUE(hull_breaks_surface(hull, Vec3(0, 0, 0.14), Quat::Identity()));
}

// A 6-DOF episode whose hull reaches the surface ends there, with reason `surfaced` and the
// workspace violation's reward; a start with the hull out of the water is refused.
TEST(FreeSurface, SurfacingEndsASixDofEpisode) {
  // pyramid-3d's station is 5 m deep and its workspace keeps the nose 0.5 m below the surface;
  // open the workspace upwards so that only the surface can end the climb.
  auto s = std::make_shared<const ScenarioDef>(load_scenario(
      test::source_path("scenarios/pyramid-3d.yaml"), {{"task.workspace.z", "[-30.0, 4.5]"}}));
  DockingEnv env(s);
  EXPECT_THROW(env.reset_to(Vec3(-6.0, 0.0, -4.9), 0.0), std::invalid_argument);  // 0.1 m deep, radius 0.14
  env.reset_to(Vec3(-6.0, 0.0, -3.5), 0.0);  // level, 1.5 m deep
  // Command the vertical thrusters upwards (the sign of each one's heave force).
  const Eigen::Matrix<double, 6, Eigen::Dynamic> B = thrust_allocation(s->vehicle);
  std::vector<double> climb(5, 0.0);
  for (int i = 3; i < 5; ++i) climb[static_cast<std::size_t>(i)] = B(2, i) > 0 ? -1.0 : 1.0;
  StepResult r;
  double last_top = 1.5 - 0.14;
  int steps = 0;
  for (; steps < 150 && !r.terminated && !r.truncated; ++steps) {
    r = env.step(climb);
    const double top = hull_top_z(s->vehicle.hull, env.state().body.p_W, env.state().body.q_WB);
    if (!r.terminated) {
      EXPECT_GT(top, 0.0) << "step " << steps;  // still under water: the episode goes on
      last_top = top;
    } else {
      EXPECT_LE(top, 0.0);  // ends on the first step that reaches the surface
    }
  }
  ASSERT_TRUE(r.terminated) << "the hull never reached the surface in " << steps << " steps";
  EXPECT_EQ(r.info.reason, EndReason::kSurfaced);
  EXPECT_STREQ(to_string(r.info.reason), "surfaced");
  EXPECT_EQ(r.reward, s->task.reward.violation);
  EXPECT_LT(last_top, 1.0);  // it did climb
}

TEST(Env, ActionsAreClippedAndNonFiniteRejected) {
  DockingEnv env(shipped("paper-2d"));
  env.reset(1);
  const std::vector<double> big = {3.0, -2.0, 0.5};
  env.step(big);
  EXPECT_EQ(env.state().commands[0], 1.0);
  EXPECT_EQ(env.state().commands[1], -1.0);
  const std::vector<double> bad = {0.0, NAN, 0.0};
  EXPECT_THROW(env.step(bad), std::invalid_argument);
  const std::vector<double> short_action = {0.0};
  EXPECT_THROW(env.step(short_action), std::invalid_argument);
}

TEST(Env, SameSeedSameEpisodes) {
  auto run = [](std::uint64_t seed) {
    DockingEnv env(shipped("currents-gauss-markov"));
    Rng rng(seed + 100);
    std::uint64_t h = 0xcbf29ce484222325ull;
    StepResult r = env.reset(seed);
    for (int k = 0; k < 400; ++k) {
      h = hash_obs(h, r.obs);
      std::vector<double> a(3);
      for (auto& x : a) x = uniform(rng, -1.0, 1.0);
      r = env.step(a);
      if (r.terminated || r.truncated) r = env.reset();
    }
    return h;
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
}

// The reward of every step, recomputed from the observation and the info by the formula of
// facts.md, matches what the environment returned.
TEST(Env, StepRewardIsRecomputableFromTheStep) {
  DockingEnv env(shipped("paper-2d"));
  agents::BaselineController c(env);
  StepResult r = env.reset(9);
  int checked = 0;
  while (!r.terminated && !r.truncated) {
    r = env.step(c.act(r.obs));
    const double x = r.obs[0], y = r.obs[1], psi = r.obs[2];
    const bool inside = x <= 0 && x >= -3.5 && std::fabs(y) <= -x * std::tan(0.4);
    double expect = -(inside ? 5.0 : 30.0) * std::hypot(x, y) - 2 * std::fabs(r.obs[6]) - 5 * std::fabs(r.obs[7]) -
                    5 * std::fabs(r.obs[8]);
    if (inside) expect += -1.2 * std::fabs(y) - 1.3 * std::fabs(psi);
    if (r.info.success) expect += 15000;
    EXPECT_NEAR(r.reward, expect, 1e-3 * (1 + std::fabs(expect))) << "step " << r.info.steps;  // obs are float32
    ++checked;
  }
  EXPECT_TRUE(r.info.success);
  EXPECT_GT(checked, 20);
}

// `docksim run` and this API give the same episodes for the same seed.
TEST(Env, BaselineThroughTheApiMatchesDocksimRun) {
  const std::string out = (std::filesystem::temp_directory_path() / "docksim_tests" / "run_api").string();
  const std::string cmd = std::string(DOCKSIM_CLI) + " run " + test::source_path("scenarios/paper-2d.yaml") +
                          " --episodes 12 --seed 21 --force --out " + out + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  nlohmann::json j = nlohmann::json::parse(std::ifstream(out + "/summary.json"));
  DockingEnv env(shipped("paper-2d"));
  agents::BaselineController c(env);
  std::vector<agents::EpisodeRecord> recs;
  for (int k = 0; k < 12; ++k) recs.push_back(agents::run_episode(env, c, k == 0 ? std::optional<std::uint64_t>(21) : std::nullopt));
  const auto s = agents::summarize(recs);
  EXPECT_EQ(j["success_rate"].get<double>(), s.success_rate);
  for (int k = 0; k < 12; ++k) {
    EXPECT_EQ(j["records"][k]["steps"].get<int>(), recs[k].steps);
    EXPECT_EQ(j["records"][k]["return"].get<double>(), recs[k].ret);
  }
}

namespace {

std::shared_ptr<const ScenarioDef> shaped(const std::string& name, double weight) {
  ScenarioDef s = load_scenario(test::source_path("scenarios/" + name + ".yaml"));
  s.task.reward.shaping.type = ShapingType::kDockingAxis;
  s.task.reward.shaping.weight = weight;
  return std::make_shared<const ScenarioDef>(std::move(s));
}

double phi_of_obs(const StepResult& r, double weight, bool six) {  // Phi from the observed nose position
  const double rho = six ? std::hypot(r.obs[1], r.obs[2]) : std::fabs(r.obs[1]);
  return -weight * std::atan2(rho, -static_cast<double>(r.obs[0]));
}

}  // namespace

// Potential-based shaping telescopes: over an episode the discounted shaping terms sum to
// gamma^T Phi(s_T) - Phi(s_0), and to -Phi(s_0) when the episode ends in a terminal state (here
// docked), whatever the actions; the other terms are the unshaped reward's, bit for bit.
TEST(Env, ShapingTelescopesAndLeavesTheOtherTermsAlone) {
  for (const char* name : {"paper-2d", "pyramid-3d"}) {
    const bool six = std::string(name) == "pyramid-3d";
    const double W = 200.0, gamma = 0.99;
    for (bool docked : {true, false}) {
      DockingEnv env(shaped(name, W)), plain(shipped(name));
      agents::BaselineController c(env);
      StepResult r = env.reset(5), q = plain.reset(5);
      const double phi0 = phi_of_obs(r, W, six);
      double sum = 0.0, discount = 1.0;
      const std::vector<double> zero(env.action_space().size(), 0.0);
      while (!r.terminated && !r.truncated) {
        const std::vector<double> a = docked ? c.act(r.obs) : zero;
        r = env.step(a);
        q = plain.step(a);
        ASSERT_EQ(r.info.reward_terms.back().name, "r_shaping");
        sum += discount * r.info.reward_terms.back().value;
        discount *= gamma;
        ASSERT_EQ(r.info.reward_terms.size(), q.info.reward_terms.size() + 1);
        for (std::size_t i = 0; i < q.info.reward_terms.size(); ++i)
          EXPECT_EQ(r.info.reward_terms[i].value, q.info.reward_terms[i].value) << name << " step " << r.info.steps;
        EXPECT_NEAR(r.reward, q.reward + r.info.reward_terms.back().value, 1e-9 * (1 + std::fabs(q.reward)));
      }
      ASSERT_EQ(r.info.success, docked) << name;
      const double expect = (r.terminated ? 0.0 : discount * phi_of_obs(r, W, six)) - phi0;
      EXPECT_NEAR(sum, expect, 1e-4 * W) << name << (docked ? " docked" : " time limit");  // obs are float32
    }
  }
}

const char* const kPaperTask = "  actuated: [surge, lat_rear, lat_front]\n  workspace: {x: [-9, 9], y: [-9, 9]}\n";

// Divergence is an outcome (issue 16): a current no vehicle survives makes the physics run away
// in the very first step. The episode must end there with reason "diverged", one step taken, a
// finite state (the step's start) and finite totals — not an empty reason and 0 steps, as when
// the reason was cleared for every state still at step 0.
TEST(Env, DivergenceAtTheFirstStepEndsTheEpisodeAsDiverged) {
  const std::string yaml = test::scenario_yaml(kPaperTask) + "current: {type: constant, velocity: [1.0e6, 0.0, 0.0]}\n";
  DockingEnv env(std::make_shared<const ScenarioDef>(test::scenario_from_yaml("diverge.yaml", yaml)));
  const StepResult start = env.reset(1);
  const Vec6 eta0 = eta(env.state());
  const StepResult r = env.step(std::vector<double>{1.0, 0.0, 0.0});
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.truncated);
  EXPECT_EQ(r.info.reason, EndReason::kDiverged);
  EXPECT_STREQ(to_string(r.info.reason), "diverged");
  EXPECT_EQ(r.info.steps, 1);
  EXPECT_FALSE(r.info.success);
  EXPECT_EQ(r.reward, 0.0);
  EXPECT_EQ(env.state().status, SimStatus::kDiverged);
  EXPECT_NE(env.state().warning.find("diverged at t = 0.010 s"), std::string::npos) << env.state().warning;
  EXPECT_EQ(eta(env.state()), eta0);  // the last finite state: the step's start
  EXPECT_TRUE(std::isfinite(r.info.thrust_energy));
  EXPECT_EQ(r.info.thrust_energy, 0.0);  // nothing of the runaway substeps is kept
  for (float x : r.obs) EXPECT_TRUE(std::isfinite(x));
  // A new episode starts clean: reason none, step 0.
  const StepResult again = env.reset(2);
  EXPECT_EQ(again.info.reason, EndReason::kNone);
  EXPECT_EQ(again.info.steps, 0);
  (void)start;
}

// The same through the rollout every command uses (docksim run, eval): the record says diverged.
TEST(Env, ADivergedEpisodeIsRecordedAsDiverged) {
  const std::string yaml = test::scenario_yaml(kPaperTask) + "current: {type: constant, velocity: [0.0, 1.0e6, 0.0]}\n";
  DockingEnv env(std::make_shared<const ScenarioDef>(test::scenario_from_yaml("diverge-y.yaml", yaml)));
  agents::BaselineController baseline(env);
  const agents::EpisodeRecord rec = agents::run_episode(env, baseline, 4);
  EXPECT_EQ(rec.reason, EndReason::kDiverged);
  EXPECT_EQ(rec.steps, 1);
  EXPECT_FALSE(rec.success);
  EXPECT_TRUE(rec.final_nose.allFinite());
}
