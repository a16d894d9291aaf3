// docksim — command-line entry point. Exit status: 0 success, 1 runtime failure,
// 2 bad input (command line, scenario, vehicle, actions or policy file).
#include <cstdio>
#include <exception>
#include <map>
#include <string>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "docksim/error.h"
#include "interrupt.h"
#include "docksim/agents/mpi/mpi_launch.h"
#include "option_checks.h"

int main(int argc, char** argv) {
  CLI::App app{
      "docksim: underwater docking simulator and deep-RL benchmark.\n"
      "Fossen hydrodynamics with exact added mass on Bullet (float64), planar and 6-DOF."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "docksim 0.1.0");
  std::map<CLI::App*, docksim::cli::Action> actions;
  auto* simulate = app.add_subcommand("simulate", "Open-loop replay of thruster commands from a CSV file");
  actions[simulate] = docksim::cli::add_simulate(*simulate);
  auto* run = app.add_subcommand("run", "Run episodes of a controller on a scenario (default: the paper's task)");
  actions[run] = docksim::cli::add_run(*run);
  auto* validate = app.add_subcommand("validate", "Check a scenario file and summarise it");
  actions[validate] = docksim::cli::add_validate(*validate);
  auto* train = app.add_subcommand("train", "Train TD3, SAC or PPO on a scenario (logs, evaluations, checkpoints, resume)");
  actions[train] = docksim::cli::add_train(*train);
  auto* eval = app.add_subcommand("eval", "Evaluate trained policies (paper or full protocol; IQM with bootstrap CIs over runs)");
  actions[eval] = docksim::cli::add_eval(*eval);
  auto* map_cmd = app.add_subcommand("map", "Build a scenario's occupancy map and write it as an OctoMap .bt file (z up, ENU, by default)");
  actions[map_cmd] = docksim::cli::add_map(*map_cmd);
  auto* render = app.add_subcommand("render", "Draw a scenario and trajectories off screen to a PNG file, or a video (MP4, GIF) with --animate");
  actions[render] = docksim::cli::add_render(*render);
  auto* report = app.add_subcommand("report", "Write a Markdown report of a run directory: results, figures, time series of the episodes, "
                                     "learning curves (95 % bootstrap band over seeds)");
  actions[report] = docksim::cli::add_report(*report);
  auto* sweep = app.add_subcommand("sweep", "Run a grid of training runs and evaluations (local, MPI or Slurm) and aggregate it");
  actions[sweep] = docksim::cli::add_sweep(*sweep);
  auto* compare = app.add_subcommand("compare", "Compare methods of different sweeps (rliable: IQM, probability of improvement, "
                                      "performance profiles)");
  actions[compare] = docksim::cli::add_compare(*compare);
  docksim::cli::check_numeric_options(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    for (auto& [sub, action] : actions) {
      if (!sub->parsed()) continue;
      // train and sweep stop cleanly on their own (a checkpoint, the cells); every other command
      // removes its temporaries when stopped (interrupt.h)
      if (sub != train && sub != sweep) docksim::cli::remove_temporaries_when_stopped();
      return action();
    }
  } catch (const docksim::LoadError& e) {
    if (docksim::mpi::launched_rank() == 0) std::fprintf(stderr, "error: %s\n", e.what());  // once under mpirun
    return 2;
  } catch (const std::invalid_argument& e) {
    if (docksim::mpi::launched_rank() == 0) std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 1;
}
