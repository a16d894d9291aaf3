// Memory of the vector environment: the peak resident set of this process (VmHWM) after making
// N environments (one VecEnv on 2 threads) and stepping each 150 times, N = 1 then 64. Its own
// program (bench/run.sh runs each program as one process), so the peak is not another
// benchmark's: the memory per environment beyond the first is (rss_MB(64) - rss_MB(1)) / 63.
// The station mesh, the map and the model are shared between the environments.
#include <benchmark/benchmark.h>

#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "docksim/vec_env.h"

using namespace docksim;

namespace {

std::shared_ptr<const ScenarioDef> scenario(const char* name) {
  return std::make_shared<const ScenarioDef>(
      load_scenario(std::string(DOCKSIM_SOURCE_DIR) + "/scenarios/" + name + ".yaml"));
}

double peak_rss_mb() {
  std::ifstream f("/proc/self/status");
  for (std::string line; std::getline(f, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0.0;
}

void BM_VecEnvMemory(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  const double before = peak_rss_mb();
  for (auto _ : st) {
    VecEnv vec(scenario("paper-2d"), n, 2);
    vec.reset(0);
    std::vector<std::vector<double>> a(static_cast<std::size_t>(n), std::vector<double>(vec.action_space().size(), 0.3));
    for (int k = 0; k < 150; ++k) vec.step(a);
    st.counters["rss_MB"] = peak_rss_mb();
  }
  st.counters["rss_before_MB"] = before;
}

}  // namespace

BENCHMARK(BM_VecEnvMemory)->Arg(1)->Arg(64)->Iterations(1)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
