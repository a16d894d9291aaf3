// docksim sweep --cell I — one cell: claim, train (or resume), evaluate, release.
//   done already (a valid evaluation)          -> exit 0, nothing run
//   claimed by another process                 -> exit 3
//   RUN/checkpoint.npz exists                  -> docksim train ... --resume (a finished run
//                                                 resumes to its end at once)
//   then docksim eval RUN under the sweep's protocol; the evaluation JSON marks the cell done.
// SIGINT/SIGTERM are passed to the running train (which checkpoints) or eval; exit 130.
#include <atomic>
#include <chrono>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <thread>

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "docksim/csv_io.h"
#include "docksim/error.h"
#include "subprocess.h"
#include "docksim/agents/sweep/cell_claim.h"
#include "sweep_run.h"

namespace docksim::cli {

namespace fs = std::filesystem;

namespace {

std::atomic<bool> g_cell_stop{false};
extern "C" void on_cell_signal(int) { g_cell_stop = true; }

// Runs docksim with `args`, output appended to the cell's log; passes a stop on to it.
int run_child(const std::vector<std::string>& args, const std::string& log) {
  {
    std::ofstream l(log, std::ios::app);
    l << "\n[" << sweep::utc_timestamp() << "] docksim";
    for (const auto& a : args) l << " " << a;
    l << "\n";
  }
  const pid_t pid = spawn(own_binary(), args, {log, true});
  bool forwarded = false;
  while (true) {
    if (auto rc = poll_child(pid)) return *rc;
    if (g_cell_stop && !forwarded) {
      terminate_child(pid);
      forwarded = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

}  // namespace

std::string spec_mismatch(const sweep::Cell& c, const sweep::EvalSpec& eval, const std::string& out) {
  const fs::path path = fs::path(c.dir(out)) / "sweep_cell.json";
  std::ifstream in(path);
  if (!in) return "";
  nlohmann::json recorded;
  try {
    recorded = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return "";  // unreadable: rewritten when the cell runs
  }
  const nlohmann::json now = c.spec_json(eval);
  for (const auto& [k, v] : now.items())
    if (!recorded.contains(k) || recorded[k] != v)
      return fmt::format("{}: {}: the cell was run with another setting (got {}, recorded {}): keep the sweep file "
                         "as it was, or choose another --out (or remove {} to run the cell afresh)",
                         path.string(), k, v.dump(), recorded.contains(k) ? recorded[k].dump() : "none",
                         c.dir(out));
  return "";
}

void sweep_event(const SweepContext& ctx, const sweep::Cell& c, const std::string& event, const std::string& executor,
                 const std::string& detail) {
  const std::string path = (fs::path(ctx.out) / "sweep_events.csv").string();
  fs::create_directories(ctx.out);
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) return;
  std::string line;
  if (::lseek(fd, 0, SEEK_END) == 0) line = "time,cell,index,event,host,pid,executor,detail\n";
  std::string d = detail;
  for (char& ch : d)
    if (ch == ',' || ch == '\n') ch = ';';
  line += fmt::format("{},{},{},{},{},{},{},{}\n", sweep::utc_timestamp(), c.name(), c.index, event, sweep::host_name(), ::getpid(),
                      executor, d);
  (void)!::write(fd, line.data(), line.size());  // one write with O_APPEND: lines never interleave
  ::close(fd);
}

int run_cell(const SweepContext& ctx, int index, const std::string& executor) {
  if (index < 0 || index >= static_cast<int>(ctx.cells.size()))
    throw std::invalid_argument(fmt::format("--cell: no cell {} (the sweep has cells 0 to {})", index,
                                            ctx.cells.size() - 1));
  const sweep::Cell& c = ctx.cells[static_cast<std::size_t>(index)];
  const std::string dir = c.dir(ctx.out);
  if (sweep::cell_done(dir, ctx.spec.eval)) {
    std::printf("cell %d %s: done already\n", index, c.name().c_str());
    return kCellDone;
  }
  auto claim = sweep::CellClaim::try_claim(dir, executor);
  if (!claim) {
    const auto h = sweep::claim_holder(dir);
    std::printf("cell %d %s: claimed by %s\n", index, c.name().c_str(), h ? h->dump().c_str() : "another process");
    return kCellClaimed;
  }
  if (sweep::cell_done(dir, ctx.spec.eval)) return kCellDone;  // finished while we looked
  std::signal(SIGINT, on_cell_signal);
  std::signal(SIGTERM, on_cell_signal);

  // ---- the cell's record: what it runs (a restarted sweep must agree, cmd_sweep.cpp) --------
  const std::string spec_path = (fs::path(dir) / "sweep_cell.json").string();
  if (const std::string problem = spec_mismatch(c, ctx.spec.eval, ctx.out); !problem.empty())
    throw std::invalid_argument(problem);
  if (!fs::exists(spec_path)) {
    AtomicFile f(spec_path);
    f.out() << c.spec_json(ctx.spec.eval).dump(1) << "\n";
    f.commit();
  }
  const std::string log = (fs::path(dir) / "sweep.log").string();

  // ---- train, or resume from the checkpoint ------------------------------------------------
  const bool resume = fs::exists(fs::path(dir) / "checkpoint.npz");
  sweep_event(ctx, c, resume ? "train_resume" : "train_start", executor);
  std::printf("cell %d %s: %s (log: %s)\n", index, c.name().c_str(), resume ? "resuming training" : "training",
              log.c_str());
  std::fflush(stdout);
  const int train_rc = run_child(sweep::train_args(c, dir, resume), log);
  if (g_cell_stop || train_rc == kCellInterrupted || train_rc == 128 + SIGTERM || train_rc == 128 + SIGINT) {
    sweep_event(ctx, c, "interrupted", executor, fmt::format("train exit status {}", train_rc));
    return kCellInterrupted;
  }
  if (train_rc != 0) {
    sweep_event(ctx, c, "failed", executor, fmt::format("train exit status {}; see {}", train_rc, log));
    std::fprintf(stderr, "cell %d %s: training failed (exit status %d): see %s\n", index, c.name().c_str(), train_rc,
                 log.c_str());
    return kCellFailed;
  }
  sweep_event(ctx, c, "train_done", executor);

  // ---- evaluate -------------------------------------------------------------------------------
  const int eval_rc = run_child(sweep::eval_args(ctx.spec.eval, dir), log);
  if (g_cell_stop) {
    sweep_event(ctx, c, "interrupted", executor, "during eval");
    return kCellInterrupted;
  }
  if (eval_rc != 0 || !sweep::cell_done(dir, ctx.spec.eval)) {
    sweep_event(ctx, c, "failed", executor, fmt::format("eval exit status {}; see {}", eval_rc, log));
    std::fprintf(stderr, "cell %d %s: evaluation failed (exit status %d): see %s\n", index, c.name().c_str(), eval_rc,
                 log.c_str());
    return kCellFailed;
  }
  sweep_event(ctx, c, "done", executor);
  std::printf("cell %d %s: done\n", index, c.name().c_str());
  return kCellDone;
}

}  // namespace docksim::cli
