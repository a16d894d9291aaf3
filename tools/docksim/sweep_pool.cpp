// docksim sweep — the pool of a local or MPI executor: up to `jobs` cells at a time, each in a
// child process (`docksim sweep FILE --cell I`, which claims it), until every cell is done, has
// failed here, or has been waited for while another executor held it. With MPI every rank runs
// this pool over the same cells (starting at different ones); the claims share them out.
// Rank 0 prints the progress of the whole sweep, read from the sweep directory.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <thread>

#include <unistd.h>

#include <fmt/format.h>

#include "mpi_support.h"
#include "subprocess.h"
#include "docksim/agents/sweep/cell_claim.h"
#include "docksim/agents/sweep/sweep_status.h"
#include "sweep_run.h"

namespace docksim::cli {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::atomic<bool> g_pool_stop{false};
extern "C" void on_pool_signal(int) { g_pool_stop = true; }

std::string duration(double s) {
  if (!std::isfinite(s)) return "?";
  if (s < 120) return fmt::format("{:.0f} s", s);
  if (s < 7200) return fmt::format("{:.1f} min", s / 60);
  return fmt::format("{:.1f} h", s / 3600);
}

// The sweep's progress line: cells, steps, and an ETA from the steps trained since this
// process started (evaluations and start-up included in the rate, so the ETA is honest; a
// resumed cell's steps between its checkpoint and its last log line count once, as redone).
class SweepProgress {
 public:
  explicit SweepProgress(const SweepContext& ctx) : ctx_(ctx), tty_(isatty(2)), start_(Clock::now()) {
    const auto s = sweep::sweep_status(ctx_.cells, ctx_.out, ctx_.spec.eval, &done_);
    steps_at_start_ = s.steps_done;
    last_done_ = s.done;
  }
  void update(bool force = false) {
    const auto s = sweep::sweep_status(ctx_.cells, ctx_.out, ctx_.spec.eval, &done_);
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    // A cell resumed from its checkpoint counts again from the checkpoint's step, below its last
    // logged one: the steps lost that way are not progress of this process (nor negative).
    steps_at_start_ = std::min(steps_at_start_, s.steps_done);
    const double rate = static_cast<double>(s.steps_done - steps_at_start_) / std::max(1e-9, elapsed);
    const double eta = rate > 0 ? static_cast<double>(s.steps_total - s.steps_done) / rate : NAN;
    const bool changed = s.done != last_done_;
    last_done_ = s.done;
    if (!tty_ && !force && !changed && elapsed - last_print_ < 60) return;
    last_print_ = elapsed;
    std::fprintf(stderr, "%ssweep %s: %s; %.0f steps/s, %s elapsed, ETA %s%s", tty_ ? "\r\033[K" : "",
                 ctx_.spec.name.c_str(), sweep::summary_line(s).c_str(), rate, duration(elapsed).c_str(),
                 s.done == static_cast<int>(s.cells.size()) ? "0 s" : duration(eta).c_str(), tty_ ? "" : "\n");
    std::fflush(stderr);
  }
  void finish() {
    update(true);
    if (tty_) std::fputc('\n', stderr);
  }

 private:
  const SweepContext& ctx_;
  bool tty_;
  Clock::time_point start_;
  std::int64_t steps_at_start_ = 0;
  int last_done_ = 0;
  std::vector<char> done_;  // cells known to be done
  double last_print_ = -1e9;
};

enum class Slot { kTodo, kRunning, kFinished, kFailed, kHeldElsewhere };

}  // namespace

int run_pool(const SweepContext& ctx, int jobs, SweepRanks& ranks, const std::string& executor) {
  std::signal(SIGINT, on_pool_signal);
  std::signal(SIGTERM, on_pool_signal);
  const std::size_t n = ctx.cells.size();
  const bool rank0 = ranks.rank() == 0;
  std::vector<Slot> slot(n, Slot::kTodo);
  std::vector<Clock::time_point> retry_at(n, Clock::now());
  struct Running {
    pid_t pid;
    std::size_t cell;
  };
  std::vector<Running> running;
  std::unique_ptr<SweepProgress> progress;
  if (rank0) progress = std::make_unique<SweepProgress>(ctx);
  const std::string exe = own_binary();
  int failed = 0;
  auto last_progress = Clock::now();

  while (true) {
    // ---- stop: every running cell checkpoints and ends ---------------------------------------
    if (g_pool_stop) {
      for (const auto& r : running) terminate_child(r.pid);
      for (const auto& r : running) wait_child(r.pid);
      if (rank0) {
        progress->finish();
        std::fprintf(stderr, "sweep stopped: the running cells wrote checkpoints; run the same command again to "
                             "continue\n");
      }
      return -1;
    }
    // ---- start cells while slots are free (rank r starts its scan at the r-th cell) -----------
    for (std::size_t k = 0; k < n && static_cast<int>(running.size()) < jobs; ++k) {
      const std::size_t i = (k + static_cast<std::size_t>(ranks.rank())) % n;
      if (slot[i] != Slot::kTodo && !(slot[i] == Slot::kHeldElsewhere && Clock::now() >= retry_at[i])) continue;
      const std::string dir = ctx.cells[i].dir(ctx.out);
      if (sweep::cell_done(dir, ctx.spec.eval)) {
        slot[i] = Slot::kFinished;
        continue;
      }
      if (sweep::claim_holder(dir)) {
        slot[i] = Slot::kHeldElsewhere;
        retry_at[i] = Clock::now() + std::chrono::seconds(3);
        continue;
      }
      const std::vector<std::string> args = {"sweep", ctx.file, "--out", ctx.out, "--cell", std::to_string(i),
                                             "--executor-name", executor};
      running.push_back({spawn(exe, args, {(fs::path(dir) / "sweep.log").string(), true}), i});
      slot[i] = Slot::kRunning;
    }
    // ---- collect the cells that ended --------------------------------------------------------
    for (std::size_t r = 0; r < running.size();) {
      const auto rc = poll_child(running[r].pid);
      if (!rc) {
        ++r;
        continue;
      }
      const std::size_t i = running[r].cell;
      if (*rc == kCellDone && sweep::cell_done(ctx.cells[i].dir(ctx.out), ctx.spec.eval)) {
        slot[i] = Slot::kFinished;
      } else if (*rc == kCellClaimed) {
        slot[i] = Slot::kHeldElsewhere;
        retry_at[i] = Clock::now() + std::chrono::seconds(3);
      } else if (!g_pool_stop) {
        slot[i] = Slot::kFailed;
        ++failed;
        std::fprintf(stderr, "\nsweep: cell %zu %s failed (exit status %d): see %s/sweep.log\n", i,
                     ctx.cells[i].name().c_str(), *rc, ctx.cells[i].dir(ctx.out).c_str());
      }
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(r));
    }
    bool open = !running.empty();
    for (Slot s : slot) open = open || s == Slot::kTodo || s == Slot::kHeldElsewhere;
    if (!open) break;
    if (rank0 && Clock::now() - last_progress >= std::chrono::seconds(2)) {
      progress->update();
      last_progress = Clock::now();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  // ---- the other ranks (MPI) finish theirs; rank 0 keeps reporting -------------------------------
  ranks.barrier_while([&] { if (rank0) progress->update(); }, 2.0);
  if (rank0) progress->finish();
  return failed;
}

}  // namespace docksim::cli
