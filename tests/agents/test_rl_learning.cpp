// Each algorithm learns the toy point-reach task (agents/include/docksim/agents/toy_env.h, 2-D, seeded) with small
// [64, 64] networks: the final deterministic evaluation (20 episodes) must dock at the stated
// rate within the stated step budget. Budgets are a few times what the seed needs, so the tests
// are not brittle, and small enough for the sanitizer build.
#include <gtest/gtest.h>

#include "rl_test_util.h"

namespace docksim::agents {
namespace {

using testing::small_config;
using testing::TempDir;
using testing::train_toy;

TEST(RlLearning, Td3Reaches90PercentIn3000Steps) {
  TempDir dir("td3");
  const TrainResult r = train_toy(small_config("td3", 3000), dir.str());
  EXPECT_GE(r.last_eval.success_rate, 0.9) << "mean return " << r.last_eval.mean_return;
}

TEST(RlLearning, SacReaches90PercentIn3000Steps) {
  TempDir dir("sac");
  const TrainResult r = train_toy(small_config("sac", 3000), dir.str());
  EXPECT_GE(r.last_eval.success_rate, 0.9) << "mean return " << r.last_eval.mean_return;
}

TEST(RlLearning, PpoReaches90PercentIn10000Steps) {
  TempDir dir("ppo");
  const TrainResult r = train_toy(small_config("ppo", 10000), dir.str());
  EXPECT_GE(r.last_eval.success_rate, 0.9) << "mean return " << r.last_eval.mean_return;
}

}  // namespace
}  // namespace docksim::agents
