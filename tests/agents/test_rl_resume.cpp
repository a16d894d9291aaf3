// Checkpoints and resume: a run of 2N steps straight and a run of N steps resumed to 2N give
// bit-identical policies and logs (wall-clock columns aside) for TD3, SAC and PPO, with the
// checkpoint mid-episode (and, for PPO, mid-rollout); a checkpoint loads into a fresh agent and
// saves back to the same bytes; resume refuses a changed configuration. On the docking task:
// an episode replays bit for bit (what mid-episode resume relies on), and TD3 resumes exactly.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "docksim/error.h"
#include "docksim/scenario.h"
#include "rl_test_util.h"
#include "docksim/agents/ppo.h"
#include "docksim/agents/sac.h"
#include "docksim/agents/td3.h"

namespace docksim::agents {
namespace {

using testing::read_text;
using testing::small_config;
using testing::TempDir;
using testing::train_toy;

// The CSV without the columns named in `drop` (the wall-clock ones).
std::string strip_columns(const std::string& csv, const std::vector<std::string>& drop) {
  std::istringstream in(csv);
  std::string line, out;
  std::vector<bool> keep;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (keep.empty())
      for (const auto& c : cells) keep.push_back(std::find(drop.begin(), drop.end(), c) == drop.end());
    for (std::size_t i = 0; i < cells.size(); ++i)
      if (i < keep.size() && keep[i]) out += cells[i] + ",";
    out += "\n";
  }
  return out;
}

void expect_same_runs(const std::string& a, const std::string& b) {
  EXPECT_EQ(read_text(a + "/policy.npz"), read_text(b + "/policy.npz")) << "final policies differ";
  const std::vector<std::string> wall = {"steps_per_s", "wall_time_s"};
  const std::string la = strip_columns(read_text(a + "/train_log.csv"), wall);
  EXPECT_GT(std::count(la.begin(), la.end(), '\n'), 10);
  EXPECT_EQ(la, strip_columns(read_text(b + "/train_log.csv"), wall));
  EXPECT_EQ(read_text(a + "/eval_log.csv"), read_text(b + "/eval_log.csv"));
}

// Resume does not need learning: smaller networks than the learning tests, for the sanitizers.
RunConfig tiny_config(const std::string& algo, std::int64_t steps, std::int64_t seed = 0) {
  RunConfig c = small_config(algo, steps, seed);
  c.of<Td3Config>().hidden_sizes = c.of<SacConfig>().hidden_sizes = c.of<PpoConfig>().hidden_sizes = {32};
  c.of<Td3Config>().batch_size = c.of<SacConfig>().batch_size = 32;
  return c;
}

void check_resume(const std::string& algo, std::int64_t n, std::int64_t n_step = 1) {
  TempDir a("straight"), b("resumed");
  RunConfig c = tiny_config(algo, 2 * n, 3);
  c.of<Td3Config>().n_step = c.of<SacConfig>().n_step = n_step;
  c.train.checkpoint_every = n;
  c.train.eval_every = n / 2;
  c.train.eval_episodes = 3;
  train_toy(c, a.str());
  RunConfig half = c;
  half.train.steps = n;
  train_toy(half, b.str());
  // A killed process may have logged past its last checkpoint: resume cuts that off.
  std::ofstream(b / "train_log.csv", std::ios::app) << "99999,1,0,0,0,0,0\n";
  train_toy(c, b.str(), /*resume=*/true);
  expect_same_runs(a.str(), b.str());
}

TEST(RlResume, Td3ResumeIsBitIdentical) { check_resume("td3", 700); }

// The thread count changes nothing: TD3 and SAC (twin critics side by side) and PPO with four
// environments (stepped in parallel) give the same bytes on 1 and 2 threads.
TEST(RlThreads, OneAndTwoThreadsTrainTheSameRun) {
  for (const char* algo : {"td3", "sac", "ppo"}) {
    TempDir a("one"), b("two");
    RunConfig c = tiny_config(algo, 600, 4);
    c.of<PpoConfig>().num_envs = 4;
    c.train.eval_every = 300;
    c.train.eval_episodes = 2;
    c.train.threads = 1;
    train_toy(c, a.str());
    c.train.threads = 2;
    train_toy(c, b.str());
    expect_same_runs(a.str(), b.str());
  }
}
// At the paper's network ([400, 300, 200, 100]) and batch sizes the large products also split
// across the two threads (nn/split.h, beside the twin critics): ten updates of TD3 (batch 100
// and 256) and SAC (256) leave every network, optimiser moment and buffer with the same bytes as
// on one thread.
template <class Agent, class Config>
std::vector<std::uint8_t> after_updates(Config c, int threads) {
  c.learning_starts = 300;
  Agent agent(c, 9, 3, 11);
  ThreadPool pool(threads);
  agent.set_thread_pool(&pool);
  nn::Rng rng(5);
  nn::Matrix obs(9, 1), act(3, 1), next(9, 1);
  std::vector<double> r(1);
  std::vector<std::uint8_t> term(1, 0), trunc(1, 0);
  for (int k = 0; k < 310; ++k) {  // 300 stored, then one update per step
    nn::fill_uniform<float>(obs, rng, -5, 5);
    nn::fill_uniform<float>(act, rng, -1, 1);
    nn::fill_uniform<float>(next, rng, -5, 5);
    r[0] = nn::uniform(rng, -300, 0);
    term[0] = k % 50 == 49;
    agent.normalizer().update(next);
    agent.observe({obs, act, r, term, trunc, next, next});
  }
  Archive ar;
  agent.save(ar);
  return ar.to_bytes();
}

TEST(RlThreads, PaperSizedUpdatesGiveTheSameBytesOnTwoThreads) {
  for (const std::int64_t batch : {100, 256}) {
    Td3Config t;
    t.batch_size = batch;
    t.policy_delay = 1;  // an actor step every update
    EXPECT_EQ((after_updates<Td3Agent>(t, 1)), (after_updates<Td3Agent>(t, 2))) << "TD3, batch " << batch;
  }
  SacConfig c;
  EXPECT_EQ((after_updates<SacAgent>(c, 1)), (after_updates<SacAgent>(c, 2))) << "SAC";
}

TEST(RlResume, Td3ResumedTwiceWithoutEvaluationsInBetweenIsBitIdentical) {
  // The second checkpoint comes after a resume that wrote no evaluation row: the recorded log
  // lengths must still be the files' lengths.
  TempDir a("straight"), b("resumed");
  RunConfig c = tiny_config("td3", 900, 5);
  c.train.checkpoint_every = 300;
  c.train.eval_every = 0;
  c.train.eval_episodes = 2;
  train_toy(c, a.str());
  for (std::int64_t steps : {300, 600}) {
    RunConfig part = c;
    part.train.steps = steps;
    train_toy(part, b.str(), steps > 300);
  }
  train_toy(c, b.str(), true);
  expect_same_runs(a.str(), b.str());
}
TEST(RlResume, SacResumeIsBitIdentical) { check_resume("sac", 700); }
// With n-step returns the checkpoint (mid-episode) holds transitions still in their windows.
TEST(RlResume, Td3WithFourStepReturnsResumesBitIdentically) { check_resume("td3", 700, 4); }
TEST(RlResume, SacWithFourStepReturnsResumesBitIdentically) { check_resume("sac", 700, 4); }

// A checkpoint written before td3.n_step and sac.n_step existed (its configuration lacks them)
// resumes as the one-step run it was.
TEST(RlResume, ACheckpointFromBeforeNStepReturnsResumesAsOneStep) {
  TempDir a("straight"), b("old");
  RunConfig c = tiny_config("td3", 800, 4);
  c.train.checkpoint_every = 400;
  train_toy(c, a.str());
  RunConfig half = c;
  half.train.steps = 400;
  train_toy(half, b.str());
  Archive old = Archive::load(b / "checkpoint.npz");
  ASSERT_EQ(old.meta.at("config").erase("td3.n_step") + old.meta.at("config").erase("sac.n_step"), 2u);
  old.save(b / "checkpoint.npz");
  EXPECT_EQ(read_run_config(b.str()).of<Td3Config>().n_step, 1);
  train_toy(c, b.str(), /*resume=*/true);
  expect_same_runs(a.str(), b.str());
}
TEST(RlResume, PpoResumeMidRolloutIsBitIdentical) { check_resume("ppo", 700); }  // rollouts of 512

TEST(RlResume, SameSeedSameRunOtherSeedOtherRun) {
  TempDir a("a"), b("b"), c("c");
  train_toy(tiny_config("td3", 500, 1), a.str());
  train_toy(tiny_config("td3", 500, 1), b.str());
  train_toy(tiny_config("td3", 500, 2), c.str());
  EXPECT_EQ(read_text(a / "policy.npz"), read_text(b / "policy.npz"));
  EXPECT_NE(read_text(a / "policy.npz"), read_text(c / "policy.npz"));
}

TEST(RlResume, CheckpointLoadsIntoAFreshAgentAndSavesTheSameArrays) {
  for (const std::string algo : {"td3", "sac", "ppo"}) {
    TempDir dir(algo);
    const RunConfig c = tiny_config(algo, 900);
    train_toy(c, dir.str());
    const Archive saved = Archive::load(dir / "checkpoint.npz");
    auto agent = make_agent(c, 2, 2);
    agent->load(saved);
    Archive again;
    agent->save(again);
    again.save(dir / "again.npz");
    const Archive back = Archive::load(dir / "again.npz");
    int compared = 0;
    for (const auto& a : read_npz(dir / "again.npz")) {
      if (a.name == "meta") continue;
      EXPECT_EQ(a.bytes, saved.get(a.name).bytes) << algo << " " << a.name;
      ++compared;
    }
    EXPECT_GT(compared, 10) << algo;
    EXPECT_EQ(back.meta.at(algo), saved.meta.at(algo)) << algo;
    EXPECT_EQ(back.meta.at("agent"), saved.meta.at("agent")) << algo;
  }
}

TEST(RlResume, RefusesAChangedConfigurationAndAMissingCheckpoint) {
  TempDir dir("cfg");
  RunConfig c = small_config("td3", 400);
  train_toy(c, dir.str());
  c.of<Td3Config>().batch_size = 32;
  c.train.steps = 800;  // steps may change, batch_size may not
  try {
    train_toy(c, dir.str(), true);
    ADD_FAILURE() << "resume accepted a changed td3.batch_size";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.key_path(), "td3.batch_size");
    EXPECT_NE(std::string(e.what()).find("got 32, expected 64"), std::string::npos) << e.what();
  }
  TempDir empty("none");
  EXPECT_THROW(train_toy(small_config("td3", 10), empty.str(), true), LoadError);
}

// ---- the docking environment --------------------------------------------------------------
std::shared_ptr<const ScenarioDef> paper_2d() {
  static auto s = std::make_shared<const ScenarioDef>(load_scenario(std::string(DOCKSIM_SOURCE_DIR) + "/scenarios/paper-2d.yaml"));
  return s;
}

TEST(RlResume, DockingEpisodesReplayBitForBitInAUsedOrFreshEnvironment) {
  DockingEnv used(paper_2d()), fresh(paper_2d());
  nn::Rng rng(4);
  std::vector<std::vector<double>> actions(60, std::vector<double>(3));
  for (auto& a : actions)
    for (auto& v : a) v = nn::uniform(rng, -1, 1);
  for (int k = 0; k < 3; ++k) {  // history: whole episodes with other seeds
    used.reset(100 + k);
    for (const auto& a : actions) used.step(a);
  }
  StepResult ru = used.reset(7), rf = fresh.reset(7);
  EXPECT_EQ(ru.obs, rf.obs);
  for (const auto& a : actions) {
    ru = used.step(a);
    rf = fresh.step(a);
    ASSERT_EQ(ru.obs, rf.obs);
    ASSERT_EQ(ru.reward, rf.reward);
  }
}

// A small TD3 on the paper task, checkpointed half way, without periodic evaluations.
RunConfig small_docking_td3(std::int64_t steps) {
  RunConfig c = small_config("td3", steps);
  c.of<Td3Config>().hidden_sizes = {16};
  c.of<Td3Config>().batch_size = 16;
  c.of<Td3Config>().learning_starts = 50;
  c.train.checkpoint_every = steps / 2;
  c.train.eval_every = 0;
  c.train.eval_episodes = 1;
  return c;
}

// Trains c on the paper task straight into a, and to half its steps then resumed into b; expects
// the same policy and log. Returns the half-way checkpoint's first environment (its episode under way).
nlohmann::json expect_docking_resume(const RunConfig& c, const TempDir& a, const TempDir& b) {
  TrainOptions o;
  o.make_env = docking_env_factory(paper_2d());
  o.run_dir = a.str();
  train(c, o);
  RunConfig half = c;
  half.train.steps = c.train.steps / 2;
  o.run_dir = b.str();
  train(half, o);
  const nlohmann::json env0 = Archive::load(b / "checkpoint.npz").meta.at("trainer").at("envs").at(0);
  EXPECT_GT(env0.at("length").get<int>(), 0) << "checkpoint not mid-episode";
  o.resume = true;
  train(c, o);
  EXPECT_EQ(read_text(a / "policy.npz"), read_text(b / "policy.npz"));
  const std::vector<std::string> wall = {"steps_per_s", "wall_time_s"};
  EXPECT_EQ(strip_columns(read_text(a / "train_log.csv"), wall), strip_columns(read_text(b / "train_log.csv"), wall));
  return env0;
}

TEST(RlResume, Td3OnThePaperTaskResumesMidEpisodeBitIdentically) {
  TempDir a("a"), b("b");
  expect_docking_resume(small_docking_td3(240), a, b);
}

// The start-distance curriculum (train.curriculum_steps) on the docking task: the checkpoint keeps
// each episode's start scale, so a run resumed mid-episode and mid-curriculum is the straight run
// bit for bit; the curriculum changes the run; an environment without start distances refuses it.
TEST(RlResume, Td3WithAStartCurriculumResumesMidEpisodeBitIdentically) {
  TempDir a("ca"), b("cb"), plain("cp");
  RunConfig c = small_docking_td3(400);
  c.train.curriculum_steps = 600;
  c.train.curriculum_start = 0.4;
  const double f = expect_docking_resume(c, a, b).at("start_scale").get<double>();
  EXPECT_GT(f, 0.4);
  EXPECT_LT(f, 1.0) << "checkpoint not mid-curriculum";
  RunConfig off = c;
  off.train.curriculum_steps = 0;
  TrainOptions o;
  o.make_env = docking_env_factory(paper_2d());
  o.run_dir = plain.str();
  train(off, o);
  const std::vector<std::string> wall = {"steps_per_s", "wall_time_s"};
  EXPECT_NE(strip_columns(read_text(a / "train_log.csv"), wall), strip_columns(read_text(plain / "train_log.csv"), wall));

  TempDir toy("ct");
  RunConfig t = tiny_config("td3", 100);
  t.train.curriculum_steps = 50;
  try {
    train_toy(t, toy.str());
    ADD_FAILURE() << "a curriculum on the toy task (no start distance) was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("train.curriculum_steps: this environment has no start distance"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace docksim::agents
