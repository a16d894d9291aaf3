// docksim sweep — the results of a sweep directory: the tables and figures of docs/results.md
// for every task and method, and rliable's aggregates over the tasks (rliable_metrics.h).
// A method is an algorithm with a config set ("ppo", or "ppo-authors" when the sweep has several
// config sets); a task is a scenario; a run is a seed; the score is the evaluation's success
// rate. Writes OUT/aggregate/:
//   scores.npz           one float64 array per method, runs × tasks (np.load gives rliable's
//                        score_dict: {k: v for k, v in np.load(f).items()})
//   scores/<method>.csv  the same matrix: a header of task names, one row per run (seed order)
//   runs.csv             one row per finished cell with every figure of its evaluation
//   aggregate.json       every number below, with the bootstrap's settings
//   results.md           the tables (sweep_tables.h)
//   figures/*.png        drawn by tools/plot_sweep.py and tools/plot_learning_curves.py from
//                        aggregate.json and the logs (skipped, with a note, without matplotlib)
// A method's matrix holds the seeds finished on every task (rliable needs the same runs on each);
// unfinished cells are listed, not guessed.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "docksim/agents/rliable_metrics.h"
#include "docksim/agents/sweep/sweep_spec.h"

namespace docksim::sweep {

struct AggregateOptions {
  std::string python = "/usr/bin/python3";  // draws the figures (numpy, matplotlib)
  std::string tools_dir;                    // where plot_sweep.py and plot_learning_curves.py are
  bool figures = true;
};

struct AggregateResult {
  std::string dir;                    // OUT/aggregate
  int cells = 0, finished = 0;
  std::vector<std::string> written;   // files, relative to dir
  std::vector<std::string> notes;     // e.g. figures skipped and why
  nlohmann::json numbers;             // aggregate.json
};

// rliable's numbers over runs × tasks score matrices (one per method): "aggregate" (median, IQM,
// mean, optimality gap with 95 % stratified-bootstrap CIs), "performance_profile" and
// "probability_of_improvement" of every ordered pair of methods; each bootstrap seeded by
// next_seed(), in a fixed order (methods in map order, then the pairs in `methods` order).
nlohmann::json rliable_numbers(const std::map<std::string, agents::ScoreMatrix>& scores,
                               const std::vector<std::string>& methods, int reps,
                               const std::function<std::uint64_t()>& next_seed);

// The numbers (aggregate.json) of the finished cells: no files are written.
nlohmann::json aggregate_numbers(const SweepSpec& spec, const std::vector<Cell>& cells, const std::string& out);
AggregateResult aggregate_sweep(const SweepSpec& spec, const std::vector<Cell>& cells, const std::string& out,
                                const AggregateOptions& options);

}  // namespace docksim::sweep
