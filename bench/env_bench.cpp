// Environment speed: steps/s of the docking tasks with random actions, one environment on one
// thread, and the vector environment (2 and 4 environments on 2 threads) in the same run.
// Counter "env_steps" = environment (control) steps per second, summed over environments.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <string>

#include "docksim/agents/baseline/los_pid.h"
#include "docksim/vec_env.h"

using namespace docksim;

namespace {

std::shared_ptr<const ScenarioDef> scenario(const char* name) {
  return std::make_shared<const ScenarioDef>(
      load_scenario(std::string(DOCKSIM_SOURCE_DIR) + "/scenarios/" + name + ".yaml"));
}

// With ->Threads(2): each thread steps its own environment (its own seeds), with no hand-over
// between them — how far the machine itself scales two environment loops (env_steps summed).
void BM_Env(benchmark::State& st, const char* name) {
  DockingEnv env(scenario(name));
  Rng rng(1 + static_cast<std::uint64_t>(st.thread_index()));
  env.reset(static_cast<std::uint64_t>(st.thread_index()));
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

// What a synchronous vector step can gain on 2 threads at best: the environments stepped one
// after another on one thread, as VecEnv steps them, each step of each environment timed. A batch
// waits for its slowest environment, and a step's cost varies (free water, contact). Counters,
// for 2 ideal threads (no hand-over cost): sync_bound_2threads = sum / max(slowest step, half the
// batch's sum), a bound on any schedule; list_schedule_2threads = sum / the finishing time of
// VecEnv's own schedule (ThreadPool::run_dynamic: each environment in index order to whichever
// thread is free first), the speedup that schedule would reach with free hand-overs.
void BM_SyncBound(benchmark::State& st, const char* name, int envs) {
  VecEnv vec(scenario(name), envs, 1);
  Rng rng(1);
  vec.reset(0);
  std::vector<std::vector<double>> a(static_cast<std::size_t>(envs), std::vector<double>(vec.action_space().size()));
  using Clock = std::chrono::steady_clock;
  double sum = 0.0, bound = 0.0, listed = 0.0;
  for (auto _ : st) {
    double batch = 0.0, slowest = 0.0, free_at[2] = {0.0, 0.0};
    for (int i = 0; i < envs; ++i) {
      auto& ai = a[static_cast<std::size_t>(i)];
      for (auto& x : ai) x = uniform(rng, -1.0, 1.0);
      Env& env = vec.env(i);
      const auto t0 = Clock::now();
      const StepResult r = env.step(ai);
      if (r.terminated || r.truncated) env.reset();
      const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
      batch += dt;
      slowest = std::max(slowest, dt);
      free_at[free_at[1] < free_at[0] ? 1 : 0] += dt;
    }
    sum += batch;
    bound += std::max(slowest, batch / 2.0);
    listed += std::max(free_at[0], free_at[1]);
  }
  st.counters["env_steps"] =
      benchmark::Counter(static_cast<double>(st.iterations()) * envs, benchmark::Counter::kIsRate);
  st.counters["sync_bound_2threads"] = sum / bound;
  st.counters["list_schedule_2threads"] = sum / listed;
}

// Free water: the paper-2d task with the station removed (nothing to collide with), random
// commands held 10 steps, a reset every 150 (the MuJoCo peer's protocol).
void BM_FreeWaterStep(benchmark::State& st) {
  ScenarioDef s = load_scenario(std::string(DOCKSIM_SOURCE_DIR) + "/scenarios/paper-2d.yaml");
  s.station.collisions = false;
  DockingEnv env(std::make_shared<const ScenarioDef>(std::move(s)));
  Rng rng(1);
  env.reset(0);
  std::vector<double> a(env.action_space().size());
  int k = 0;
  for (auto _ : st) {
    if (k % 10 == 0)
      for (auto& x : a) x = uniform(rng, -1.0, 1.0);
    const StepResult r = env.step(a);
    if (++k == 150 || r.terminated || r.truncated) {
      env.reset();
      k = 0;
    }
  }
  st.counters["env_steps"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}

// The docking phase: steps of the baseline's episodes while its nose is within 4 m of the goal
// (in and near the funnel, touching it), timed alone (manual time per step).
void BM_DockingPhaseStep(benchmark::State& st, const char* name) {
  DockingEnv env(scenario(name));
  agents::BaselineController c(env);
  StepResult r = env.reset(0);
  c.reset();
  using Clock = std::chrono::steady_clock;
  double free_substeps = 0.0;
  for (auto _ : st) {
    while (true) {
      if (r.terminated || r.truncated) {
        r = env.reset();
        c.reset();
      }
      const std::vector<double> a = c.act(r.obs);
      const bool near = env.nose_rel_S().norm() < 4.0;
      const auto t0 = Clock::now();
      r = env.step(a);
      const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
      if (near) {
        st.SetIterationTime(dt);
        free_substeps += env.state().free_substeps;
        break;
      }
    }
  }
  st.counters["env_steps"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  // The share of substeps run without Bullet's world (clear of every static cell by the clearance plus travel).
  st.counters["free_substep_share"] =
      free_substeps / (static_cast<double>(st.iterations()) * env.model().substeps_per_control);
}

}  // namespace

BENCHMARK(BM_FreeWaterStep)->UseRealTime();
BENCHMARK_CAPTURE(BM_DockingPhaseStep, paper2d, "paper-2d")->UseManualTime();
BENCHMARK_CAPTURE(BM_DockingPhaseStep, pyramid3d, "pyramid-3d")->UseManualTime();
BENCHMARK_CAPTURE(BM_Env, paper2d_1thread, "paper-2d")->UseRealTime();
BENCHMARK_CAPTURE(BM_Env, pyramid3d_1thread, "pyramid-3d")->UseRealTime();
BENCHMARK_CAPTURE(BM_Env, paper2d_free_2threads, "paper-2d")->Threads(2)->UseRealTime();
BENCHMARK_CAPTURE(BM_SyncBound, paper2d_2envs, "paper-2d", 2)->UseRealTime();
BENCHMARK_CAPTURE(BM_SyncBound, paper2d_8envs, "paper-2d", 8)->UseRealTime();
BENCHMARK_CAPTURE(BM_SyncBound, paper2d_32envs, "paper-2d", 32)->UseRealTime();
BENCHMARK_CAPTURE(BM_SyncBound, paper2d_64envs, "paper-2d", 64)->UseRealTime();
BENCHMARK_CAPTURE(BM_VecEnv, paper2d_2envs_2threads, "paper-2d", 2, 2)->UseRealTime();
BENCHMARK_CAPTURE(BM_VecEnv, pyramid3d_2envs_2threads, "pyramid-3d", 2, 2)->UseRealTime();
BENCHMARK_CAPTURE(BM_VecEnv, paper2d_4envs_2threads, "paper-2d", 4, 2)->UseRealTime();
BENCHMARK_CAPTURE(BM_VecEnv, paper2d_2envs_1thread, "paper-2d", 2, 1)->UseRealTime();

BENCHMARK_MAIN();
