// The TD3 policy shipped in assets/policies/ (README main job): it must fit the shipped paper-2d
// scenario it was trained on (same file bytes) and still dock from the paper's spawn
// distribution with the current engine. At training time (docs/results.md) it docked 99/100 of
// these episodes; other build flavours (portable, sanitizers) round the float32 network and
// the physics differently in the last bits, so the bar is 95/100, not the exact figure.
#include <gtest/gtest.h>

#include "docksim/scenario.h"
#include "policy_controller.h"
#include "rollout.h"
#include "sha256.h"

namespace docksim::agents {
namespace {

const std::string kSource = DOCKSIM_SOURCE_DIR;

TEST(ShippedPolicy, FitsPaper2dAndDocks95Of100) {
  const std::string scenario_file = kSource + "/scenarios/paper-2d.yaml";
  const std::string policy_file = kSource + "/assets/policies/paper-2d-td3.npz";
  const PolicyFile header = load_policy(policy_file);
  EXPECT_EQ(header.algorithm, "td3");
  EXPECT_EQ(header.scenario_sha256, sha256_file(scenario_file))
      << "scenarios/paper-2d.yaml changed since the policy was trained: retrain it (docs/results.md)";
  auto scenario = std::make_shared<const ScenarioDef>(load_scenario(scenario_file));
  DockingEnv env(scenario);
  auto policy = load_policy_controller(policy_file, env);
  std::vector<EpisodeRecord> records;
  for (int k = 0; k < 100; ++k)
    records.push_back(run_episode(env, *policy, k == 0 ? std::optional<std::uint64_t>(scenario->seed) : std::nullopt));
  const RunSummary s = summarize(records);
  EXPECT_GE(s.docked, 95) << "mean steps to goal " << s.mean_steps_to_goal;
  EXPECT_LT(s.mean_steps_to_goal, 60.0);
}

}  // namespace
}  // namespace docksim::agents
