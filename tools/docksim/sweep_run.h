// docksim CLI — running a sweep: one cell (what every executor's worker and every Slurm array
// task runs), the pool of cells of a local or MPI executor, and the Slurm job array.
#pragma once

#include <string>
#include <vector>

#include "docksim/agents/sweep/sweep_spec.h"

namespace docksim::cli {

// Exit statuses of `docksim sweep --cell`.
constexpr int kCellDone = 0;         // finished now or before
constexpr int kCellClaimed = 3;      // another process runs it
constexpr int kCellInterrupted = 130;  // stopped by a signal; resumes from its checkpoint
constexpr int kCellFailed = 1;

struct SweepContext {
  sweep::SweepSpec spec;
  std::vector<sweep::Cell> cells;
  std::string file, out;  // absolute
};

// Claims the cell, trains (or resumes) and evaluates it, releases it. Output of docksim
// train / eval goes to RUN/sweep.log; one line per event to OUT/sweep_events.csv.
int run_cell(const SweepContext& ctx, int index, const std::string& executor);

// A pool of `jobs` cells at a time in child processes (`docksim sweep --cell`), until every
// cell is done, failed in this session, or (waiting for it) held by another executor; then
// `wait` runs until the other ranks are through. Rank 0 prints the progress. Returns the number
// of cells that failed here (-1: interrupted).
class SweepRanks;
int run_pool(const SweepContext& ctx, int jobs, SweepRanks& ranks, const std::string& executor);

struct SlurmOptions {
  std::string partition, time, mem;
  int cpus_per_task = 1;
  int max_parallel = 16;             // the %N of --array
  std::vector<std::string> extra;    // more #SBATCH lines (e.g. --account=X)
  bool dry_run = false;
};
int submit_slurm(const SweepContext& ctx, const SlurmOptions& o);

// "" when RUN/sweep_cell.json agrees with the cell (or is absent), else the message naming the
// setting that differs.
std::string spec_mismatch(const sweep::Cell& c, const sweep::EvalSpec& eval, const std::string& out);

// The sweep's events file, appended atomically one line at a time.
void sweep_event(const SweepContext& ctx, const sweep::Cell& c, const std::string& event, const std::string& executor,
                 const std::string& detail = "");

}  // namespace docksim::cli
