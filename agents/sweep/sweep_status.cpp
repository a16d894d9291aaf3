#include "docksim/agents/sweep/sweep_status.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "docksim/agents/sweep/cell_claim.h"

namespace docksim::sweep {

namespace fs = std::filesystem;

std::int64_t trained_steps(const std::string& run_dir, double* steps_per_s) {
  std::ifstream in(fs::path(run_dir) / "train_log.csv", std::ios::binary);
  if (!in) return 0;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff from = std::max<std::streamoff>(0, size - 8192);
  in.seekg(from);
  std::string tail(static_cast<std::size_t>(size - from), '\0');
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  // The last complete line that is not the header.
  const auto end = tail.rfind('\n');
  if (end == std::string::npos || end == 0) return 0;
  const auto begin = tail.rfind('\n', end - 1);
  const std::string line = tail.substr(begin == std::string::npos ? 0 : begin + 1, end - (begin == std::string::npos ? 0 : begin + 1));
  if (line.rfind("step,", 0) == 0) return 0;
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
  try {
    if (steps_per_s && cells.size() > 5) *steps_per_s = std::stod(cells[5]);
    return cells.empty() ? 0 : std::stoll(cells[0]);
  } catch (const std::exception&) {
    return 0;
  }
}

SweepStatus sweep_status(const std::vector<Cell>& cells, const std::string& out, const EvalSpec& eval,
                         std::vector<char>* done_cache) {
  SweepStatus s;
  if (done_cache) done_cache->resize(cells.size(), 0);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const Cell& c = cells[i];
    const std::string dir = c.dir(out);
    CellStatus cs;
    s.steps_total += c.steps;
    const bool done = (done_cache && (*done_cache)[i]) || cell_done(dir, eval);
    if (done && done_cache) (*done_cache)[i] = 1;
    if (done) {
      cs.state = CellState::kDone;
      cs.steps = c.steps;
      ++s.done;
    } else if (auto h = claim_holder(dir)) {
      cs.state = CellState::kRunning;
      cs.steps = std::min(c.steps, trained_steps(dir, &cs.steps_per_s));
      cs.holder = fmt::format("{} pid {} ({})", h->value("host", "?"), h->value("pid", 0), h->value("executor", "?"));
      s.running_steps_per_s += cs.steps_per_s;
      ++s.running;
    } else {
      cs.steps = std::min(c.steps, trained_steps(dir));
      ++s.pending;
    }
    s.steps_done += cs.steps;
    s.cells.push_back(cs);
  }
  return s;
}

std::string summary_line(const SweepStatus& s) {
  const double pct = s.steps_total ? 100.0 * static_cast<double>(s.steps_done) / static_cast<double>(s.steps_total) : 100;
  return fmt::format("{}/{} cells done, {} running, {} pending; {:.0f}% of {:.3g} steps", s.done, s.cells.size(),
                     s.running, s.pending, pct, static_cast<double>(s.steps_total));
}

std::string status_table(const std::vector<Cell>& cells, const SweepStatus& s) {
  std::string md = "| # | cell | state | steps | steps/s | claimed by |\n|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const CellStatus& c = s.cells[i];
    const char* state = c.state == CellState::kDone ? "done" : c.state == CellState::kRunning ? "running" : "pending";
    md += fmt::format("| {} | {} | {} | {}/{} | {} | {} |\n", cells[i].index, cells[i].name(), state, c.steps,
                      cells[i].steps, c.state == CellState::kRunning ? fmt::format("{:.0f}", c.steps_per_s) : "",
                      c.holder);
  }
  return md;
}

}  // namespace docksim::sweep
