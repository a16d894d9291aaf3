// docksim soak: many random-action environment steps under a strong current, planar and 6-DOF,
// checking every step's state for non-finite values and runaway speeds (issue 16, "physics that
// cannot cheat"). Not a Google Benchmark program (bench/run.sh does not run it):
//   build/bench/docksim_soak [STEPS] [CURRENT_MPS] [OUT.csv]   (default 1000000, 0.45, stdout;
//                                                             an existing OUT.csv gets rows appended)
// Scenarios: scenarios/cross-current-2d.yaml and cross-current-3d.yaml with their constant current
// replaced by CURRENT_MPS across the docking axis (0.45 m/s: the strongest current of any shipped
// scenario, cross-current-gm-2d's maximum) and their workspace opened to +-100 m. Actions: uniform
// in [-1, 1] on every thruster, every step, from a fixed seed; episodes reset as they end. Checked
// at every step: every pose, velocity, observation and reward finite; no speed above 10 m/s or
// turn rate above 20 rad/s (runaway); no episode ending `diverged`. The process exits 1 if any check fails.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "docksim/env.h"
#include "docksim/random.h"
#include "docksim/scenario.h"
#include "docksim/state.h"

namespace {

using namespace docksim;

struct SoakResult {
  std::string scenario;
  long steps = 0, episodes = 0, non_finite = 0, runaway = 0;
  double max_speed = 0.0, max_rate = 0.0, min_depth = 1e300, max_depth = -1e300, seconds = 0.0;
  std::map<std::string, long> reasons;
};

bool finite(const Vec6& v) { return v.allFinite(); }

// Runaway: faster than anything DeepLeng's thrusters and a 0.45 m/s current can reach (its top
// surge speed is about 1.7 m/s) by a wide margin; the engine's own divergence test is 1000 m/s.
constexpr double kMaxPlausibleSpeed = 10.0;  // [m/s]
constexpr double kMaxPlausibleRate = 20.0;   // [rad/s]

SoakResult soak(const std::string& file, double current, long steps, std::uint64_t seed) {
  const std::string v = "[0.0, " + std::to_string(current) + ", 0.0]";
  // The workspace opened to +-100 m (6 DOF: down to 100 m below the station) so that episodes run to
  // their time limit, the surface or the station instead of ending a few steps after the start.
  const bool six_dof = file.find("3d") != std::string::npos;
  const std::string ws = six_dof ? "{x: [-100, 100], y: [-100, 100], z: [-10, 100]}" : "{x: [-100, 100], y: [-100, 100]}";
  auto s = std::make_shared<const ScenarioDef>(load_scenario(std::string(DOCKSIM_SOURCE_DIR) + "/scenarios/" + file,
                                                             {{"current.velocity", v}, {"task.workspace", ws}}));
  DockingEnv env(s);
  Rng rng(seed);
  std::vector<double> a(env.action_space().size());
  SoakResult r;
  r.scenario = file;
  env.reset(seed);
  r.episodes = 1;
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k) {
    for (double& x : a) x = uniform(rng, -1.0, 1.0);
    const StepResult out = env.step(a);
    const State& st = env.state();
    const Vec6 e = eta(st), n = nu(env.model(), st);
    const bool ok = finite(e) && finite(n) && std::isfinite(out.reward) &&
                    std::all_of(out.obs.begin(), out.obs.end(), [](float x) { return std::isfinite(x); });
    r.non_finite += !ok;
    const double speed = n.head<3>().norm(), rate = n.tail<3>().norm();
    r.max_speed = std::max(r.max_speed, speed);
    r.max_rate = std::max(r.max_rate, rate);
    r.runaway += speed > kMaxPlausibleSpeed || rate > kMaxPlausibleRate;
    r.min_depth = std::min(r.min_depth, e(2));
    r.max_depth = std::max(r.max_depth, e(2));
    ++r.steps;
    if (out.terminated || out.truncated) {
      ++r.reasons[to_string(out.info.reason)];
      env.reset();
      ++r.episodes;
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  const long steps = argc > 1 ? std::atol(argv[1]) : 1000000;
  const double current = argc > 2 ? std::atof(argv[2]) : 0.45;
  const std::string out = argc > 3 ? argv[3] : "";
  if (steps <= 0 || !(current >= 0.0)) {
    std::fprintf(stderr, "usage: docksim_soak [STEPS > 0] [CURRENT_MPS >= 0] [OUT.csv]\n");
    return 2;
  }
  std::vector<SoakResult> results;
  for (const char* file : {"cross-current-2d.yaml", "cross-current-3d.yaml"}) {
    results.push_back(soak(file, current, steps, 7));
    const SoakResult& r = results.back();
    std::fprintf(stderr, "%s: %ld steps, %ld episodes, %ld non-finite, %ld runaway, max speed %.3f m/s, max rate %.3f "
                 "rad/s, depth %.3f..%.3f m, %.1f s\n", file, r.steps, r.episodes, r.non_finite, r.runaway, r.max_speed,
                 r.max_rate, r.min_depth, r.max_depth, r.seconds);
  }
  const bool append = !out.empty() && std::ifstream(out).good();  // one row per scenario and run: a history
  std::string csv = append ? "" : "scenario,current_mps,steps,episodes,non_finite_steps,runaway_steps,max_speed_mps,max_rate_radps,"
                    "min_depth_m,max_depth_m,ends_docked,ends_left_workspace,ends_surfaced,ends_collision,ends_diverged,"
                    "ends_time_limit,seconds\n";
  bool failed = false;
  for (const SoakResult& r : results) {
    auto n = [&](const char* k) { auto it = r.reasons.find(k); return it == r.reasons.end() ? 0L : it->second; };
    char line[512];
    std::snprintf(line, sizeof line, "%s,%g,%ld,%ld,%ld,%ld,%.4f,%.4f,%.4f,%.4f,%ld,%ld,%ld,%ld,%ld,%ld,%.1f\n",
                  r.scenario.c_str(), current, r.steps, r.episodes, r.non_finite, r.runaway, r.max_speed, r.max_rate,
                  r.min_depth, r.max_depth, n("docked"), n("left_workspace"), n("surfaced"), n("collision"),
                  n("diverged"), n("time_limit"), r.seconds);
    csv += line;
    failed = failed || r.non_finite > 0 || r.runaway > 0 || n("diverged") > 0;
  }
  if (out.empty()) {
    std::fputs(csv.c_str(), stdout);
  } else {
    std::ofstream(out, append ? std::ios::app : std::ios::trunc) << csv;
    std::fprintf(stderr, "wrote %s\n", out.c_str());
  }
  return failed ? 1 : 0;
}
