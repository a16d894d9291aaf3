// Sensing speed: one environment step of the sonar-2d scenario without sensors (the in-run
// baseline), then the same scenario and run with its sensors replaced by one 64-beam fan, seen
// or only logged; and the rays/s of a 64-beam scan from positions along the docking approach.
// Counters: "control_steps" = environment steps per second, "rays" = rays cast per second.
#include <benchmark/benchmark.h>

#include <numbers>

#include "docksim/env.h"
#include "docksim/kinematics.h"

using namespace docksim;

namespace {

ScenarioDef scenario(const char* name) {
  return load_scenario(std::string(DOCKSIM_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
}
ScenarioDef base_scenario() { return scenario("sonar-2d"); }

// One 64-beam multibeam fan (120 deg, 20 m, 5 cm noise, 10 Hz: scans at every 0.5 s step).
SensorDef fan64() {
  SensorDef s;
  s.name = "fan64";
  s.sonar.type = SonarDef::Type::kMultibeamFan;
  s.sonar.position_B = Vec3(1.2, 0.0, 0.0);
  s.sonar.beams = 64;
  s.sonar.fov = 120.0 * std::numbers::pi / 180.0;
  s.sonar.max_range = 20.0;
  s.sonar.range_noise_std = 0.05;
  s.sonar.update_rate_hz = 10.0;
  return s;
}

// Random actions (uniform in [-1, 1], as an agent early in training), a reset every 16 steps (and
// at episode ends) so the vehicle stays in open water near its start: steps with contacts cost
// milliseconds in Bullet and would drown the sensor's cost. Same actions with and without sonar
// (its noise has its own stream), so the difference between rows is the sonar's cost.
void BM_EnvStep(benchmark::State& st, const char* name, int sensors, bool observe) {
  ScenarioDef s = scenario(name);
  s.sensors.clear();
  if (sensors > 0) s.sensors.push_back(fan64());
  s.task.observe_sonar = observe;
  DockingEnv env(std::make_shared<const ScenarioDef>(s));
  Rng rng(1);
  env.reset(1);
  std::vector<double> a(env.action_space().size());
  std::int64_t k = 0;
  for (auto _ : st) {
    for (auto& x : a) x = uniform(rng, -1.0, 1.0);
    const StepResult r = env.step(a);
    benchmark::DoNotOptimize(r.obs.data());
    if (r.terminated || r.truncated || ++k % 16 == 0) env.reset();
  }
  st.counters["control_steps"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["obs"] = static_cast<double>(env.observation_space().size());
}

// A 64-beam scan (with noise) from 64 poses on the approach, 3-9 m in front of the station.
void BM_Scan64(benchmark::State& st) {
  const ScenarioDef s = base_scenario();
  const Sonar sonar(fan64().sonar, scenario_map(s));
  std::vector<Vec3> p;
  std::vector<Quat> q;
  Rng pose_rng(3);
  for (int i = 0; i < 64; ++i) {
    p.emplace_back(uniform(pose_rng, -9.0, -3.0), uniform(pose_rng, -3.0, 3.0), 2.0);
    q.push_back(quat_from_euler(0, 0, uniform(pose_rng, -0.6, 0.6)));
  }
  std::vector<double> ranges(64);
  Rng rng(5);
  std::size_t k = 0;
  for (auto _ : st) {
    sonar.scan(p[k % 64], q[k % 64], rng, ranges);
    benchmark::DoNotOptimize(ranges.data());
    ++k;
  }
  st.counters["rays"] = benchmark::Counter(static_cast<double>(st.iterations() * 64), benchmark::Counter::kIsRate);
}

// Building the sonar-2d map (station, pile, box, flat seabed over 22 m x 22 m at 5 cm).
void BM_BuildMap(benchmark::State& st) {
  const ScenarioDef s = base_scenario();
  for (auto _ : st) {
    const OccupancyMap m(s.map_scene);
    benchmark::DoNotOptimize(&m);
  }
}

}  // namespace

BENCHMARK_CAPTURE(BM_EnvStep, no_sonar, "sonar-2d", 0, false);
BENCHMARK_CAPTURE(BM_EnvStep, fan64_observed, "sonar-2d", 1, true);
BENCHMARK_CAPTURE(BM_EnvStep, fan64_logged_only, "sonar-2d", 1, false);
BENCHMARK_CAPTURE(BM_EnvStep, paper2d_no_sonar, "paper-2d", 0, false);
BENCHMARK(BM_Scan64);
BENCHMARK(BM_BuildMap);  // ns like the rest: bench/ratios.py reads real_time as ns

BENCHMARK_MAIN();
