// docksim sweep — a sweep file: a grid of scenarios × algorithms × config sets × seeds, each
// cell trained and evaluated into OUT/<scenario>/<algo>/<config>/seed_<k> (docksim train, then
// docksim eval under the sweep's protocol), and how to aggregate them. Read like scenarios:
// every problem is a LoadError "file:line:col: key: problem" (exit status 2 in the CLI).
//
//   name: paper                     # default: the file's stem
//   out: runs/sweeps/paper          # default: runs/sweeps/<name> (relative to the working directory)
//   scenarios: [paper-2d, ../my.yaml]   # a bare name is a shipped scenario (scenarios/<name>.yaml),
//                                   #   anything else a path relative to this file
//   algorithms: [ppo, td3, sac]
//   configs:                        # config sets (default: one, "default", with no overrides)
//     default: {}
//     authors: {file: "../configs/authors-{algo}.yaml", set: [train.eval_every=10000]}
//   seeds: 10                       # 0 .. 9, or a list [0, 1, 5]
//   train: {steps: 100000, set: [train.threads=1]}   # for every cell: --steps, --set ...
//   eval: {protocol: full, episodes: 100, policy: last, seed: 7}   # docksim eval's options
//   aggregate: {bootstrap: 2000, seed: 0}            # resamples and seed of the bootstrap CIs
//
// Cells are numbered seed first (all cells of seed 0, then of seed 1, ...), then scenario,
// algorithm, config: adding seeds keeps the numbers of the cells there were.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace docksim::sweep {

struct ScenarioRef {
  std::string name;  // the file's stem: the task's name in tables and directories
  std::string file;  // resolved path
};

struct ConfigSet {
  std::string name;
  std::string file;               // "" or a YAML config file; "{algo}" stands for the algorithm
  std::vector<std::string> sets;  // key=value overrides, after the file
  std::string file_where;         // "file:line:col" of `file` and of each override, for messages
  std::vector<std::string> set_where;
};

struct EvalSpec {
  std::string protocol = "full";  // paper (2 runs x 5 episodes) or full (episodes)
  int episodes = 100;
  std::string policy = "last";    // last (policy.npz) or best (policy_best.npz)
  std::optional<std::int64_t> seed;  // docksim eval --seed (default: the scenario's)
  // The evaluation file docksim eval writes into a run directory: eval[_full][_best].json.
  std::string json_name() const;
  int expected_episodes() const { return protocol == "paper" ? 10 : episodes; }
};

struct AggregateSpec {
  int bootstrap = 2000;           // resamples of each bootstrap CI (rliable: 2000 for profiles)
  std::int64_t seed = 0;
};

struct SweepSpec {
  std::string file;               // the sweep file
  std::string name, out;
  std::vector<ScenarioRef> scenarios;
  std::vector<std::string> algorithms;
  std::vector<ConfigSet> configs;
  std::vector<std::int64_t> seeds;
  std::int64_t steps = 100000;
  std::vector<std::string> train_sets;
  std::vector<std::string> train_set_where;  // "file:line:col" of each, for messages
  EvalSpec eval;
  AggregateSpec aggregate;
};

// One cell: a training run and its evaluation.
struct Cell {
  int index = 0;
  std::string scenario, scenario_file, algo, config, config_file;  // config_file: "{algo}" replaced
  std::vector<std::string> sets;  // train.set, then the config set's
  std::int64_t seed = 0, steps = 0;
  std::string group() const { return scenario + "/" + algo + "/" + config; }
  std::string name() const { return group() + "/seed_" + std::to_string(seed); }
  std::string dir(const std::string& out) const { return out + "/" + name(); }
  // What identifies the cell's work (recorded as RUN/sweep_cell.json; a restarted sweep must agree).
  nlohmann::json spec_json(const EvalSpec& eval) const;
};

// Reads and checks a sweep file (the scenarios and config files it names must exist; their
// contents are checked by check_cells). `shipped_scenarios`: the directory of bare names.
SweepSpec load_sweep(const std::string& path, const std::string& shipped_scenarios);
std::vector<Cell> expand(const SweepSpec& spec);
// Everything a cell will use, before anything runs: each scenario loads, each config file and
// override applies to the algorithm's configuration (LoadError naming the file and key).
void check_cells(const SweepSpec& spec);

// docksim train / eval arguments of a cell (after the program name).
std::vector<std::string> train_args(const Cell& c, const std::string& run_dir, bool resume);
std::vector<std::string> eval_args(const EvalSpec& e, const std::string& run_dir);

}  // namespace docksim::sweep
