// docksim sweep --executor slurm — a Slurm job array with one task per unfinished cell (the
// task id is the cell's number), at most --jobs at once (the %N of --array), each task's output
// in OUT/slurm/logs/<job>_<cell>.out, and a second job that aggregates once the array has ended
// (--dependency=afterany). The scripts go to OUT/slurm/ and are submitted with sbatch; --dry-run
// prints them instead and writes nothing.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <sys/stat.h>

#include <fmt/format.h>

#include "docksim/csv_io.h"
#include "subprocess.h"
#include "docksim/agents/sweep/cell_claim.h"
#include "docksim/agents/sweep/shell.h"
#include "sweep_run.h"

namespace docksim::cli {

namespace fs = std::filesystem;
using sweep::shell_quote;

namespace {

// "0-3,5,7-9": the cell numbers, consecutive ones as ranges.
std::string ranges(const std::vector<int>& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size();) {
    std::size_t j = i;
    while (j + 1 < v.size() && v[j + 1] == v[j] + 1) ++j;
    out += (out.empty() ? "" : ",") + (j == i ? std::to_string(v[i]) : fmt::format("{}-{}", v[i], v[j]));
    i = j + 1;
  }
  return out;
}

std::string header(const SlurmOptions& o, const std::string& name, const std::string& log) {
  std::string h = "#!/bin/bash\n";
  h += fmt::format("#SBATCH --job-name={}\n#SBATCH --output={}\n", name, log);
  if (!o.partition.empty()) h += fmt::format("#SBATCH --partition={}\n", o.partition);
  if (!o.time.empty()) h += fmt::format("#SBATCH --time={}\n", o.time);
  h += fmt::format("#SBATCH --cpus-per-task={}\n", o.cpus_per_task);
  if (!o.mem.empty()) h += fmt::format("#SBATCH --mem={}\n", o.mem);
  h += "#SBATCH --ntasks=1\n";
  for (const auto& e : o.extra) h += "#SBATCH " + e + "\n";
  return h;
}

// sbatch --parsable prints "<job id>[;<cluster>]".
std::string submit(const std::string& sbatch, const std::vector<std::string>& args) {
  std::string cmd = shell_quote(sbatch) + " --parsable";
  for (const auto& a : args) cmd += " " + shell_quote(a);
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  if (!p) throw std::runtime_error("cannot run " + cmd);
  std::string out;
  char buf[512];
  for (std::size_t k; (k = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, k);
  const int status = ::pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  if (status != 0 || out.empty() || !std::isdigit(static_cast<unsigned char>(out[0])))
    throw std::runtime_error(fmt::format("sbatch failed: {}\n  ({})", out, cmd));
  return out.substr(0, out.find(';'));
}

}  // namespace

int submit_slurm(const SweepContext& ctx, const SlurmOptions& o) {
  std::vector<int> todo;
  for (const auto& c : ctx.cells)
    if (!sweep::cell_done(c.dir(ctx.out), ctx.spec.eval)) todo.push_back(c.index);
  const std::string sbatch = o.dry_run ? "sbatch" : find_program("sbatch");
  if (sbatch.empty())
    throw std::invalid_argument("--executor slurm: sbatch not found on PATH: submit from a Slurm login node, or "
                                "install Slurm's client commands (Debian: apt-get install slurm-client; a whole "
                                "cluster: slurm-wlm); --dry-run prints the job scripts without sbatch");
  const std::string exe = self_exe();
  const fs::path sdir = fs::path(ctx.out) / "slurm";
  const std::string cwd = fs::current_path().string();
  const std::string name = "docksim-" + ctx.spec.name;

  // ---- the array: one task per unfinished cell, the task id its number -------------------------
  std::string array = header(o, name, (sdir / "logs" / "%A_%a.out").string());
  array += fmt::format("#SBATCH --array={}%{}\n#SBATCH --chdir={}\n", ranges(todo), std::max(1, o.max_parallel), cwd);
  array += fmt::format("# docksim sweep {}: cell $SLURM_ARRAY_TASK_ID of {} (claims it; skips it when done or held;\n"
                       "# resumes it from its checkpoint). Re-submitting the sweep submits what is left.\n",
                       ctx.file, ctx.cells.size());
  array += fmt::format("exec {} sweep {} --out {} --cell \"$SLURM_ARRAY_TASK_ID\" --executor-name "
                       "\"slurm ${{SLURM_ARRAY_JOB_ID}}_${{SLURM_ARRAY_TASK_ID}}\"\n",
                       shell_quote(exe), shell_quote(ctx.file), shell_quote(ctx.out));
  SlurmOptions agg_o = o;
  agg_o.cpus_per_task = 1;
  std::string aggregate = header(agg_o, name + "-aggregate", (sdir / "logs" / "aggregate_%j.out").string());
  aggregate += fmt::format("#SBATCH --chdir={}\n# After the array (afterany): the tables and figures of the sweep.\n", cwd);
  aggregate += fmt::format("exec {} sweep {} --out {} --aggregate\n", shell_quote(exe), shell_quote(ctx.file),
                           shell_quote(ctx.out));
  if (o.dry_run) {
    std::printf("# %s/array.sbatch (%zu of %zu cells to run)\n%s\n# %s/aggregate.sbatch (sbatch "
                "--dependency=afterany:<array job>)\n%s",
                sdir.c_str(), todo.size(), ctx.cells.size(), array.c_str(), sdir.c_str(), aggregate.c_str());
    return 0;
  }
  if (todo.empty()) {
    std::printf("sweep %s: all %zu cells are done; nothing to submit (docksim sweep %s --aggregate)\n",
                ctx.spec.name.c_str(), ctx.cells.size(), ctx.file.c_str());
    return 0;
  }
  fs::create_directories(sdir / "logs");
  for (const auto& [file, text] : {std::pair{"array.sbatch", array}, {"aggregate.sbatch", aggregate}}) {
    AtomicFile f((sdir / file).string());
    f.out() << text;
    f.commit();
    fs::permissions(sdir / file, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                    fs::perm_options::add);
  }
  const std::string job = submit(sbatch, {(sdir / "array.sbatch").string()});
  const std::string agg = submit(sbatch, {"--dependency=afterany:" + job, (sdir / "aggregate.sbatch").string()});
  {
    std::ofstream jobs(sdir / "jobs.csv", std::ios::app);
    jobs << job << ",array," << ranges(todo) << "\n" << agg << ",aggregate,\n";
  }
  std::printf("sweep %s: submitted job array %s (%zu cells, at most %d at once) and aggregate job %s\n"
              "  logs: %s/logs/\n  follow: squeue -j %s,%s  or  docksim sweep %s --status\n",
              ctx.spec.name.c_str(), job.c_str(), todo.size(), std::max(1, o.max_parallel), agg.c_str(), sdir.c_str(),
              job.c_str(), agg.c_str(), ctx.file.c_str());
  return 0;
}

}  // namespace docksim::cli
