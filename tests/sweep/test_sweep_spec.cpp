// Sweep files (agents/include/docksim/agents/sweep/sweep_spec.h): the grid and its cells (numbered seed first, named
// scenario/algo/config/seed_k), config sets with {algo} files, the docksim train / eval command
// lines, and every bad input as one LoadError "file:line:col: key: problem".
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "docksim/error.h"
#include "docksim/agents/sweep/sweep_spec.h"

namespace docksim::sweep {
namespace {

namespace fs = std::filesystem;

const std::string kShipped = DOCKSIM_SOURCE_DIR "/scenarios";

class SweepSpecTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("docksim_sweep_spec_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::create_directories(dir_ / "configs");
    std::ofstream(dir_ / "configs" / "small-ppo.yaml") << "algo: ppo\nppo:\n  n_steps: 64\n";
    std::ofstream(dir_ / "configs" / "small-td3.yaml") << "td3:\n  batch_size: 32\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& text) {
    const std::string path = (dir_ / "s.yaml").string();
    std::ofstream(path) << text;
    return path;
  }
  // The LoadError message of loading (and checking) `text`.
  std::string error_of(const std::string& text) {
    try {
      const SweepSpec s = load_sweep(write(text), kShipped);
      check_cells(s);
    } catch (const LoadError& e) {
      return e.what();
    } catch (const std::invalid_argument& e) {
      return std::string("invalid_argument: ") + e.what();
    }
    return "no error";
  }
  fs::path dir_;
};

TEST_F(SweepSpecTest, GridCellsAndCommandLines) {
  const SweepSpec s = load_sweep(write(R"(
scenarios: [paper-2d, )" + fs::path(kShipped).lexically_relative(dir_).string() + R"(/pyramid-3d.yaml]
algorithms: [ppo, td3]
configs:
  default: {}
  small: {file: "configs/small-{algo}.yaml", set: [train.eval_every=100]}
seeds: [3, 5]
train: {steps: 500, set: [train.threads=1]}
eval: {protocol: full, episodes: 7, policy: best, seed: 11}
)"), kShipped);
  check_cells(s);
  EXPECT_EQ(s.name, "s");
  EXPECT_EQ(s.out, "runs/sweeps/s");
  ASSERT_EQ(s.scenarios.size(), 2u);
  EXPECT_EQ(s.scenarios[1].name, "pyramid-3d");
  EXPECT_TRUE(fs::equivalent(s.scenarios[1].file, kShipped + "/pyramid-3d.yaml"));
  const auto cells = expand(s);
  ASSERT_EQ(cells.size(), 2u * 2 * 2 * 2);
  // seed first: all of seed 3, then all of seed 5 (adding seeds keeps the numbers)
  EXPECT_EQ(cells[0].name(), "paper-2d/ppo/default/seed_3");
  EXPECT_EQ(cells[1].name(), "paper-2d/ppo/small/seed_3");
  EXPECT_EQ(cells[2].name(), "paper-2d/td3/default/seed_3");
  EXPECT_EQ(cells[8].name(), "paper-2d/ppo/default/seed_5");
  EXPECT_EQ(cells[15].index, 15);
  EXPECT_EQ(cells[3].config_file, (dir_ / "configs" / "small-td3.yaml").lexically_normal().string());
  EXPECT_EQ(cells[1].sets, (std::vector<std::string>{"train.threads=1", "train.eval_every=100"}));
  EXPECT_EQ(train_args(cells[1], "R", true),
            (std::vector<std::string>{"train", cells[1].scenario_file, "--algo", "ppo", "--seed", "3", "--steps", "500",
                                      "--config", cells[1].config_file, "--set", "train.threads=1", "--set",
                                      "train.eval_every=100", "--out", "R", "--resume"}));
  EXPECT_EQ(eval_args(s.eval, "R"), (std::vector<std::string>{"eval", "R", "--protocol", "full", "--episodes", "7",
                                                               "--policy", "best", "--seed", "11", "--force"}));
  EXPECT_EQ(train_args(cells[1], "R", false).back(), "--force");  // afresh: what a killed training left is replaced
  EXPECT_EQ(s.eval.json_name(), "eval_full_best.json");
  EXPECT_EQ(cells[1].spec_json(s.eval)["eval"]["episodes"], 7);
}

TEST_F(SweepSpecTest, DefaultsOneConfigSetAndSeedCount) {
  const SweepSpec s = load_sweep(write("name: x\nscenarios: [paper-2d]\nalgorithms: [sac]\nseeds: 3\n"), kShipped);
  EXPECT_EQ(s.configs.size(), 1u);
  EXPECT_EQ(s.configs[0].name, "default");
  EXPECT_EQ(s.seeds, (std::vector<std::int64_t>{0, 1, 2}));
  EXPECT_EQ(s.steps, 100000);
  EXPECT_EQ(s.eval.json_name(), "eval_full.json");
  EXPECT_EQ(s.eval.expected_episodes(), 100);
  EXPECT_EQ(expand(s).back().name(), "paper-2d/sac/default/seed_2");
}

TEST_F(SweepSpecTest, BadInputNamesFileLineColumnAndKey) {
  const std::string f = (dir_ / "s.yaml").string();
  const std::string base = "scenarios: [paper-2d]\nalgorithms: [ppo]\nseeds: 2\n";
  EXPECT_EQ(error_of(base + "trian: {steps: 5}\n"),
            f + ":4:1: trian: unknown key (did you mean 'train'?) (expected one of: name, out, scenarios, algorithms, "
                "configs, seeds, train, eval, aggregate)");
  EXPECT_EQ(error_of("scenarios: [paper-2d]\nalgorithms: [ppo, tdd3]\nseeds: 2\n"),
            f + ":2:19: algorithms[1]: unknown algorithm (got 'tdd3', did you mean 'td3'?, expected td3, sac or ppo)");
  EXPECT_EQ(error_of("scenarios: [paper-2d, nope]\nalgorithms: [ppo]\nseeds: 1\n"),
            f + ":1:23: scenarios[1]: no such scenario file (got 'nope', looked for " + kShipped + "/nope.yaml)");
  EXPECT_EQ(error_of("scenarios: [paper-2d]\nalgorithms: [ppo]\nseeds: [1, 1]\n"), f + ":3:12: seeds[1]: seed 1 is listed twice");
  EXPECT_EQ(error_of(base + "train: {set: [train.threads]}\n"),
            f + ":4:15: train.set[0]: expected key=value, e.g. train.threads=1 (got 'train.threads')");
  EXPECT_EQ(error_of(base + "train: {set: [ppo.n_stepz=5]}\n"),
            f + ":4:15: ppo.n_stepz: unknown key (did you mean 'ppo.n_steps'?)");
  EXPECT_EQ(error_of(base + "eval: {protocol: paper, episodes: 5}\n"),
            f + ":4:35: eval.episodes: the paper protocol has 2 runs x 5 episodes: leave episodes out");
  EXPECT_EQ(error_of(base + "configs: {a: {file: configs/none.yaml}}\n"),
            f + ":4:21: configs.a.file: no such config file (got 'configs/none.yaml', looked for " +
                (dir_ / "configs" / "none.yaml").string() + ")");
  EXPECT_NE(error_of("scenarios: [paper-2d]\nalgorithms: [td3]\nseeds: 1\nconfigs: {a: {file: configs/small-ppo.yaml}}\n")
                .find("configs.a.file: " + (dir_ / "configs" / "small-ppo.yaml").string() +
                      " is a config for ppo (its algo: ppo), but the sweep trains td3 with it"),
            std::string::npos);
  EXPECT_EQ(error_of(base + "configs: {\"a/b\": {}}\n"),
            f + ":4:18: configs.a/b: config set 'a/b' is not a plain name (expected letters, digits, '_', '-' or '.'; "
                "it names a directory)");
  EXPECT_EQ(error_of("scenarios: [paper-2d]\nalgorithms: [ppo]\nseeds: 0\n"),
            f + ":3:8: seeds: out of range (got 0, expected a number of seeds >= 1 or a list)");
  EXPECT_EQ(error_of(base + "aggregate: {bootstrap: 10}\n"),
            f + ":4:24: aggregate.bootstrap: out of range (got 10, expected >= 100 resamples)");
  EXPECT_EQ(error_of("algorithms: [ppo]\nseeds: 1\n"), f + ":1:1: scenarios: required key is missing");
  // A file name the file system refuses (longer than NAME_MAX: ENAMETOOLONG) is "no such file",
  // not a std::filesystem::filesystem_error (found by the sweep fuzzer).
  const std::string long_name(300, 'x');
  EXPECT_NE(error_of(base + "configs: {a: {file: " + long_name + ".yaml}}\n").find("configs.a.file: no such config file"),
            std::string::npos);
  EXPECT_NE(error_of("scenarios: [" + long_name + "]\nalgorithms: [ppo]\nseeds: 1\n").find("scenarios[0]: no such scenario file"),
            std::string::npos);
  // Limits across keys are checked before any cell runs, as `docksim train` checks them.
  const std::string big = error_of(base + "configs: {big: {set: [ppo.batch_size=100000]}}\n");
  EXPECT_EQ(big.rfind(f + ":4:", 0), 0u) << big;
  EXPECT_NE(big.find("configs.big: ppo with this config set: ppo.batch_size: larger than a rollout (got 100000"),
            std::string::npos)
      << big;
  EXPECT_EQ(error_of("scenarios: [paper-2d\n"), f + ":2:1: YAML syntax error: end of sequence flow not found");
}

}  // namespace
}  // namespace docksim::sweep
