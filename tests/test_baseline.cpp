// The classical baseline docks — the nose in the bore — from the paper's spawn distribution:
// every one of 100 starts in still water, planar and 6 DOF; >= 95% in a constant 0.3 m/s
// current across the docking axis (planar and 6 DOF) and >= 90% in a Gauss-Markov cross-current
// of mean 0.3 m/s, with its current estimate taken from the motion alone (current_observer.h),
// checked against the true current.
#include <gtest/gtest.h>

#include "docksim/agents/baseline/current_observer.h"
#include "docksim/agents/baseline/los_pid.h"
#include "docksim/agents/rollout.h"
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

TEST(Baseline, DocksEveryStartInStillWaterPlanar) {
  const auto s = run_baseline("scenarios/paper-2d.yaml", 100, 0);
  RecordProperty("mean_steps_to_goal", std::to_string(s.mean_steps_to_goal));
  EXPECT_EQ(s.docked, 100);
  EXPECT_LE(s.mean_steps_to_goal, 60);
  EXPECT_EQ(s.mean_by_zone[static_cast<std::size_t>(ContactZone::kOutside)], 0.0) << "it never touches the outside";
}

TEST(Baseline, DocksEveryStartInStillWaterSixDof) {
  EXPECT_EQ(run_baseline("scenarios/pyramid-3d.yaml", 100, 0).docked, 100);
}

TEST(Baseline, DocksInACrossCurrent) {
  EXPECT_GE(run_baseline("scenarios/cross-current-2d.yaml", 100, 0).success_rate, 0.95);
  EXPECT_GE(run_baseline("scenarios/cross-current-3d.yaml", 100, 0).success_rate, 0.95);
  EXPECT_GE(run_baseline("scenarios/cross-current-gm-2d.yaml", 100, 0).success_rate, 0.90);
}

TEST(Baseline, OtherSeedsAndAMovedStation) {
  EXPECT_GE(run_baseline("scenarios/paper-2d.yaml", 40, 12345).success_rate, 0.95);
  EXPECT_GE(run_baseline("scenarios/custom-mesh.yaml", 40, 1).success_rate, 0.95);
  EXPECT_GE(run_baseline("scenarios/currents-gauss-markov.yaml", 40, 2).success_rate, 0.90);
}

// The observer's estimate against the true current (which the controller never sees), while the
// baseline drives: within 0.02 m/s of a constant current once it has seen 10 s of motion away
// from the station, planar and 6 DOF, and near zero in still water.
TEST(CurrentObserver, EstimatesTheTrueCurrentFromTheMotion) {
  for (const char* name : {"cross-current-2d", "cross-current-3d", "paper-2d"}) {
    auto s = std::make_shared<const ScenarioDef>(load_scenario(test::source_path(std::string("scenarios/") + name + ".yaml")));
    DockingEnv env(s);
    agents::BaselineController c(env);
    agents::CurrentObserver observer(env);
    const Vec3 truth_S = station_frame(s->station).R_WS.transpose() * s->current.velocity_W;
    for (std::uint64_t seed : {1, 2, 3}) {
      StepResult r = env.reset(seed);
      c.reset();
      observer.reset();
      double worst = 0;
      int checked = 0;
      for (int k = 0; k < 60 && !r.terminated && !r.truncated; ++k) {
        observer.update(r.obs);
        if (k >= 20 && env.nose_rel_S().x() < -4.0) {
          worst = std::max(worst, (observer.current_S() - truth_S).norm());
          ++checked;
        }
        r = env.step(c.act(r.obs));
      }
      EXPECT_GE(checked, 3) << name << " seed " << seed;
      EXPECT_LT(worst, 0.02) << name << " seed " << seed << ": estimate " << observer.current_S().transpose();
    }
  }
}
