// The PPO policy shipped in assets/policies/ (README main job): it must fit the shipped
// paper-2d scenario it was trained on (same file bytes) and still truly dock — the nose in the
// bore — from starts never used to train or select it (seed 2000; selection used seed 1000,
// training and its periodic evaluations derived seeds of the run's seed). At shipping time
// (assets/policies/README.md) it docked 100/100 of these episodes; other build flavours
// (portable, sanitizers) round the float32 network and the physics differently in the last
// bits, so the bar is 95/100, not the exact figure.
#include <gtest/gtest.h>

#include "docksim/scenario.h"
#include "policy_controller.h"
#include "rollout.h"
#include "sha256.h"

namespace docksim::agents {
namespace {

const std::string kSource = DOCKSIM_SOURCE_DIR;

TEST(ShippedPolicy, FitsPaper2dAndTrulyDocks95Of100FreshStarts) {
  const std::string scenario_file = kSource + "/scenarios/paper-2d.yaml";
  const std::string policy_file = kSource + "/assets/policies/paper-2d-ppo.npz";
  const PolicyFile header = load_policy(policy_file);
  EXPECT_EQ(header.algorithm, "ppo");
  EXPECT_EQ(header.scenario_sha256, sha256_file(scenario_file))
      << "scenarios/paper-2d.yaml changed since the policy was trained: retrain it (assets/policies/README.md)";
  auto scenario = std::make_shared<const ScenarioDef>(load_scenario(scenario_file));
  ASSERT_EQ(scenario->station.docking.success.type, SuccessType::kCapture) << "docked must mean: in the bore";
  DockingEnv env(scenario);
  auto policy = load_policy_controller(policy_file, env);
  std::vector<EpisodeRecord> records;
  for (int k = 0; k < 100; ++k)
    records.push_back(run_episode(env, *policy, k == 0 ? std::optional<std::uint64_t>(2000) : std::nullopt));
  const RunSummary s = summarize(records);
  EXPECT_GE(s.docked, 95) << "mean steps to goal " << s.mean_steps_to_goal;
  EXPECT_LT(s.mean_steps_to_goal, 45.0);
  for (const auto& r : records)  // docked means the final nose lies in the bore (x in [-1.8, 0], |y| <= 0.16 m)
    if (r.success) EXPECT_TRUE(r.final_nose.x() >= -1.8 && r.final_nose.x() <= 0.0 && std::fabs(r.final_nose.y()) <= 0.16);
}

}  // namespace
}  // namespace docksim::agents
