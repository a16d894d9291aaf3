// docksim sweep SWEEP.yaml — a grid of training runs and their evaluations (agents/sweep/),
// resumable cell by cell, on one of three executors:
//   local  a pool of --jobs processes (default: the number of cores)
//   mpi    under `mpirun -n K`: the ranks share out the cells, rank 0 aggregates (started without
//          mpirun, docksim starts `mpirun -n <--jobs>` itself)
//   slurm  a job array (one task per unfinished cell, --jobs at once) and an aggregation job
// then aggregates (--aggregate alone: only that; --status: where the sweep stands).
// Everything is checked before anything is written: the sweep file (file:line:col), every
// scenario, config file and override, and that the cells already in --out were run with the
// same settings. Exit status: 0 done, 1 a cell failed, 2 bad input, 130 stopped.
#include <cstdio>
#include <filesystem>
#include <thread>

#include <unistd.h>

#include <fmt/format.h>

#include "commands.h"
#include "data_dir.h"
#include "docksim/error.h"
#include "docksim/output_dir.h"
#include "docksim/agents/mpi/mpi_launch.h"
#include "mpi_support.h"
#include "subprocess.h"
#include "docksim/agents/sweep/cell_claim.h"
#include "docksim/agents/sweep/sweep_aggregate.h"
#include "docksim/agents/sweep/sweep_status.h"
#include "sweep_run.h"

namespace docksim::cli {

namespace {

namespace fs = std::filesystem;

struct SweepOptions {
  std::string file, executor = "local", out;
  int jobs = 0;
  bool aggregate = false, status = false, dry_run = false;
  std::string partition, time, mem;
  int cpus_per_task = 1;
  std::vector<std::string> sbatch;
  int cell = -1;
  std::string executor_name = "local";
};

class OneProcess final : public SweepRanks {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  std::string host() const override { return sweep::host_name(); }
  void barrier_while(const std::function<void()>&, double) override {}
  bool any(bool flag) override { return flag; }
};

int cores() { return std::max(1u, std::thread::hardware_concurrency()); }

void print_aggregate(const sweep::AggregateResult& r) {
  const auto& j = r.numbers;
  std::printf("\nsweep %s: %d of %d cells finished; over %zu task(s), success rate, 95%% stratified-bootstrap CIs:\n",
              j["sweep"].get<std::string>().c_str(), r.finished, r.cells, j["tasks"].size());
  std::printf("  %-24s %5s  %-26s %-26s\n", "method", "runs", "IQM", "optimality gap");
  for (const auto& m : j["methods"]) {
    const std::string name = m.get<std::string>();
    if (!j["aggregate"].contains(name)) continue;
    const auto& a = j["aggregate"][name];
    auto ci = [](const nlohmann::json& e) {
      return fmt::format("{:.3f} [{:.3f}, {:.3f}]", e["point"].get<double>(), e["low"].get<double>(),
                         e["high"].get<double>());
    };
    std::printf("  %-24s %5d  %-26s %-26s\n", name.c_str(), a["runs"].get<int>(), ci(a["iqm"]).c_str(),
                ci(a["optimality_gap"]).c_str());
  }
  for (const auto& n : r.notes) std::printf("note: %s\n", n.c_str());
  std::printf("wrote %s/{results.md,aggregate.json,scores.npz,scores/,runs.csv%s}\n", r.dir.c_str(),
              r.written.size() > 6 ? ",figures/" : "");
}

sweep::AggregateResult aggregate(const SweepContext& ctx) {
  sweep::AggregateOptions a;
  if (const char* py = std::getenv("DOCKSIM_PYTHON")) a.python = py;
  a.tools_dir = data_path("tools");
  return sweep::aggregate_sweep(ctx.spec, ctx.cells, ctx.out, a);
}

// Started without mpirun: run this very command under `mpirun -n jobs`.
int launch_mpirun(const SweepOptions& o, const SweepContext& ctx) {
  const std::string mpirun = find_program("mpirun");
  if (mpirun.empty())
    throw std::invalid_argument("--executor mpi: mpirun not found on PATH: install OpenMPI (Debian: apt-get install "
                                "openmpi-bin), or start it yourself: mpirun -n K docksim sweep FILE --executor mpi");
  const int ranks = o.jobs > 0 ? o.jobs : cores();
  std::vector<std::string> args = {"-n", std::to_string(ranks)};
  if (::geteuid() == 0) args.push_back("--allow-run-as-root");
  if (ranks > cores()) args.push_back("--oversubscribe");
  args.insert(args.end(), {self_exe(), "sweep", ctx.file, "--executor", "mpi", "--out", ctx.out});
  std::printf("sweep %s: starting %s", ctx.spec.name.c_str(), mpirun.c_str());
  for (const auto& a : args) std::printf(" %s", a.c_str());
  std::printf("\n");
  std::fflush(stdout);
  return wait_child(spawn(mpirun, args, {"", false}));
}

int sweep_main(const SweepOptions& o) {
  // ---- options, the sweep file, every cell: checked before anything is written -------------------
  if (o.executor != "local" && o.executor != "mpi" && o.executor != "slurm")
    throw std::invalid_argument(fmt::format("--executor must be local, mpi or slurm (got '{}')", o.executor));
  if (o.jobs < 0) throw std::invalid_argument(fmt::format("--jobs must be >= 1 (got {})", o.jobs));
  if (o.executor != "slurm")
    for (const auto& [set, name] : {std::pair{!o.partition.empty(), "--partition"}, {!o.time.empty(), "--time"},
                                    {!o.mem.empty(), "--mem"}, {o.cpus_per_task != 1, "--cpus-per-task"},
                                    {!o.sbatch.empty(), "--sbatch"}, {o.dry_run, "--dry-run"}})
      if (set) throw std::invalid_argument(fmt::format("{} applies to --executor slurm only", name));
  if (o.cpus_per_task < 1) throw std::invalid_argument("--cpus-per-task must be >= 1");
  SweepContext ctx;
  ctx.file = fs::absolute(o.file).lexically_normal().string();
  ctx.spec = sweep::load_sweep(o.file, data_path("scenarios"));
  ctx.out = fs::absolute(o.out.empty() ? ctx.spec.out : o.out).lexically_normal().string();
  ctx.cells = sweep::expand(ctx.spec);
  if (o.cell >= 0) return run_cell(ctx, o.cell, o.executor_name);  // checked by whoever started it
  sweep::check_cells(ctx.spec);
  for (const auto& c : ctx.cells)
    if (const std::string problem = spec_mismatch(c, ctx.spec.eval, ctx.out); !problem.empty())
      throw std::invalid_argument(problem);

  if (o.status) {
    const auto s = sweep::sweep_status(ctx.cells, ctx.out, ctx.spec.eval);
    std::printf("%s\nsweep %s (%s): %s", sweep::status_table(ctx.cells, s).c_str(), ctx.spec.name.c_str(),
                ctx.out.c_str(), sweep::summary_line(s).c_str());
    if (s.running_steps_per_s > 0)
      std::printf("; running cells train %.0f steps/s together: about %.0f s to go at that rate",
                  s.running_steps_per_s, static_cast<double>(s.steps_total - s.steps_done) / s.running_steps_per_s);
    std::printf("\n");
    return 0;
  }
  // A read-only place fails here, not in every cell (the directory may not exist yet).
  check_can_create((fs::path(ctx.out) / "aggregate.json").string(), "--out");
  if (o.aggregate) {
    print_aggregate(aggregate(ctx));
    return 0;
  }
  if (o.executor == "slurm") {
    SlurmOptions so{o.partition, o.time, o.mem, o.cpus_per_task, o.jobs > 0 ? o.jobs : 16, o.sbatch, o.dry_run};
    return submit_slurm(ctx, so);
  }

  // ---- local pool, or this MPI rank's share -------------------------------------------------------
  std::unique_ptr<SweepRanks> ranks;
  int jobs = o.jobs > 0 ? o.jobs : cores();
  std::string executor = fmt::format("local {}", ::getpid());
  if (o.executor == "mpi") {
    if (!built_with_mpi()) throw std::invalid_argument(no_mpi_message("--executor mpi"));
    if (mpi::launched_size() == 0) return launch_mpirun(o, ctx);
    ranks = mpi_sweep_ranks();
    jobs = o.jobs > 0 ? o.jobs : 1;
    executor = fmt::format("mpi rank {} of {} on {}", ranks->rank(), ranks->size(), ranks->host());
  } else {
    ranks = std::make_unique<OneProcess>();
  }
  if (ranks->rank() == 0) {
    std::printf("sweep %s: %zu cells (%zu scenarios x %zu algorithms x %zu config sets x %zu seeds) -> %s\n"
                "  executor %s: %d rank(s) x %d cell(s) at a time\n",
                ctx.spec.name.c_str(), ctx.cells.size(), ctx.spec.scenarios.size(), ctx.spec.algorithms.size(),
                ctx.spec.configs.size(), ctx.spec.seeds.size(), ctx.out.c_str(), o.executor.c_str(), ranks->size(),
                jobs);
    std::fflush(stdout);
  }
  const int failed = run_pool(ctx, jobs, *ranks, executor);
  if (failed < 0) return 130;
  if (ranks->rank() != 0) return failed > 0 ? 1 : 0;
  print_aggregate(aggregate(ctx));
  if (failed > 0) {
    std::printf("%d cell(s) failed in this run (see each one's sweep.log); run the sweep again to retry them\n",
                failed);
    return 1;
  }
  return 0;
}

}  // namespace

Action add_sweep(CLI::App& app) {
  auto o = std::make_shared<SweepOptions>();
  app.add_option("sweep", o->file, "Sweep file (YAML: scenarios x algorithms x config sets x seeds; see sweeps/)")
      ->required();
  app.add_option("--executor", o->executor, "local (a process pool), mpi (ranks of mpirun) or slurm (a job array)")
      ->capture_default_str();
  app.add_option("--jobs", o->jobs,
                 "local: cells at once (default: the cores); mpi: ranks to start when not under mpirun (under "
                 "mpirun: cells at once per rank, default 1); slurm: array tasks at once (default 16)");
  app.add_option("--out", o->out, "Sweep directory (default: the sweep file's out, else runs/sweeps/<name>)");
  app.add_flag("--aggregate", o->aggregate, "Only aggregate the finished cells (tables, figures, score matrices)");
  app.add_flag("--status", o->status, "Print the state of every cell and exit");
  app.add_flag("--dry-run", o->dry_run, "slurm: print the job scripts, submit nothing, write nothing");
  app.add_option("--partition", o->partition, "slurm: the partition (sbatch --partition)");
  app.add_option("--time", o->time, "slurm: the time limit of each cell (sbatch --time, e.g. 02:00:00)");
  app.add_option("--cpus-per-task", o->cpus_per_task, "slurm: CPUs of each cell (sbatch --cpus-per-task)")
      ->capture_default_str();
  app.add_option("--mem", o->mem, "slurm: memory of each cell (sbatch --mem, e.g. 4G)");
  app.add_option("--sbatch", o->sbatch, "slurm: one more #SBATCH option, e.g. --sbatch=--account=rl (repeatable)");
  app.add_option("--cell", o->cell, "Run cell I only (what each worker and Slurm array task runs)")->group("");
  app.add_option("--executor-name", o->executor_name, "Who runs the cell (claims and events)")->group("");
  return [o] { return sweep_main(*o); };
}

}  // namespace docksim::cli
