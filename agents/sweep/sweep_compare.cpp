// docksim compare — methods of different sweeps side by side (sweep_compare.h).
#include "docksim/agents/sweep/sweep_compare.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "docksim/csv_io.h"
#include "docksim/error.h"
#include "docksim/agents/sweep/shell.h"
#include "docksim/agents/sweep/sweep_tables.h"

namespace docksim::sweep {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Scores {
  std::string file;
  std::vector<std::string> tasks;          // as named in the comparison
  std::vector<std::vector<double>> rows;   // runs × tasks
};

std::string scores_file(const CompareSource& s) {
  const fs::path dir = fs::path(s.dir) / "aggregate" / "scores";
  if (!s.method.empty()) return (dir / (s.method + ".csv")).string();
  std::vector<std::string> found;
  std::error_code ec;
  if (fs::is_directory(dir, ec))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".csv") found.push_back(e.path().stem().string());
  std::sort(found.begin(), found.end());
  if (found.size() != 1)
    throw LoadError({dir.string(), 0, 0}, s.label,
                    found.empty() ? std::string("no scores/<method>.csv (aggregate the sweep first: docksim sweep FILE --aggregate)")
                                  : fmt::format("several methods ({}): name one, {}={}:METHOD", fmt::join(found, ", "),
                                                s.label, s.dir));
  return (dir / (found[0] + ".csv")).string();
}

Scores read_scores(const CompareSource& s, const std::map<std::string, std::string>& names) {
  Scores out;
  out.file = scores_file(s);
  std::error_code ec;
  if (!fs::is_regular_file(out.file, ec))
    throw LoadError({out.file, 0, 0}, s.label, "cannot open file (missing or unreadable)");
  const CsvTable t = read_numeric_csv(out.file);  // header of task names, one row per run
  for (const auto& task : t.header) out.tasks.push_back(names.count(task) ? names.at(task) : task);
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    for (std::size_t c = 0; c < t.rows[r].size(); ++c)
      if (t.rows[r][c] < 0 || t.rows[r][c] > 1)
        throw LoadError({out.file, t.row_lines[r], static_cast<int>(c) + 1}, s.label,
                        fmt::format("expected a success rate in [0, 1] (got {:g})", t.rows[r][c]));
  out.rows = t.rows;
  if (out.tasks.empty() || out.rows.empty())
    throw LoadError({out.file, 0, 0}, s.label, "no runs (expected a header of task names and one row per run)");
  return out;
}

}  // namespace

json compare_numbers(const CompareSpec& spec) {
  if (spec.sources.size() < 2)
    throw LoadError({"", 0, 0}, "sources", fmt::format("expected at least two methods to compare (got {})", spec.sources.size()));
  std::vector<std::string> labels;
  std::vector<Scores> all;
  for (const auto& s : spec.sources) {
    if (std::find(labels.begin(), labels.end(), s.label) != labels.end())
      throw LoadError({s.dir, 0, 0}, s.label, "label given twice (expected one name per method)");
    labels.push_back(s.label);
    all.push_back(read_scores(s, spec.task_names));
  }
  // The tasks every source has, in the first one's order.
  std::vector<std::string> tasks;
  for (const auto& t : all[0].tasks)
    if (std::all_of(all.begin(), all.end(), [&](const Scores& x) {
          return std::find(x.tasks.begin(), x.tasks.end(), t) != x.tasks.end();
        }))
      tasks.push_back(t);
  if (tasks.empty()) {
    std::string got;
    for (std::size_t k = 0; k < all.size(); ++k) got += fmt::format("{}{}: {}", k ? "; " : "", labels[k], fmt::join(all[k].tasks, ", "));
    throw LoadError({all[0].file, 1, 1}, "tasks", fmt::format("no task common to every method (got {}): name them alike "
                                                              "with --task SOURCE_NAME=NAME", got));
  }
  std::map<std::string, agents::ScoreMatrix> scores;
  json sources = json::array();
  for (std::size_t k = 0; k < all.size(); ++k) {
    const Scores& x = all[k];
    agents::ScoreMatrix m(static_cast<Eigen::Index>(x.rows.size()), static_cast<Eigen::Index>(tasks.size()));
    for (std::size_t t = 0; t < tasks.size(); ++t) {
      const auto col = static_cast<std::size_t>(std::find(x.tasks.begin(), x.tasks.end(), tasks[t]) - x.tasks.begin());
      for (std::size_t r = 0; r < x.rows.size(); ++r)
        m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(t)) = x.rows[r][col];
    }
    scores[labels[k]] = m;
    sources.push_back({{"label", labels[k]}, {"scores", x.file}, {"runs", x.rows.size()}, {"tasks", x.tasks}});
  }
  std::uint64_t stream = 0;
  const auto seed = static_cast<std::uint64_t>(spec.seed);
  json j = {{"sweep", "comparison"},
            {"score", "success_rate"},
            {"tasks", tasks},
            {"methods", labels},
            {"sources", sources},
            {"task_names", spec.task_names},
            {"bootstrap", {{"reps", spec.bootstrap}, {"seed", spec.seed}, {"confidence", 0.95},
                           {"method", "stratified bootstrap over runs (rliable), percentile intervals"}}}};
  j.update(rliable_numbers(scores, labels, spec.bootstrap, [&] { return seed * 1000003ull + ++stream; }));
  j["sample_efficiency"] = json::object();  // (plot_sweep.py's key; the sources' curves stay in their sweeps)
  return j;
}

AggregateResult write_comparison(const CompareSpec& spec, const std::string& out, const AggregateOptions& o) {
  AggregateResult res;
  res.dir = out;
  const json j = compare_numbers(spec);
  res.numbers = j;
  fs::create_directories(out);
  auto write_text = [&](const std::string& rel, const std::string& text) {
    AtomicFile f((fs::path(out) / rel).string());
    f.out() << text;
    f.commit();
    res.written.push_back(rel);
  };
  write_text("compare.json", j.dump(1) + "\n");
  json figures = json::array();
  if (o.figures) {
    fs::create_directories(fs::path(out) / "figures");
    const std::string log = (fs::path(out) / "figures" / "plot.log").string();
    const std::string cmd = "MPLBACKEND=Agg " + shell_quote(o.python) + " " +
                            shell_quote((fs::path(o.tools_dir) / "plot_sweep.py").string()) + " " +
                            shell_quote((fs::path(out) / "compare.json").string()) + " --out " +
                            shell_quote((fs::path(out) / "figures").string());
    if (int rc = run_command(cmd, log); rc != 0)
      res.notes.push_back(fmt::format("figures skipped: {} tools/plot_sweep.py failed (exit status {}; needs numpy and "
                                      "matplotlib: Debian's python3-matplotlib); see {}", o.python, rc, log));
    else
      for (const char* f : {"interval_estimates.png", "performance_profile.png", "probability_of_improvement.png"})
        if (fs::exists(fs::path(out) / "figures" / f)) figures.push_back(std::string("figures/") + f);
    for (const auto& f : figures) res.written.push_back(f.get<std::string>());
  }
  std::string md = fmt::format(
      "# Comparison: {}\n\nMethods of different sweeps on the tasks they all have ({}). Intervals are 95 % "
      "stratified-bootstrap confidence intervals ({} resamples, seed {}; rliable, Agarwal et al. 2021). The score is "
      "the success rate (docked episodes / episodes) of each run's evaluation in its sweep.\n\n"
      "| method | runs | tasks there | scores |\n|---|---|---|---|\n",
      fmt::join(j["methods"].get<std::vector<std::string>>(), ", "), fmt::join(j["tasks"].get<std::vector<std::string>>(), ", "),
      spec.bootstrap, spec.seed);
  for (const auto& s : j["sources"])
    md += fmt::format("| {} | {} | {} | `{}` |\n", s["label"].get<std::string>(), s["runs"].get<int>(),
                      fmt::join(s["tasks"].get<std::vector<std::string>>(), ", "), s["scores"].get<std::string>());
  if (!spec.task_names.empty()) {
    md += "\nTasks renamed:";
    for (const auto& [from, to] : spec.task_names) md += fmt::format(" `{}` as `{}`;", from, to);
    md.back() = '.';
    md += "\n";
  }
  md += "\n## Over the tasks (rliable)\n\n" + rliable_markdown(j, j["methods"].get<std::vector<std::string>>());
  if (!figures.empty()) {
    md += "\n## Figures\n\n";
    for (const auto& f : figures) md += fmt::format("![{0}]({0})\n\n", f.get<std::string>());
  }
  write_text("compare.md", md);
  return res;
}

}  // namespace docksim::sweep
