// docksim train / eval / run --controller as a user runs them, with tiny networks and budgets:
// the files a run leaves, resume, evaluation of one run and of a directory of seeds (IQM with
// a bootstrap interval), a trained policy driving `docksim run`, the shipped configs, and bad
// input giving exit status 2.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "archive.h"
#include "rl_test_util.h"

namespace docksim::agents {
namespace {

using testing::read_text;
using testing::TempDir;

const std::string kSource = DOCKSIM_SOURCE_DIR;
const std::string kTiny = " --set td3.hidden_sizes=[16] --set td3.batch_size=16 --set td3.learning_starts=100"
                          " --set train.eval_episodes=1 --set train.eval_every=0";

int run(const std::string& args, const TempDir& dir) {
  const std::string cmd = std::string(DOCKSIM_CLI) + " " + args + " > " + (dir / "out.txt") + " 2> " + (dir / "err.txt");
  return WEXITSTATUS(std::system(cmd.c_str()));
}

TEST(RlCli, TrainResumeEvalAndRunAPolicy) {
  TempDir dir("cli");
  const std::string scenario = kSource + "/scenarios/paper-2d.yaml";
  const std::string train = "train " + scenario + " --algo td3 --seed 1" + kTiny + " --out " + (dir / "run");
  ASSERT_EQ(run(train + " --steps 200", dir), 0) << read_text(dir / "err.txt");
  for (const char* f : {"policy.npz", "checkpoint.npz", "train_log.csv", "eval_log.csv", "config.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / ("run/" + std::string(f)))) << f;
  const std::string log = read_text(dir / "run/train_log.csv");
  EXPECT_EQ(log.substr(0, log.find('\n')),
            "step,episode,return,length,success,steps_per_s,wall_time_s,critic_loss,actor_loss,q_mean");
  EXPECT_EQ(read_text(dir / "run/eval_log.csv").find(
                "step,episodes,success_rate,mean_return,std_return,mean_steps_to_goal,mean_length\n"), 0u);

  EXPECT_EQ(run(train + " --steps 300", dir), 2) << "a second run over the first without --resume";
  EXPECT_NE(read_text(dir / "err.txt").find("already holds a training run"), std::string::npos);
  ASSERT_EQ(run(train + " --steps 300 --resume", dir), 0) << read_text(dir / "err.txt");
  EXPECT_EQ(Archive::load(dir / "run/checkpoint.npz").meta["trainer"]["step"], 300);
  EXPECT_NE(read_text(dir / "out.txt").find("300 steps"), std::string::npos) << read_text(dir / "out.txt");

  ASSERT_EQ(run("eval " + (dir / "run") + " --protocol full --episodes 2", dir), 0) << read_text(dir / "err.txt");
  const auto j = nlohmann::json::parse(read_text(dir / "run/eval_full.json"));
  EXPECT_EQ(j["runs"][0]["episodes"], 2);
  EXPECT_EQ(j["runs"][0]["algorithm"], "td3");
  EXPECT_NE(read_text(dir / "run/eval_full.md").find("| policy | algorithm | docked |"), std::string::npos);

  ASSERT_EQ(run("run " + scenario + " --episodes 1 --controller " + (dir / "run") + " --out " + (dir / "rollout"), dir), 0)
      << read_text(dir / "err.txt");
  EXPECT_TRUE(std::filesystem::exists(dir / "rollout/summary.json"));
  EXPECT_NE(read_text(dir / "out.txt").find("controller td3:policy.npz"), std::string::npos) << read_text(dir / "out.txt");
}

TEST(RlCli, EvalOfADirectoryOfSeedsAggregatesWithABootstrapInterval) {
  TempDir dir("seeds");
  const std::string scenario = kSource + "/scenarios/paper-2d.yaml";
  for (int s = 0; s < 2; ++s)
    ASSERT_EQ(run("train " + scenario + " --algo td3 --steps 120 --seed " + std::to_string(s) + kTiny + " --out " +
                      (dir / ("td3/seed_" + std::to_string(s))), dir), 0) << read_text(dir / "err.txt");
  ASSERT_EQ(run("eval " + (dir / "td3") + " --protocol paper --bootstrap 200", dir), 0) << read_text(dir / "err.txt");
  const auto j = nlohmann::json::parse(read_text(dir / "td3/eval.json"));
  EXPECT_EQ(j["runs"].size(), 2u);
  EXPECT_EQ(j["runs"][0]["episodes"], 10);  // 2 runs x 5 episodes
  EXPECT_EQ(j["aggregate"]["runs"], 2);
  EXPECT_TRUE(j["aggregate"]["mean_return"].contains("ci_low"));
  EXPECT_NE(read_text(dir / "td3/eval.md").find("IQM [95% CI], 2 runs"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "td3/seed_1/eval.json"));
}

// `docksim eval baseline` runs the classical controller under eval's protocol: the full protocol
// from the scenario's seed is the episode sequence `docksim run` gives, episode for episode.
TEST(RlCli, EvalOfTheBaselineMatchesDocksimRun) {
  TempDir dir("baseline");
  const std::string scenario = kSource + "/scenarios/paper-2d.yaml";
  ASSERT_EQ(run("eval baseline --scenario " + scenario + " --protocol full --episodes 3 --out " + (dir / "eval"), dir), 0)
      << read_text(dir / "err.txt");
  ASSERT_EQ(run("run " + scenario + " --episodes 3 --out " + (dir / "run"), dir), 0) << read_text(dir / "err.txt");
  const auto e = nlohmann::json::parse(read_text(dir / "eval/eval_full.json"))["runs"][0];
  const auto r = nlohmann::json::parse(read_text(dir / "run/summary.json"))["per_episode"];
  EXPECT_EQ(e["algorithm"], "baseline");
  ASSERT_EQ(e["records"].size(), 3u);
  ASSERT_EQ(r.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(e["records"][k]["steps"], r[k]["steps"]) << k;
    EXPECT_EQ(e["records"][k]["return"], r[k]["return"]) << k;
    EXPECT_EQ(e["records"][k]["success"], r[k]["success"]) << k;
  }
  EXPECT_EQ(run("eval baseline", dir), 2) << "the baseline without --scenario";
  EXPECT_NE(read_text(dir / "err.txt").find("give --scenario"), std::string::npos) << read_text(dir / "err.txt");
}

TEST(RlCli, ShippedConfigsParse) {
  TempDir dir("configs");
  for (const auto& e : std::filesystem::directory_iterator(kSource + "/configs")) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_EQ(run("train --config " + e.path().string() + " --print-config", dir), 0)
        << e.path() << ": " << read_text(dir / "err.txt");
  }
}

TEST(RlCli, BadInputExitsWith2) {
  TempDir dir("bad");
  EXPECT_EQ(run("train --algo dqn --steps 10 --out " + (dir / "r"), dir), 2);
  EXPECT_NE(read_text(dir / "err.txt").find("unknown algorithm 'dqn'"), std::string::npos);
  EXPECT_EQ(run("train --set td3.batchsize=3 --steps 10 --out " + (dir / "r"), dir), 2);
  EXPECT_NE(read_text(dir / "err.txt").find("did you mean 'td3.batch_size'"), std::string::npos) << read_text(dir / "err.txt");
  EXPECT_EQ(run("train --steps 10 --resume --out " + (dir / "none"), dir), 2);
  EXPECT_NE(read_text(dir / "err.txt").find("no checkpoint to resume from"), std::string::npos) << read_text(dir / "err.txt");
  EXPECT_EQ(run("eval " + (dir / "nothing"), dir), 2);
}

}  // namespace
}  // namespace docksim::agents
