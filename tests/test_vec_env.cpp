// The vector environment equals N environments stepped one after another, with Gymnasium's
// autoreset (final observation and info kept), and the trainer's way without autoreset.
#include <gtest/gtest.h>

#include "docksim/vec_env.h"
#include "support/test_scenarios.h"

using namespace docksim;

namespace {

std::shared_ptr<const ScenarioDef> paper() {
  return std::make_shared<const ScenarioDef>(load_scenario(test::source_path("scenarios/currents-gauss-markov.yaml")));
}

}  // namespace

TEST(VecEnv, EqualsSequentialEnvironmentsWithAutoreset) {
  constexpr int kN = 5, kSteps = 400;
  auto s = paper();
  for (int threads : {1, 2, 3}) {
    VecEnv vec(s, kN, threads);
    std::vector<std::unique_ptr<DockingEnv>> seq;
    for (int i = 0; i < kN; ++i) seq.push_back(std::make_unique<DockingEnv>(s));
    const auto& first = vec.reset(100);
    for (int i = 0; i < kN; ++i) EXPECT_EQ(first[i].result.obs, seq[i]->reset(100 + i).obs);
    Rng rng(1);
    int finished = 0;
    for (int k = 0; k < kSteps; ++k) {
      std::vector<std::vector<double>> actions(kN, std::vector<double>(3));
      for (auto& a : actions)
        for (auto& x : a) x = uniform(rng, -1.0, 1.0);
      const auto& out = vec.step(actions);
      for (int i = 0; i < kN; ++i) {
        StepResult r = seq[i]->step(actions[i]);
        ASSERT_EQ(out[i].result.reward, r.reward) << "env " << i << " step " << k;
        ASSERT_EQ(out[i].result.terminated, r.terminated);
        ASSERT_EQ(out[i].result.truncated, r.truncated);
        const bool done = r.terminated || r.truncated;
        ASSERT_EQ(out[i].has_final, done);
        if (done) {
          ++finished;
          EXPECT_EQ(out[i].final_obs, r.obs);               // the finished episode's last observation
          EXPECT_EQ(out[i].final_info.reason, r.info.reason);
          EXPECT_EQ(out[i].final_info.steps, r.info.steps);
          r = seq[i]->reset();                               // autoreset continues the env's RNG
          EXPECT_EQ(out[i].result.obs, r.obs);
          EXPECT_EQ(out[i].result.info.steps, 0);
        } else {
          ASSERT_EQ(out[i].result.obs, r.obs);
        }
      }
    }
    EXPECT_GT(finished, kN) << "episodes ended and were reset during the test (threads " << threads << ")";
  }
}

TEST(VecEnv, BadArgumentsAreRejected) {
  EXPECT_THROW(VecEnv(paper(), 0, 1), std::invalid_argument);
  EXPECT_THROW(VecEnv(paper(), 2, 0), std::invalid_argument);
  VecEnv vec(paper(), 2, 2);
  vec.reset(0);
  EXPECT_THROW(vec.step({{0, 0, 0}}), std::invalid_argument);
  EXPECT_THROW(vec.step({{0, 0, 0}, {0, NAN, 0}}), std::invalid_argument);  // propagated from a worker
}

// AutoresetMode::kDisabled on a caller's pool (the trainer's way): step() never resets; the
// caller restarts the environments that ended with reset_some and its own seeds, and the result
// equals environments stepped and reset one after another.
TEST(VecEnv, DisabledAutoresetLeavesTheRestartsToTheCaller) {
  constexpr int kN = 3, kSteps = 300;
  auto s = paper();
  ThreadPool pool(2);
  VecEnv vec(docking_env_factory(s), kN, pool, AutoresetMode::kDisabled);
  EXPECT_EQ(vec.num_threads(), 2);
  std::vector<std::unique_ptr<DockingEnv>> seq;
  for (int i = 0; i < kN; ++i) seq.push_back(std::make_unique<DockingEnv>(s));
  const std::vector<int> all = {0, 1, 2};
  const std::vector<std::optional<std::uint64_t>> seeds = {7, std::nullopt, 9};
  const auto& first = vec.reset_some(all, seeds);
  for (int i = 0; i < kN; ++i) EXPECT_EQ(first[i].result.obs, seq[i]->reset(seeds[i]).obs);
  Rng rng(3);
  std::uint64_t next_seed = 100;
  int restarted = 0;
  for (int k = 0; k < kSteps; ++k) {
    std::vector<double> flat(kN * 3);
    for (auto& x : flat) x = uniform(rng, -1.0, 1.0);
    const auto& out = vec.step_flat(flat);
    std::vector<int> ended;
    std::vector<std::optional<std::uint64_t>> ended_seeds;
    for (int i = 0; i < kN; ++i) {
      const StepResult r = seq[i]->step(std::span<const double>(flat).subspan(i * 3, 3));
      ASSERT_EQ(out[i].result.obs, r.obs) << "env " << i << " step " << k;  // the last obs: no reset
      ASSERT_EQ(out[i].result.reward, r.reward);
      ASSERT_FALSE(out[i].has_final);
      if (r.terminated || r.truncated) {
        ended.push_back(i);
        ended_seeds.emplace_back(next_seed++);
      }
    }
    if (ended.empty()) continue;
    EXPECT_THROW(vec.step_flat(flat), std::logic_error);  // an ended environment must be reset first
    const auto& again = vec.reset_some(ended, ended_seeds);
    for (std::size_t j = 0; j < ended.size(); ++j) {
      EXPECT_EQ(again[ended[j]].result.obs, seq[ended[j]]->reset(ended_seeds[j]).obs);
      ++restarted;
    }
  }
  EXPECT_GT(restarted, kN) << "episodes ended and were restarted during the test";
}

TEST(VecEnv, BadResetListsAndActionArraysAreRejected) {
  ThreadPool pool(1);
  VecEnv vec(docking_env_factory(paper()), 2, pool, AutoresetMode::kDisabled);
  const std::vector<std::optional<std::uint64_t>> one = {1}, two = {1, 2};
  EXPECT_THROW(vec.reset_some(std::vector<int>{0, 1}, one), std::invalid_argument);  // sizes differ
  EXPECT_THROW(vec.reset_some(std::vector<int>{0, 0}, two), std::invalid_argument);  // twice
  EXPECT_THROW(vec.reset_some(std::vector<int>{2}, one), std::invalid_argument);     // out of range
  vec.reset_some(std::vector<int>{0, 1}, two);
  EXPECT_THROW(vec.step_flat(std::vector<double>(5, 0.0)), std::invalid_argument);       // 2 x 3 expected
}

// One compiled task per factory: every environment shares the DockingModel and its physics Model
// (docking_model.h), and an environment on the shared model runs exactly as one that compiled
// the scenario for itself.
TEST(VecEnv, EnvironmentsOfOneFactoryShareOneCompiledTask) {
  auto s = paper();
  const EnvFactory make = docking_env_factory(s);
  auto a = make(), b = make();
  const auto& da = dynamic_cast<const DockingEnv&>(*a);
  const auto& db = dynamic_cast<const DockingEnv&>(*b);
  EXPECT_EQ(&da.docking_model(), &db.docking_model());
  EXPECT_EQ(&da.model(), &db.model());
  DockingEnv alone(s);
  EXPECT_NE(&alone.docking_model(), &da.docking_model());
  StepResult ra = a->reset(5), rl = alone.reset(5);
  ASSERT_EQ(ra.obs, rl.obs);
  Rng rng(8);
  for (int k = 0; k < 200 && !(ra.terminated || ra.truncated); ++k) {
    std::vector<double> act(3);
    for (auto& x : act) x = uniform(rng, -1.0, 1.0);
    ra = a->step(act);
    rl = alone.step(act);
    ASSERT_EQ(ra.obs, rl.obs) << "step " << k;
    ASSERT_EQ(ra.reward, rl.reward);
  }
}

// Sensors and start tests shared across threads: sonar-2d (a sonar on the shared occupancy map, a
// pile whose start tests the shared model builds on first use, from whichever worker comes first)
// on two threads equals environments that each compiled the scenario alone, one after another.
TEST(VecEnv, SharedSensorsAndStartTestsGiveTheSequentialResultOnTwoThreads) {
  auto s = std::make_shared<const ScenarioDef>(load_scenario(test::source_path("scenarios/sonar-2d.yaml")));
  constexpr int kN = 4, kSteps = 60;
  VecEnv vec(s, kN, 2);
  std::vector<std::unique_ptr<DockingEnv>> seq;
  for (int i = 0; i < kN; ++i) seq.push_back(std::make_unique<DockingEnv>(s));
  const auto& first = vec.reset(40);
  ASSERT_GT(first[0].result.obs.size(), 6u + 3u) << "the observation holds sonar ranges";
  for (int i = 0; i < kN; ++i) ASSERT_EQ(first[i].result.obs, seq[i]->reset(40 + i).obs);
  Rng rng(2);
  for (int k = 0; k < kSteps; ++k) {
    std::vector<std::vector<double>> actions(kN, std::vector<double>(vec.action_space().size()));
    for (auto& a : actions)
      for (auto& x : a) x = uniform(rng, -1.0, 1.0);
    const auto& out = vec.step(actions);
    for (int i = 0; i < kN; ++i) {
      StepResult r = seq[i]->step(actions[i]);
      if (r.terminated || r.truncated) {
        ASSERT_EQ(out[i].final_obs, r.obs);
        r = seq[i]->reset();
      }
      ASSERT_EQ(out[i].result.obs, r.obs) << "env " << i << " step " << k;
    }
  }
}
