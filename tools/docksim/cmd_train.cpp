// docksim train — TD3, SAC or PPO on a scenario, with logs, evaluations, checkpoints, resume.
// Configuration, later overriding earlier: the defaults (agents/td3.h, sac.h, ppo.h,
// trainer.h) → --config FILE (YAML) → --set key=value ... → --algo/--steps/--seed.
// With --resume the recorded configuration is the starting point instead of the defaults, and
// only train.steps may end up different.
// Under mpirun (PPO only): data-parallel training over the ranks (agents/include/docksim/agents/trainer.h), rank 0
// printing and writing. SIGINT/SIGTERM stop the run with a checkpoint (a second Ctrl-C quits at
// once; SIGTERM again only repeats the request: Slurm and a sweep cell may both send it).
#include <atomic>
#include <csignal>
#include <cmath>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <memory>

#include <unistd.h>

#include <fmt/format.h>

#include "docksim/agents/algorithms.h"
#include "commands.h"
#include "data_dir.h"
#include "docksim/error.h"
#include "docksim/output_dir.h"
#include "docksim/agents/mpi/mpi_launch.h"
#include "mpi_support.h"
#include "docksim/scenario.h"
#include "docksim/agents/nn/allocator.h"
#include "progress.h"
#include "docksim/agents/sha256.h"
#include "docksim/env.h"
#include "docksim/agents/trainer.h"

namespace docksim::cli {

namespace {

struct TrainOptions {
  std::string scenario = data_path("scenarios/paper-2d.yaml");
  std::string algo;
  std::optional<std::int64_t> steps, seed;
  std::string config;
  std::vector<std::string> sets;
  std::string out;
  bool resume = false;
  bool force = false;
  bool print_config = false;
  bool print_config_yaml = false;
};

std::string fmt_rate(double x) { return x < 0 ? "-" : fmt::format("{:.0f}%", 100.0 * x); }

// ---- stop on SIGINT / SIGTERM: the trainer finishes the step and writes a checkpoint --------
// A second SIGINT (Ctrl-C again) ends the process at once. SIGTERM is a request from a manager
// and may come twice at once (Slurm signals every process of a job, and the sweep cell that
// started this one passes its own on): it stays a request, and SIGKILL is the way to force.
std::atomic<bool> g_stop{false};
int g_rank = 0;  // this process's MPI rank (only rank 0 prints)
extern "C" void on_stop_signal(int sig) {
  const bool first = !g_stop.exchange(true);
  if (sig == SIGINT) std::signal(SIGINT, SIG_DFL);
  static const char kMsg[] = "\nstop requested: writing a checkpoint (continue with --resume; Ctrl-C again to quit now)\n";
  if (first && g_rank == 0) (void)!::write(2, kMsg, sizeof kMsg - 1);
}

int train(const TrainOptions& o) {
  agents::RunConfig cfg;
  const agents::ConfigFields fields = agents::run_fields(cfg);
  const std::string default_name = std::filesystem::path(o.scenario).stem().string();
  auto run_dir = [&] {
    return o.out.empty() ? fmt::format("runs/{}/{}/seed_{}", default_name, cfg.algo, cfg.train.seed) : o.out;
  };
  // ---- configuration ------------------------------------------------------------------------
  if (o.resume) {
    if (o.out.empty() && (o.algo.empty() || !o.seed))
      throw std::invalid_argument("--resume needs --out RUN_DIR (or --algo and --seed to find the default one)");
    if (!o.algo.empty()) cfg.algo = o.algo;
    if (o.seed) cfg.train.seed = *o.seed;
    cfg = agents::read_run_config(run_dir());
  }
  if (!o.config.empty()) {
    agents::apply_yaml_file(fields, o.config, {"algo"});
    if (const std::string a = agents::yaml_top_level(o.config, "algo"); !a.empty()) cfg.algo = a;
  }
  for (const auto& s : o.sets) agents::apply_assignment(fields, s);
  if (!o.algo.empty()) cfg.algo = o.algo;
  if (o.steps) cfg.train.steps = *o.steps;
  if (o.seed) cfg.train.seed = *o.seed;
  if (!agents::is_algorithm(cfg.algo))
    throw std::invalid_argument(fmt::format("--algo: unknown algorithm '{}' (expected {})", cfg.algo,
                                            agents::algorithm_choices()));
  agents::check_run_config(cfg);  // domains and cross-field limits, before anything is written
  if (o.print_config) {
    std::printf("algo = %s\n%s", cfg.algo.c_str(), agents::config_text(fields).c_str());
    return 0;
  }
  if (o.print_config_yaml) {
    std::string upper = cfg.algo;
    for (char& ch : upper) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    const std::string header = fmt::format(
        "# {0} on a docksim scenario: every key of the trainer and of {1} with its value and what it is\n"
        "# (each documented once, in agents/). Written by: docksim train --algo {1} --print-config-yaml\n"
        "# Use: docksim train SCENARIO --config configs/{1}.yaml [--set key=value ...]",
        upper, cfg.algo);
    // (train.seed is the run's, given by --seed: a preset leaves it out)
    std::printf("%s", agents::config_yaml(fields, cfg.algo, header, {"train.seed"}).c_str());
    return 0;
  }

  // ---- scenario and run ---------------------------------------------------------------------
  auto scenario = std::make_shared<const ScenarioDef>(load_scenario(o.scenario));
  for (const auto& w : scenario->warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  // ---- the run directory: continued (--resume), new, or replaced (--force) ------------------
  // A sweep cell's own files (docksim sweep) stay beside the run and are neither counted nor
  // removed. --force clears the old contents first, not at the end: an interrupted training
  // must find its checkpoint in its own directory for --resume.
  const OutputDirRules dir_rules{.kept = {"sweep_cell.json", "sweep.log", "claim.lock", "claim.json"}};
  if (o.resume && o.force) throw std::invalid_argument("--resume and --force: choose one (continue the run, or replace it)");
  if (!o.resume)
    check_output_dir(run_dir(), dir_rules, o.force,
                     std::filesystem::exists(std::filesystem::path(run_dir()) / "checkpoint.npz")
                         ? "--resume to continue the training it holds"
                         : "");
  // ---- under mpirun: data-parallel PPO (checked here, before MPI starts) ---------------------
  const int ranks = mpi::launched_size();
  if (ranks > 1) {
    if (!agents::algorithm(cfg.algo).split_for_ranks)
      throw std::invalid_argument(fmt::format("--algo {}: data-parallel training over MPI ranks ({} here) is "
                                              "implemented for {} only; train {} without mpirun, or run its seeds "
                                              "as a sweep (docksim sweep --executor mpi)", cfg.algo, ranks,
                                              agents::data_parallel_algorithms(), cfg.algo));
    agents::RunConfig share = cfg;
    agents::split_for_ranks(share, ranks);  // throws if its keys do not divide by the ranks
  }
  const std::unique_ptr<agents::DataParallel> world = data_parallel_world();  // null without mpirun
  const bool rank0 = !world || world->rank() == 0;
  // One training per directory: a second `docksim train` into a directory being trained (say
  // --resume while the first still runs) is refused here, before anything is written or cleared.
  std::optional<DirLock> dir_lock;
  if (rank0) dir_lock.emplace(run_dir(), "--out");
  if (rank0) check_can_create((std::filesystem::path(run_dir()) / "config.yaml").string(), "--out");  // read-only?
  if (o.force && rank0) clear_output_dir(run_dir(), dir_rules);
  nn::tune_allocator();
  agents::TrainOptions t;
  t.make_env = docking_env_factory(scenario);
  t.run_dir = run_dir();
  t.resume = o.resume;
  // The policy records the scenario as a path relative to the working directory when it lies
  // below it (so a policy trained in a checkout works in any other checkout), else absolute.
  {
    const auto rel = std::filesystem::path(scenario->file).lexically_proximate(std::filesystem::current_path());
    t.scenario_file = !rel.empty() && *rel.begin() != ".." ? rel.string() : scenario->file;
  }
  t.scenario_sha256 = agents::sha256_file(scenario->file);
  t.parallel = world.get();
  t.stop_requested = [] { return g_stop.load(); };
  g_rank = mpi::launched_rank();
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  // "train STEP/TOTAL  ELAPSED, ETA ...": the step counted once; the ETA and the speed are the
  // rate over the last 30 s, counted once learning starts (progress.h).
  std::unique_ptr<Progress> progress;
  t.on_progress = [&](const agents::TrainProgress& p) {
    if (!progress)
      progress = std::make_unique<Progress>(o.resume ? fmt::format("train (resumed at {})", p.step) : "train",
                                            std::max<long>(1, p.total), static_cast<long>(p.learning_starts),
                                            static_cast<long>(p.step), "steps");
    const std::string warm_up =
        p.step < p.learning_starts ? fmt::format("random warm-up until step {}, ", p.learning_starts) : "";
    progress->update(static_cast<long>(p.step),
                     fmt::format("{}{} episodes, recent return {:.0f}, success {}, eval {}", warm_up, p.episodes,
                                 p.recent_return, fmt_rate(p.recent_success), fmt_rate(p.eval_success)));
  };
  if (rank0)
    std::printf("training %s on %s (%s), seed %lld, %lld steps%s -> %s\n", cfg.algo.c_str(), scenario->name.c_str(),
                scenario->file.c_str(), static_cast<long long>(cfg.train.seed), static_cast<long long>(cfg.train.steps),
                world ? fmt::format(" over {} MPI ranks", world->size()).c_str() : "", t.run_dir.c_str());
  std::fflush(stdout);
  agents::TrainResult r;
  try {
    r = agents::train(cfg, t);
  } catch (const std::exception& e) {
    if (!world) throw;
    // One rank failed: the others would wait in a collective forever. Say why, end them all.
    const bool bad_input = dynamic_cast<const LoadError*>(&e) || dynamic_cast<const std::invalid_argument*>(&e);
    if (rank0 || !bad_input) std::fprintf(stderr, "error (rank %d of %d): %s\n", world->rank(), world->size(), e.what());
    abort_world(*world, bad_input ? 2 : 1);
  }
  if (!rank0) return 0;
  const auto& e = r.last_eval;
  std::printf("\n%lld steps, %lld episodes, %.1f s wall clock (%.0f steps/s %s)\n", static_cast<long long>(r.steps),
              static_cast<long long>(r.episodes), r.wall_time_s, r.steps_per_s,
              world ? "over all ranks" : "in this process");
  if (e.episodes > 0)
    std::printf("evaluation at step %lld: docked %d/%d (%.0f%%), mean steps to goal %.1f, return %.1f +- %.1f\n",
                static_cast<long long>(e.step), e.docked, e.episodes, 100.0 * e.success_rate, e.mean_steps_to_goal,
                e.mean_return, e.std_return);
  const auto abs = std::filesystem::absolute(t.run_dir).lexically_normal().string();
  std::printf("wrote %s/{policy.npz,checkpoint.npz,train_log.csv,eval_log.csv,config.json}\n", abs.c_str());
  if (r.stopped) {
    std::printf("stopped at step %lld of %lld: continue with --resume --out %s\n", static_cast<long long>(r.steps),
                static_cast<long long>(cfg.train.steps), t.run_dir.c_str());
    return 130;
  }
  return 0;
}

}  // namespace

Action add_train(CLI::App& app) {
  auto o = std::make_shared<TrainOptions>();
  app.add_option("scenario", o->scenario, "Scenario file (default: the shipped scenarios/paper-2d.yaml)")
      ->capture_default_str();
  app.add_option("--algo", o->algo, "td3, sac or ppo (default: the config file's `algo`, else td3)");
  app.add_option("--steps", o->steps, "Environment steps in total (train.steps; default 1e5)");
  app.add_option("--seed", o->seed, "Seed of the run (train.seed; default 0)");
  app.add_option("--config", o->config, "YAML file of configuration keys (see configs/ and --print-config)");
  app.add_option("--set", o->sets, "Override one key, e.g. --set td3.batch_size=256 (repeatable)");
  app.add_option("--out", o->out, "Run directory (default: runs/<scenario>/<algo>/seed_<seed>); an existing one is continued "
                 "with --resume or replaced with --force, else refused");
  app.add_flag("--resume", o->resume, "Continue the run in --out from its last checkpoint");
  app.add_flag("--force", o->force,
               "Start afresh in a run directory that exists and is not empty: its contents are removed first "
               "(only a docksim output directory)");
  app.add_flag("--print-config", o->print_config, "Print every configuration key with its value and exit");
  app.add_flag("--print-config-yaml", o->print_config_yaml,
               "Print the trainer's and the algorithm's keys as a YAML file for --config and exit "
               "(configs/{td3,sac,ppo}.yaml are this output)");
  return [o] { return train(*o); };
}

}  // namespace docksim::cli
