// docksim run — episodes of a controller on a scenario, with trajectories, events and a summary.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>

#include "commands.h"
#include "controllers.h"
#include "docksim/error.h"
#include "docksim/scene_builder.h"
#include "progress.h"
#include "rollout.h"
#include "run_writer.h"

namespace docksim::cli {

namespace {

struct RunOptions {
  std::string scenario = std::string(DOCKSIM_SOURCE_DIR) + "/scenarios/paper-2d.yaml";
  std::string controller = "baseline";
  int episodes = 10;
  std::optional<std::uint64_t> seed;
  std::string out;
  bool snapshots = false;
};

void print_table(const std::vector<agents::EpisodeRecord>& recs, const agents::RunSummary& s) {
  if (recs.size() <= 20) {
    std::printf("%-8s %-15s %6s %8s %12s %9s %11s\n", "episode", "end", "steps", "time[s]", "return", "contacts",
                "energy[Ns]");
    for (const auto& r : recs)
      std::printf("%-8d %-15s %6d %8.1f %12.1f %9d %11.1f\n", r.index, to_string(r.reason), r.steps, r.time, r.ret,
                  r.contacts, r.energy);
  }
  std::printf("\n%-24s %d/%d (%.1f%%)\n", "docked", s.docked, s.episodes, 100.0 * s.success_rate);
  std::printf("%-24s %.1f steps (%.1f s)\n", "mean steps to goal", s.mean_steps_to_goal, s.mean_time_to_goal);
  std::printf("%-24s %.1f +- %.1f\n", "return", s.mean_return, s.std_return);
  std::printf("%-24s %d total, %.2f per episode\n", "contacts", s.total_contacts, s.mean_contacts);
  std::printf("%-24s %.1f N s per episode\n", "energy (sum |T| dt)", s.mean_energy);
}

int run(const RunOptions& o) {
  auto scenario = std::make_shared<const ScenarioDef>(load_scenario(o.scenario));
  for (const auto& w : scenario->warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  if (o.episodes < 1) throw std::invalid_argument(fmt::format("--episodes must be >= 1 (got {})", o.episodes));
  DockingEnv env(scenario);
  auto controller = make_controller(o.controller, env);
  const std::uint64_t seed = o.seed.value_or(scenario->seed);
  RunWriter writer(o.out.empty() ? scenario->outputs.dir : o.out);
  std::vector<agents::EpisodeRecord> records;
  Progress progress("episodes", o.episodes);
  for (int k = 0; k < o.episodes; ++k) {
    writer.begin_episode(env, k);
    auto rec = agents::run_episode(env, *controller, k == 0 ? std::optional<std::uint64_t>(seed) : std::nullopt,
                                   [&](const DockingEnv& e, const StepResult& r, std::span<const double> a) {
                                     writer.record(e, r, a);
                                   });
    rec.index = k;
    writer.end_episode(rec, env);
    records.push_back(rec);
    int docked = 0;
    for (const auto& r : records) docked += r.success;
    progress.update(k + 1, fmt::format("docked {}/{}", docked, k + 1));
  }
  const auto summary = agents::summarize(records);
  writer.finish(scenario->file, controller->name(), seed, records, summary);
  std::printf("scenario %s (%s), controller %s, seed %llu\n", scenario->name.c_str(), to_string(scenario->sim.mode),
              controller->name().c_str(), static_cast<unsigned long long>(seed));
  print_table(records, summary);
  const auto abs = std::filesystem::absolute(writer.dir()).lexically_normal().string();
  std::printf("\nwrote %s/summary.json, %s/events.csv and %d trajectories in %s/episodes/\n", abs.c_str(), abs.c_str(),
              o.episodes, abs.c_str());
  if (o.snapshots) {  // top views of every episode and the overview, from the files just written
    const auto files = write_snapshots(*scenario, read_run(list_run(writer.dir()), *scenario), abs + "/snapshots");
    std::printf("wrote %zu pictures in %s/snapshots/\n", files.size(), abs.c_str());
  }
  return 0;
}

}  // namespace

Action add_run(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  app.add_option("scenario", o->scenario, "Scenario file (default: the shipped scenarios/paper-2d.yaml)")
      ->capture_default_str();
  app.add_option("--controller", o->controller,
                 "baseline (LOS guidance + PID), a policy file (.npz from docksim train) or a training run directory")
      ->capture_default_str();
  app.add_option("--episodes", o->episodes, "Number of episodes")->capture_default_str();
  app.add_option("--seed", o->seed, "Seed of the episode sequence (default: the scenario's seed)");
  app.add_option("--out", o->out, "Run directory (default: the scenario's outputs.dir)");
  app.add_flag("--snapshots", o->snapshots, "Also draw DIR/snapshots/episode_NNN.png (top view) and overview.png");
  return [o] { return run(*o); };
}

}  // namespace docksim::cli
