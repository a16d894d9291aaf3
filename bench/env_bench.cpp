// Environment speed: steps/s of the docking tasks with random actions, one environment on one
// thread, and the vector environment (2 and 4 environments on 2 threads) in the same run.
// Counter "env_steps" = environment (control) steps per second, summed over environments.
#include <benchmark/benchmark.h>

#include "docksim/vec_env.h"

using namespace docksim;

namespace {

std::shared_ptr<const ScenarioDef> scenario(const char* name) {
  return std::make_shared<const ScenarioDef>(
      load_scenario(std::string(DOCKSIM_SOURCE_DIR) + "/scenarios/" + name + ".yaml"));
}

void BM_Env(benchmark::State& st, const char* name) {
  DockingEnv env(scenario(name));
  Rng rng(1);
  env.reset(0);
  std::vector<double> a(env.action_space().size());
  for (auto _ : st) {
    for (auto& x : a) x = uniform(rng, -1.0, 1.0);
    const StepResult r = env.step(a);
    if (r.terminated || r.truncated) env.reset();
  }
  st.counters["env_steps"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}

void BM_VecEnv(benchmark::State& st, const char* name, int envs, int threads) {
  VecEnv vec(scenario(name), envs, threads);
  Rng rng(1);
  vec.reset(0);
  std::vector<std::vector<double>> a(static_cast<std::size_t>(envs), std::vector<double>(vec.action_space().size()));
  for (auto _ : st) {
    for (auto& ai : a)
      for (auto& x : ai) x = uniform(rng, -1.0, 1.0);
    vec.step(a);
  }
  st.counters["env_steps"] =
      benchmark::Counter(static_cast<double>(st.iterations()) * envs, benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK_CAPTURE(BM_Env, paper2d_1thread, "paper-2d")->UseRealTime();
BENCHMARK_CAPTURE(BM_Env, pyramid3d_1thread, "pyramid-3d")->UseRealTime();
BENCHMARK_CAPTURE(BM_VecEnv, paper2d_2envs_2threads, "paper-2d", 2, 2)->UseRealTime();
BENCHMARK_CAPTURE(BM_VecEnv, pyramid3d_2envs_2threads, "pyramid-3d", 2, 2)->UseRealTime();
BENCHMARK_CAPTURE(BM_VecEnv, paper2d_4envs_2threads, "paper-2d", 4, 2)->UseRealTime();
BENCHMARK_CAPTURE(BM_VecEnv, paper2d_2envs_1thread, "paper-2d", 2, 1)->UseRealTime();

BENCHMARK_MAIN();
