// docksim sweep — the state of every cell of a sweep directory, read from the files alone (so
// any process can tell, on any machine that sees the directory): done (a valid evaluation),
// running (claimed), or pending, with the steps trained so far (train_log.csv's last row).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "docksim/agents/sweep/sweep_spec.h"

namespace docksim::sweep {

enum class CellState { kPending, kRunning, kDone };

struct CellStatus {
  CellState state = CellState::kPending;
  std::int64_t steps = 0;         // trained (train.steps once done)
  double steps_per_s = 0;         // of its training process, from the log (running cells)
  std::string holder;             // "host pid executor" of a running cell
};

struct SweepStatus {
  std::vector<CellStatus> cells;  // as the cells
  int done = 0, running = 0, pending = 0;
  std::int64_t steps_done = 0, steps_total = 0;
  double running_steps_per_s = 0;  // the sum over running cells
};

// `done_cache` (optional, one entry per cell): cells known to be done are not read again, and
// the ones found done are marked (a done cell stays done).
SweepStatus sweep_status(const std::vector<Cell>& cells, const std::string& out, const EvalSpec& eval,
                         std::vector<char>* done_cache = nullptr);
// The step of the last row of RUN/train_log.csv (0 without one), and its steps_per_s column.
std::int64_t trained_steps(const std::string& run_dir, double* steps_per_s = nullptr);

// "12/40 cells done, 2 running, 26 pending; 31% of 4.0e6 steps"
std::string summary_line(const SweepStatus& s);
// A Markdown table of every cell (docksim sweep --status).
std::string status_table(const std::vector<Cell>& cells, const SweepStatus& s);

}  // namespace docksim::sweep
