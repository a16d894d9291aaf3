// The policies shipped in assets/policies/ (README main job, assets/policies/README.md): each must
// fit the shipped scenario it was trained on (same file bytes) and still truly dock — the nose in
// the station's capture volume (the bore) — from starts never used to train or select it (seed
// 2000; selection used seed 1000, training and its periodic evaluations derived seeds of the run's
// seed). The figures at shipping time are in assets/policies/README.md; other build flavours
// (portable, sanitizers) round the float32 network and the physics differently in the last bits,
// so the bars are the (95/100 in 2D, 90/100 in 3D), not the exact figures.
#include <gtest/gtest.h>

#include "docksim/scenario.h"
#include "docksim/agents/policy_controller.h"
#include "docksim/agents/rollout.h"
#include "docksim/agents/sha256.h"

namespace docksim::agents {
namespace {

const std::string kSource = DOCKSIM_SOURCE_DIR;

struct Shipped {
  const char* policy;      // under assets/policies/
  const char* scenario;    // under scenarios/
  const char* algorithm;
  int min_docked;          // of 100 seed-2000 episodes
  double max_mean_steps;   // steps to goal over the docked episodes
};

void PrintTo(const Shipped& s, std::ostream* os) { *os << s.policy; }

class ShippedPolicy : public ::testing::TestWithParam<Shipped> {};

TEST_P(ShippedPolicy, FitsItsScenarioAndTrulyDocksOnFreshStarts) {
  const Shipped& c = GetParam();
  const std::string scenario_file = kSource + "/scenarios/" + c.scenario;
  const std::string policy_file = kSource + "/assets/policies/" + c.policy;
  const PolicyFile header = load_policy(policy_file);
  EXPECT_EQ(header.algorithm, c.algorithm);
  EXPECT_EQ(header.scenario_sha256, sha256_file(scenario_file))
      << c.scenario << " changed since the policy was trained: retrain it (assets/policies/README.md)";
  auto scenario = std::make_shared<const ScenarioDef>(load_scenario(scenario_file));
  const auto& docking = scenario->station.docking;
  ASSERT_EQ(docking.success.type, SuccessType::kCapture) << "docked must mean: in the bore";
  ASSERT_TRUE(docking.capture.defined());
  DockingEnv env(scenario);
  auto policy = load_policy_controller(policy_file, env);
  std::vector<EpisodeRecord> records;
  for (int k = 0; k < 100; ++k)
    records.push_back(run_episode(env, *policy, k == 0 ? std::optional<std::uint64_t>(2000) : std::nullopt));
  const RunSummary s = summarize(records);
  EXPECT_GE(s.docked, c.min_docked) << "mean steps to goal " << s.mean_steps_to_goal;
  EXPECT_LT(s.mean_steps_to_goal, c.max_mean_steps);
  // Docked means the final nose lies in the capture volume, recomputed here from the end pose
  // (final_nose is relative to the goal, station frame) rather than taken from the success flag.
  for (const auto& r : records) {
    if (!r.success) continue;
    EXPECT_TRUE(docking.capture.contains(docking.goal_S + r.final_nose, scenario->sim.mode))
        << "a docked episode ends with the nose at (" << r.final_nose.transpose() << ") from the goal";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Assets, ShippedPolicy,
    ::testing::Values(Shipped{"paper-2d-ppo.npz", "paper-2d.yaml", "ppo", 95, 45.0},
                      Shipped{"paper-2d-td3.npz", "paper-2d-shaped.yaml", "td3", 95, 35.0},
                      Shipped{"paper-2d-sac.npz", "paper-2d.yaml", "sac", 95, 35.0},
                      Shipped{"pyramid-3d-ppo.npz", "pyramid-3d.yaml", "ppo", 90, 70.0},
                      Shipped{"pyramid-3d-td3.npz", "pyramid-3d-shaped.yaml", "td3", 90, 35.0},
                      Shipped{"pyramid-3d-sac.npz", "pyramid-3d.yaml", "sac", 90, 45.0}),
    [](const ::testing::TestParamInfo<Shipped>& i) {
      std::string n = i.param.policy;
      n = n.substr(0, n.find('.'));
      for (char& ch : n) if (ch == '-') ch = '_';
      return n;
    });

}  // namespace
}  // namespace docksim::agents
