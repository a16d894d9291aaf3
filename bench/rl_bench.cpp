// Deep-RL speed: one gradient update of TD3 at batch 100 and 256 (and SAC at 256, one PPO
// rollout update) with the paper's [400, 300, 200, 100] networks on the planar task's sizes
// (9 observations, 3 actions), and the wall clock of `docksim train --algo td3 --steps 10000`
// (environment steps + updates, 1000 random steps first, logging and the final evaluation and
// checkpoint). The in-run baseline is one control step of the environment itself.
// Counters (every benchmark has both, as the CSV output requires; 0 where they do not apply):
// "env_steps" = environment steps per second, "updates" = gradient updates per second.
#include <benchmark/benchmark.h>

#include "docksim/thread_pool.h"

#include <filesystem>

#include "docksim/scenario.h"
#include "docksim/agents/nn/allocator.h"
#include "docksim/agents/ppo.h"
#include "docksim/agents/sac.h"
#include "docksim/agents/td3.h"
#include "docksim/agents/trainer.h"

using namespace docksim;
using namespace docksim::agents;

namespace {

void rates(benchmark::State& st, double env_steps, double updates) {
  st.counters["env_steps"] = benchmark::Counter(env_steps, benchmark::Counter::kIsRate);
  st.counters["updates"] = benchmark::Counter(updates, benchmark::Counter::kIsRate);
}

const bool kAllocatorTuned = nn::tune_allocator();  // as the CLI does

std::shared_ptr<const ScenarioDef> paper_2d() {
  static auto s = std::make_shared<const ScenarioDef>(load_scenario(std::string(DOCKSIM_SOURCE_DIR) + "/scenarios/paper-2d.yaml"));
  return s;
}

// Random transitions of the planar task's sizes, observed by the agent (no updates yet).
void fill(Agent& agent, int n) {
  nn::Rng rng(1);
  nn::Matrix obs(9, 1), act(3, 1), next(9, 1);
  std::vector<double> r(1);
  std::vector<std::uint8_t> term(1, 0), trunc(1, 0);
  for (int k = 0; k < n; ++k) {
    nn::fill_uniform<float>(obs, rng, -5, 5);
    nn::fill_uniform<float>(act, rng, -1, 1);
    nn::fill_uniform<float>(next, rng, -5, 5);
    r[0] = nn::uniform(rng, -300, 0);
    term[0] = k % 100 == 99;
    agent.normalizer().update(next);
    agent.observe({obs, act, r, term, trunc, next, next});
  }
}

void BM_EnvStep(benchmark::State& st) {
  DockingEnv env(paper_2d());
  env.reset(0);
  nn::Rng rng(2);
  std::vector<double> a(3);
  for (auto _ : st) {
    for (auto& v : a) v = nn::uniform(rng, -1, 1);
    const StepResult r = env.step(a);
    if (r.terminated || r.truncated) env.reset();
  }
  rates(st, static_cast<double>(st.iterations()), 0);
}

// range(0): batch size; range(1): threads (the twin critics side by side on 2).
void BM_Td3Update(benchmark::State& st) {
  Td3Config c;
  c.batch_size = st.range(0);
  c.learning_starts = 1 << 30;  // observe() only stores
  Td3Agent agent(c, 9, 3, 1);
  ThreadPool pool(static_cast<int>(st.range(1)));
  agent.set_thread_pool(&pool);
  fill(agent, 10000);
  for (auto _ : st) agent.update();
  rates(st, 0, static_cast<double>(st.iterations()));
}

void BM_SacUpdate(benchmark::State& st) {
  SacConfig c;
  c.batch_size = st.range(0);
  c.learning_starts = 1 << 30;
  SacAgent agent(c, 9, 3, 1);
  ThreadPool pool(static_cast<int>(st.range(1)));
  agent.set_thread_pool(&pool);
  fill(agent, 10000);
  for (auto _ : st) agent.update();
  rates(st, 0, static_cast<double>(st.iterations()));
}

// One PPO learning phase: 10 epochs of 32 minibatches of 64 over a 2048-step rollout.
void BM_PpoRolloutUpdate(benchmark::State& st) {
  PpoConfig c;
  PpoAgent agent(c, 9, 3, 1);
  nn::Rng rng(3);
  nn::Matrix obs(9, 1), act;
  std::vector<double> r(1);
  std::vector<std::uint8_t> term(1, 0), trunc(1, 0);
  for (auto _ : st) {
    for (int k = 0; k < c.n_steps; ++k) {  // the 2048th observe() runs the update
      nn::fill_uniform<float>(obs, rng, -5, 5);
      agent.act(obs, act);
      r[0] = nn::uniform(rng, -300, 0);
      agent.observe({obs, act, r, term, trunc, obs, obs});
    }
  }
  rates(st, 0, static_cast<double>(st.iterations()));
}

// `docksim train scenarios/paper-2d.yaml --algo td3 --steps 10000` with the default config
// (range(0): train.threads).
void BM_Td3Train1e4(benchmark::State& st) {
  const auto dir = std::filesystem::temp_directory_path() / "docksim_rl_bench";
  double steps = 0;
  for (auto _ : st) {
    RunConfig c;
    c.algo = "td3";
    c.train.steps = 10000;
    c.train.threads = st.range(0);
    TrainOptions o;
    o.make_env = docking_env_factory(paper_2d());
    o.run_dir = dir.string();
    steps += static_cast<double>(train(c, o).steps);
  }
  std::filesystem::remove_all(dir);
  rates(st, steps, 0.9 * steps);  // every step after the 1000 random ones of 10000 runs one update
}

}  // namespace

BENCHMARK(BM_EnvStep);
BENCHMARK(BM_Td3Update)->Args({100, 1})->Args({256, 1})->Args({100, 2})->Args({256, 2})->ArgNames({"batch", "threads"})
    ->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SacUpdate)->Args({256, 1})->Args({256, 2})->ArgNames({"batch", "threads"})->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_PpoRolloutUpdate)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Td3Train1e4)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

BENCHMARK_MAIN();
