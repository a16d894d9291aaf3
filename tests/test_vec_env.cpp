// The vector environment equals N environments stepped one after another, with Gymnasium's
// autoreset (final observation and info kept).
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
