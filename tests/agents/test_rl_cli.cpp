// docksim train / eval / run --controller as a user runs them, with tiny networks and budgets:
// the files a run leaves, resume, evaluation of one run and of a directory of seeds (IQM with
// a bootstrap interval), a trained policy driving `docksim run`, the shipped configs, and bad
// input giving exit status 2.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "docksim/agents/archive.h"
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
  EXPECT_NE(read_text(dir / "err.txt").find("the directory exists and is not empty: give --force to replace it whole, "
                                            "--resume to continue the training it holds"),
            std::string::npos) << read_text(dir / "err.txt");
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
  const auto r = nlohmann::json::parse(read_text(dir / "run/summary.json"))["records"];
  EXPECT_EQ(e["algorithm"], "baseline");
  ASSERT_EQ(e["records"].size(), 3u);
  ASSERT_EQ(r.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(e["records"][k]["steps"], r[k]["steps"]) << k;
    EXPECT_EQ(e["records"][k]["return"], r[k]["return"]) << k;
    EXPECT_EQ(e["records"][k]["success"], r[k]["success"]) << k;
    EXPECT_EQ(e["records"][k], r[k]) << k;  // one schema (docs/outputs.md): the same record, key for key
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

// Hyperparameters that cannot work are refused with the key, the value and the domain, exit 2,
// before anything is written (they used to crash — a zero policy delay or train frequency is a
// division by zero — or to train and fail later with internal messages).
TEST(RlCli, HyperparametersOutsideTheirDomainAreRefusedBeforeAnythingIsWritten) {
  TempDir dir("domains");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--algo td3 --set td3.policy_delay=0", "td3.policy_delay: out of range (got 0, expected in [1, 1000000])"},
      {"--algo td3 --set td3.train_freq=0", "td3.train_freq"},
      {"--algo ppo --set ppo.n_steps=0", "ppo.n_steps"},
      {"--algo td3 --set td3.batch_size=-4", "td3.batch_size: out of range (got -4"},
      {"--algo sac --set sac.learning_rate=nan", "sac.learning_rate: not a finite number"},
      {"--algo sac --set sac.learning_rate=-1e-3", "sac.learning_rate"},
      {"--algo ppo --set ppo.gamma=1.5", "ppo.gamma: out of range (got 1.5, expected in (0, 1])"},
      {"--algo ppo --set ppo.n_epochs=0", "ppo.n_epochs"},
      {"--algo ppo --set ppo.num_envs=0", "ppo.num_envs"},
      {"--algo sac --set sac.ent_coef=0", "sac.ent_coef"},
      {"--algo td3 --set td3.buffer_size=100 --set td3.batch_size=256", "td3.batch_size: larger than the replay buffer"},
      {"--algo ppo --set ppo.n_steps=16 --set ppo.batch_size=64", "ppo.batch_size: larger than a rollout"},
      {"--algo td3 --set td3.activation=gelu", "td3.activation: unknown activation"},
      {"--algo td3 --steps 0", "train.steps"},
      {"--algo td3 --set train.threads=0", "train.threads"},
      {"--algo td3 --set td3.hidden_sizes=[0]", "td3.hidden_sizes"},
  };
  for (const auto& [args, message] : cases) {
    const std::string out = dir / "run";
    EXPECT_EQ(run("train " + kSource + "/scenarios/paper-2d.yaml " + args + " --out " + out, dir), 2) << args;
    EXPECT_NE(read_text(dir / "err.txt").find(message), std::string::npos) << args << "\n" << read_text(dir / "err.txt");
    EXPECT_FALSE(std::filesystem::exists(out)) << args << ": wrote " << out;
  }
  // A key given twice in a config file names the second place.
  const std::string cfg = dir / "twice.yaml";
  std::FILE* f = std::fopen(cfg.c_str(), "w");
  std::fputs("td3:\n  batch_size: 64\n  batch_size: 128\n", f);
  std::fclose(f);
  EXPECT_EQ(run("train --algo td3 --config " + cfg + " --print-config", dir), 2);
  EXPECT_NE(read_text(dir / "err.txt").find("twice.yaml:3:3: td3.batch_size: given twice"), std::string::npos)
      << read_text(dir / "err.txt");
}

}  // namespace
}  // namespace docksim::agents

namespace docksim::agents {
namespace {

// Each hyperparameter is documented once, in its ConfigField: configs/{td3,sac,ppo}.yaml are
// `docksim train --algo A --print-config-yaml` byte for byte, and every shipped preset (the
// authors' too) lists every key of the trainer and its algorithm but the run's seed.
TEST(RlCli, ShippedConfigsAreTheConfigStructs) {
  namespace fs = std::filesystem;
  TempDir dir("config_yaml");
  for (const std::string algo : {"td3", "sac", "ppo"}) {
    ASSERT_EQ(run("train --algo " + algo + " --print-config-yaml", dir), 0) << read_text(dir / "err.txt");
    EXPECT_EQ(read_text(dir / "out.txt"), read_text(fs::path(kSource) / "configs" / (algo + ".yaml")))
        << "configs/" << algo << ".yaml differs from --print-config-yaml: regenerate it with\n  docksim train --algo "
        << algo << " --print-config-yaml > configs/" << algo << ".yaml";
  }
  for (const auto& e : fs::directory_iterator(fs::path(kSource) / "configs")) {
    if (e.path().extension() != ".yaml") continue;
    // "section:" and "  key: value" lines of the file, as dotted keys.
    std::set<std::string> in_file;
    std::string algo, section, line;
    std::ifstream f(e.path());
    while (std::getline(f, line)) {
      if (line.empty() || line[0] == '#') continue;
      const auto colon = line.find(':');
      if (colon == std::string::npos) continue;
      if (line[0] != ' ') {
        section = line.substr(0, colon);
        if (section == "algo") {
          std::istringstream value(line.substr(colon + 1));
          value >> algo;  // the first word after "algo:"
        }
      } else {
        in_file.insert(section + "." + line.substr(line.find_first_not_of(' '), colon - line.find_first_not_of(' ')));
      }
    }
    ASSERT_FALSE(algo.empty()) << e.path();
    ASSERT_EQ(run("train --algo " + algo + " --print-config", dir), 0);
    std::set<std::string> expected;
    std::istringstream keys(read_text(dir / "out.txt"));
    while (std::getline(keys, line)) {
      const std::string key = line.substr(0, line.find(' '));
      if ((key.rfind("train.", 0) == 0 || key.rfind(algo + ".", 0) == 0) && key != "train.seed") expected.insert(key);
    }
    EXPECT_EQ(in_file, expected) << e.path();
  }
}

}  // namespace
}  // namespace docksim::agents
