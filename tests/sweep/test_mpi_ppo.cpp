// Data-parallel PPO over MPI (agents/include/docksim/agents/data_parallel.h, ppo.h, trainer.h), run by CTest as
// `mpirun -n 2 docksim_mpi_tests`: every rank steps its own environments, yet after every update
// the parameters, the optimiser state and the merged observation and return statistics are
// bit-identical on all ranks; the averaged update differs from what rank 0 would learn alone; the trainer's run
// over the ranks resumes bit-identically from rank 0's checkpoint.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "docksim/agents/mpi/mpi_world.h"
#include "docksim/agents/toy_env.h"
#include "docksim/agents/trainer.h"
#include "docksim/agents/ppo.h"

namespace docksim::agents {
namespace {

namespace fs = std::filesystem;

mpi::MpiWorld* g_world = nullptr;

// Every rank's bytes equal rank 0's (compared on rank 0, the verdict shared).
bool same_on_every_rank(const std::vector<std::uint8_t>& mine) {
  const auto all = g_world->gather_bytes(mine);
  bool same = true;
  for (const auto& b : all) same = same && b == all[0];
  return !g_world->any(g_world->rank() == 0 && !same);
}

std::vector<std::uint8_t> state_bytes(PpoAgent& agent, const std::vector<std::string>& names) {
  Archive ar;
  agent.save(ar);
  std::vector<std::uint8_t> out;
  for (const auto& n : names) {
    const auto& a = ar.get(n);
    out.insert(out.end(), a.bytes.begin(), a.bytes.end());
  }
  return out;
}

PpoConfig small_ppo() {
  PpoConfig c;
  c.hidden_sizes = {16, 16};
  c.n_steps = 32;  // per rank (the trainer divides the configured n_steps by the ranks)
  c.batch_size = 8;
  c.num_envs = 2;
  c.n_epochs = 2;
  return c;
}

// Rollouts of the toy task on each rank (its own environments and seeds) through the agent.
void train_agent(PpoAgent& agent, int rollouts, std::uint64_t env_seed) {
  const int N = agent.num_envs();
  std::vector<PointReachEnv> envs(static_cast<std::size_t>(N));
  nn::Matrix obs(2, N), actions, next(2, N);
  for (int i = 0; i < N; ++i) {
    const auto r = envs[static_cast<std::size_t>(i)].reset(env_seed + static_cast<std::uint64_t>(i));
    obs.col(i) = nn::ConstVecMap<float>(r.obs.data(), 2);
  }
  for (int t = 0; t < rollouts * 32; ++t) {
    agent.act(obs, actions);
    std::vector<double> rewards(static_cast<std::size_t>(N));
    std::vector<std::uint8_t> term(static_cast<std::size_t>(N)), trunc(static_cast<std::size_t>(N));
    for (int i = 0; i < N; ++i) {
      const double a[2] = {actions(0, i), actions(1, i)};
      auto r = envs[static_cast<std::size_t>(i)].step(a);
      rewards[static_cast<std::size_t>(i)] = r.reward;
      term[static_cast<std::size_t>(i)] = r.terminated;
      trunc[static_cast<std::size_t>(i)] = r.truncated;
      if (r.terminated || r.truncated) r = envs[static_cast<std::size_t>(i)].reset(std::nullopt);
      next.col(i) = nn::ConstVecMap<float>(r.obs.data(), 2);
    }
    agent.observe({obs, actions, rewards, term, trunc, next, next});
    obs = next;
  }
}

const std::vector<std::string> kNetworks = {"ppo.policy.mean.layers.0.weight", "ppo.policy.mean.layers.2.bias",
                                            "ppo.policy.log_std", "ppo.value.layers.1.weight"};

TEST(MpiPpo, ParametersStayIdenticalOnEveryRank) {
  ASSERT_EQ(g_world->size(), 2) << "run under mpirun -n 2";
  // Different seeds per rank: different initial networks (until rank 0's are broadcast),
  // different action noise, different environments.
  PpoAgent agent(small_ppo(), 2, 2, 100 + static_cast<std::uint64_t>(g_world->rank()));
  agent.set_data_parallel(g_world);
  EXPECT_TRUE(same_on_every_rank(state_bytes(agent, kNetworks))) << "rank 0's parameters are broadcast";
  train_agent(agent, 4, 1000 * static_cast<std::uint64_t>(g_world->rank() + 1));
  // PPO itself checks a fingerprint after every update; here every byte of the networks, of
  // Adam's moments and of the return statistics (merged at each rollout's end) is compared.
  Archive ar;
  agent.save(ar);
  std::vector<std::string> all = kNetworks;
  for (const char* n : {"ppo.opt.m.0", "ppo.opt.v.0", "ppo.opt.m.2", "ppo.reward_mean", "ppo.reward_var",
                        "ppo.reward_base_var", "ppo.obs_base_mean"}) {
    EXPECT_TRUE(ar.has(n)) << n;
    all.push_back(n);
  }
  EXPECT_TRUE(same_on_every_rank(state_bytes(agent, all)));
  // ... while what each rank collected differs (its own rollout).
  EXPECT_FALSE(same_on_every_rank(state_bytes(agent, {"ppo.rollout.obs"})));
}

TEST(MpiPpo, TheAveragedUpdateIsNotRankZerosAlone) {
  PpoAgent together(small_ppo(), 2, 2, 100 + static_cast<std::uint64_t>(g_world->rank()));
  together.set_data_parallel(g_world);
  train_agent(together, 2, 1000 * static_cast<std::uint64_t>(g_world->rank() + 1));
  PpoAgent alone(small_ppo(), 2, 2, 100);  // rank 0's seed and data, no other rank
  train_agent(alone, 2, 1000);
  if (g_world->rank() == 0) {
    EXPECT_NE(state_bytes(together, kNetworks), state_bytes(alone, kNetworks));
  }
}

std::string read(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(MpiPpo, TrainerRunOverRanksResumesBitIdentically) {
  // Rank 0 picks the directories; every rank uses them.
  const std::string base = g_world->broadcast_text(
      (fs::temp_directory_path() / ("docksim_mpi_ppo_" + std::to_string(::getpid()))).string());
  RunConfig c;
  c.algo = "ppo";
  c.of<PpoConfig>() = small_ppo();
  c.of<PpoConfig>().n_steps = 64;     // 32 per rank
  c.of<PpoConfig>().batch_size = 16;  // 8 per rank
  c.train.eval_every = 0;
  c.train.eval_episodes = 3;
  c.train.checkpoint_every = 0;
  c.train.threads = 1;
  auto run = [&](const std::string& dir, std::int64_t steps, bool resume) {
    RunConfig r = c;
    r.train.steps = steps;
    TrainOptions o;
    o.make_env = point_reach_factory();
    o.run_dir = dir;
    o.resume = resume;
    o.parallel = g_world;
    return train(r, o);
  };
  run(base + "/straight", 600, false);
  run(base + "/resumed", 300, false);  // mid-rollout: 300 steps = 75 per environment
  const TrainResult r = run(base + "/resumed", 600, true);
  EXPECT_EQ(r.steps, 600);
  if (g_world->rank() == 0) {
    EXPECT_EQ(read(base + "/straight/policy.npz"), read(base + "/resumed/policy.npz"));
    EXPECT_EQ(read(base + "/straight/eval_log.csv"), read(base + "/resumed/eval_log.csv"));
    EXPECT_NE(read(base + "/straight/config.json").find("\"mpi_ranks\": 2"), std::string::npos);
    // Rank 1's own state, inside rank 0's checkpoint: the same networks, optimiser and merged
    // statistics as rank 0's, its own environments.
    const Archive main = Archive::load(base + "/straight/checkpoint.npz");
    const Archive one = Archive::from_bytes(main.get("mpi.rank.1").bytes, "rank 1");
    for (const std::string n : {"ppo.policy.mean.layers.0.weight", "ppo.policy.log_std", "ppo.value.layers.2.bias",
                                "ppo.opt.m.1", "ppo.opt.v.2", "ppo.obs_base_mean", "ppo.obs_base_var", "ppo.reward_base_var"})
      EXPECT_EQ(main.get(n).bytes, one.get(n).bytes) << n;
    // Mid-rollout each rank's statistics also hold its own observations since the last merge.
    EXPECT_NE(main.get("agent.obs_mean").bytes, one.get("agent.obs_mean").bytes);
    EXPECT_NE(main.get_matrix("trainer.obs"), one.get_matrix("trainer.obs"));
    EXPECT_EQ(main.meta["trainer"]["episodes"], one.meta["trainer"]["episodes"]);
  }
  g_world->any(false);  // everyone done with the files
  if (g_world->rank() == 0) fs::remove_all(base);
}

}  // namespace
}  // namespace docksim::agents

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  docksim::mpi::MpiWorld world;
  docksim::agents::g_world = &world;
  if (world.rank() != 0) {  // one report: rank 0's (a failure on any rank fails mpirun)
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  const int rc = RUN_ALL_TESTS();
  return world.any(rc != 0) ? 1 : 0;
}
