// Helpers shared by the RL tests: small configurations, temporary run directories, files.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "docksim/agents/toy_env.h"
#include "docksim/agents/trainer.h"
#include "docksim/agents/ppo.h"
#include "docksim/agents/sac.h"
#include "docksim/agents/td3.h"

namespace docksim::agents::testing {

// A fresh directory under the system temp dir, removed at the end of the test.
class TempDir {
 public:
  explicit TempDir(const std::string& name) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("docksim_" + std::string(info ? info->name() : "t") + "_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string str() const { return path_.string(); }
  std::string operator/(const std::string& f) const { return (path_ / f).string(); }

 private:
  std::filesystem::path path_;
};

inline std::string read_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// Small networks and quick schedules for the toy task.
inline RunConfig small_config(const std::string& algo, std::int64_t steps, std::int64_t seed = 0) {
  RunConfig c;
  c.algo = algo;
  c.train.steps = steps;
  c.train.seed = seed;
  c.train.eval_every = 0;
  c.train.eval_episodes = 20;
  c.train.checkpoint_every = 0;
  c.of<Td3Config>().hidden_sizes = {64, 64};
  c.of<Td3Config>().batch_size = 64;
  c.of<Td3Config>().learning_starts = 300;
  c.of<SacConfig>().hidden_sizes = {64, 64};
  c.of<SacConfig>().batch_size = 64;
  c.of<SacConfig>().learning_starts = 300;
  c.of<PpoConfig>().hidden_sizes = {64, 64};
  c.of<PpoConfig>().n_steps = 256;
  c.of<PpoConfig>().batch_size = 64;
  c.of<PpoConfig>().num_envs = 2;
  return c;
}

inline TrainResult train_toy(const RunConfig& c, const std::string& dir, bool resume = false,
                             const PointReachDef& def = {}) {
  TrainOptions o;
  o.make_env = point_reach_factory(def);
  o.run_dir = dir;
  o.resume = resume;
  return train(c, o);
}

}  // namespace docksim::agents::testing
