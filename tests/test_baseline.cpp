// The classical baseline docks from the paper's spawn distribution: >= 95% planar, >= 90% 6 DOF
// over 100 random starts within 150 steps; and the same through the env API as `docksim run`.
#include <gtest/gtest.h>

#include "baseline/los_pid.h"
#include "rollout.h"
#include "support/test_scenarios.h"

using namespace docksim;

namespace {

agents::RunSummary run_baseline(const std::string& scenario, int episodes, std::uint64_t seed) {
  auto s = std::make_shared<const ScenarioDef>(load_scenario(test::source_path(scenario)));
  DockingEnv env(s);
  agents::BaselineController c(env);
  std::vector<agents::EpisodeRecord> recs;
  for (int k = 0; k < episodes; ++k)
    recs.push_back(agents::run_episode(env, c, k == 0 ? std::optional<std::uint64_t>(seed) : std::nullopt));
  return agents::summarize(recs);
}

}  // namespace

TEST(Baseline, DocksFromThePaperSpawnsPlanar) {
  const auto s = run_baseline("scenarios/paper-2d.yaml", 100, 0);
  RecordProperty("success_rate", std::to_string(s.success_rate));
  RecordProperty("mean_steps_to_goal", std::to_string(s.mean_steps_to_goal));
  EXPECT_GE(s.success_rate, 0.95);
  EXPECT_LE(s.mean_steps_to_goal, 150);
}

TEST(Baseline, DocksFromThePaperSpawnsSixDof) {
  const auto s = run_baseline("scenarios/pyramid-3d.yaml", 100, 0);
  RecordProperty("success_rate", std::to_string(s.success_rate));
  EXPECT_GE(s.success_rate, 0.90);
}

TEST(Baseline, OtherSeedsAndAMovedStation) {
  EXPECT_GE(run_baseline("scenarios/paper-2d.yaml", 40, 12345).success_rate, 0.95);
  EXPECT_GE(run_baseline("scenarios/custom-mesh.yaml", 40, 1).success_rate, 0.95);
  EXPECT_GE(run_baseline("scenarios/currents-gauss-markov.yaml", 40, 2).success_rate, 0.90);
}
