// docksim run — episodes of a controller on a scenario, with trajectories, events and a summary.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>

#include "commands.h"
#include "controllers.h"
#include "data_dir.h"
#include "docksim/error.h"
#include "docksim/output_dir.h"
#include "docksim/figure_video.h"
#include "docksim/scene_builder.h"
#include "progress.h"
#include "docksim/agents/rollout.h"
#include "run_writer.h"

namespace docksim::cli {

namespace {

struct RunOptions {
  std::string scenario = data_path("scenarios/paper-2d.yaml");
  std::string controller = "baseline";
  int episodes = 10;
  std::optional<std::uint64_t> seed;
  std::string out;
  bool snapshots = false;
  bool force = false;
  bool videos = false;
};

void print_table(const std::vector<agents::EpisodeRecord>& recs, const agents::RunSummary& s) {
  auto f1 = [](double v) { return std::isfinite(v) ? fmt::format("{:.2f}", v) : std::string("-"); };
  if (recs.size() <= 20) {
    std::printf("%-8s %-15s %6s %8s %10s %8s %8s %10s %10s %11s %10s\n", "episode", "reason", "steps", "time[s]",
                "return", "contacts", "out/in", "touch[s]", "max[Ns]", "thrust[Ns]", "thrust[J]");
    for (const auto& r : recs)
      std::printf("%-8d %-15s %6d %8.1f %10.1f %8d %8s %10.2f %10.2f %11.1f %10.1f\n", r.index, to_string(r.reason), r.steps,
                  r.time, r.ret, r.contact.onsets,
                  fmt::format("{}/{}", r.contact.zone(ContactZone::kOutside), r.contact.inside()).c_str(),
                  r.contact.time_s, r.contact.max_impulse, r.thrust_impulse,
                  r.thrust_energy);
  }
  std::printf("\n%-26s %d/%d (%.1f%%)\n", "docked", s.docked, s.episodes, 100.0 * s.success_rate);
  if (s.docked > 0)
    std::printf("%-26s %.1f steps (%.1f s)\n", "mean steps to goal", s.mean_steps_to_goal, s.mean_time_to_goal);
  else
    std::printf("%-26s - (no episode docked)\n", "mean steps to goal");
  std::printf("%-26s %s m/s (nose, entering the success pose)\n", "mean arrival speed", f1(s.mean_arrival_speed).c_str());
  std::printf("%-26s %.1f +- %.1f\n", "return", s.mean_return, s.std_return);
  const auto z = [&](ContactZone k) { return s.mean_by_zone[static_cast<std::size_t>(k)]; };
  std::printf("%-26s %.2f per episode: outside %.2f, mouth %.2f, cone %.2f, bore %.2f, map %.2f\n", "contact onsets",
              s.mean_contacts, z(ContactZone::kOutside), z(ContactZone::kMouth), z(ContactZone::kCone),
              z(ContactZone::kBore), z(ContactZone::kMap));
  std::printf("%-26s %.2f s per episode\n", "time in contact", s.mean_contact_time);
  std::printf("%-26s %.2f N s (largest), %.2f N s (mean of each episode's largest)\n", "contact impulse in a substep",
              s.max_impulse, s.mean_max_impulse);
  std::printf("%-26s %s m/s (mean over episodes with a contact)\n", "speed at first contact",
              f1(s.mean_first_contact_speed).c_str());
  std::printf("%-26s %.1f N s per episode\n", "thrust impulse (sum|T|dt)", s.mean_thrust_impulse);
  std::printf("%-26s %.1f J per episode (work of the thrusts through the water)\n", "thrust energy",
              s.mean_thrust_energy);
}

int run(const RunOptions& o) {
  auto scenario = std::make_shared<const ScenarioDef>(load_scenario(o.scenario));
  for (const auto& w : scenario->warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  if (o.episodes < 1) throw std::invalid_argument(fmt::format("--episodes must be >= 1 (got {})", o.episodes));
  DockingEnv env(scenario);
  auto controller = make_controller(o.controller, env);
  const std::uint64_t seed = o.seed.value_or(scenario->seed);
  // An earlier run's directory is refused, or with --force replaced whole at the end: its
  // episodes never mix with these (output_dir.h).
  const std::string out_dir = o.out.empty() ? scenario->outputs.dir : o.out;
  check_output_dir(out_dir, {}, o.force);  // "--out DIR: ..." (DIR the scenario's outputs.dir by default)
  check_can_create(out_dir, "--out");       // a read-only place fails here, not after the episodes
  StagedDir staged(out_dir);
  RunWriter writer(staged.path());
  std::vector<agents::EpisodeRecord> records;
  Progress progress("episodes", o.episodes);
  for (int k = 0; k < o.episodes; ++k) {
    writer.begin_episode(env, k);
    auto rec = agents::run_episode(env, *controller, k == 0 ? std::optional<std::uint64_t>(seed) : std::nullopt,
                                   [&](const DockingEnv& e, const StepResult& r, std::span<const double> a) {
                                     writer.record(e, r, a);
                                   });
    rec.index = k;
    if (rec.reason == EndReason::kDiverged)
      std::fprintf(stderr, "warning: episode %d: %s (step %d; its trajectory ends at the last finite state)\n", k,
                   env.state().warning.c_str(), rec.steps);
    writer.end_episode(rec, env);
    records.push_back(rec);
    int docked = 0;
    for (const auto& r : records) docked += r.success;
    progress.update(k + 1, fmt::format("docked {}/{}", docked, k + 1));
  }
  const auto summary = agents::summarize(records);
  writer.finish(scenario->file, controller->name(), seed, records, summary);
  staged.commit();
  std::printf("scenario %s (%s), controller %s, seed %llu\n", scenario->name.c_str(), to_string(scenario->sim.mode),
              controller->name().c_str(), static_cast<unsigned long long>(seed));
  std::printf("docked = %s\n", describe_success_test(scenario->station.docking, scenario->sim.mode).c_str());
  print_table(records, summary);
  const auto abs = std::filesystem::absolute(out_dir).lexically_normal().string();
  std::printf("\nwrote %s/summary.json, %s/events.csv and %d trajectories in %s/episodes/\n", abs.c_str(), abs.c_str(),
              o.episodes, abs.c_str());
  if (o.snapshots) {  // top views of every episode and the overview, from the files just written
    const auto files = write_snapshots(*scenario, read_run(list_run(out_dir), *scenario), abs + "/snapshots");
    std::printf("wrote %zu pictures in %s/snapshots/\n", files.size(), abs.c_str());
  }
  if (o.videos) {  // one MP4 per episode (1280x720, top view, a frame per control step)
    const auto files = write_episode_videos(*scenario, read_run(list_run(out_dir), *scenario), abs + "/videos");
    std::printf("wrote %zu videos in %s/videos/ (%s)\n", files.size(), abs.c_str(), mp4_codec_name().c_str());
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
  app.add_option("--out", o->out, "Run directory (default: the scenario's outputs.dir); refused if it exists and is not empty, "
                 "unless --force");
  app.add_flag("--force", o->force,
               "Replace the run directory whole if it exists and is not empty (only a docksim output "
               "directory; the new one is swapped in at the end)");
  app.add_flag("--snapshots", o->snapshots, "Also draw DIR/snapshots/episode_NNN.png (top view) and overview.png");
  app.add_flag("--videos", o->videos,
               "Also write DIR/videos/episode_NNN.mp4: each episode as a video (top view, 1280x720, 10 fps, one "
               "control step a frame; docksim render --animate for other cameras and sizes)");
  return [o] { return run(*o); };
}

}  // namespace docksim::cli
