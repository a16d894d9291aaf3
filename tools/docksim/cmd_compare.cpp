// docksim compare — methods of different sweeps side by side, as rliable compares algorithms:
// IQM and friends with CIs, the probability of improvement of every pair, performance profiles
// (agents/include/docksim/agents/sweep/sweep_compare.h). Each source is LABEL=DIR[:METHOD], DIR
// a sweep's output directory after `docksim sweep FILE --aggregate`.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.h"
#include "data_dir.h"
#include "docksim/output_dir.h"
#include "docksim/agents/sweep/sweep_compare.h"

namespace docksim::cli {

namespace {

struct CompareOptions {
  std::vector<std::string> sources, tasks;
  std::string out;
  int bootstrap = 10000;
  std::int64_t seed = 0;
  bool force = false, no_figures = false;
};

sweep::CompareSource parse_source(const std::string& s) {
  const auto eq = s.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == s.size())
    throw std::invalid_argument(fmt::format("source '{}': expected LABEL=SWEEP_DIR[:METHOD]", s));
  sweep::CompareSource c{s.substr(0, eq), s.substr(eq + 1), ""};
  if (const auto colon = c.dir.rfind(':'); colon != std::string::npos) {
    c.method = c.dir.substr(colon + 1);
    c.dir = c.dir.substr(0, colon);
  }
  return c;
}

int compare(const CompareOptions& o) {
  sweep::CompareSpec spec;
  for (const auto& s : o.sources) spec.sources.push_back(parse_source(s));
  for (const auto& t : o.tasks) {
    const auto eq = t.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == t.size())
      throw std::invalid_argument(fmt::format("--task '{}': expected SOURCE_NAME=NAME", t));
    spec.task_names[t.substr(0, eq)] = t.substr(eq + 1);
  }
  if (o.bootstrap < 100) throw std::invalid_argument(fmt::format("--bootstrap must be >= 100 (got {})", o.bootstrap));
  spec.bootstrap = o.bootstrap;
  spec.seed = o.seed;
  sweep::compare_numbers(spec);  // every input checked before anything is written
  OutputDirRules rules;
  rules.markers.push_back("compare.json");
  check_output_dir(o.out, rules, o.force);
  if (o.force) clear_output_dir(o.out, rules);
  sweep::AggregateOptions a;
  if (const char* py = std::getenv("DOCKSIM_PYTHON")) a.python = py;
  a.tools_dir = data_path("tools");
  a.figures = !o.no_figures;
  const sweep::AggregateResult r = sweep::write_comparison(spec, o.out, a);
  const auto& j = r.numbers;
  std::printf("compare over %zu task(s):\n  %-28s IQM success [95%% CI]\n", j["tasks"].size(), "method");
  for (const auto& m : j["methods"]) {
    const auto& e = j["aggregate"][m.get<std::string>()]["iqm"];
    std::printf("  %-28s %.3f [%.3f, %.3f]\n", m.get<std::string>().c_str(), e["point"].get<double>(),
                e["low"].get<double>(), e["high"].get<double>());
  }
  for (const auto& p : j["probability_of_improvement"])
    std::printf("  P(%s > %s) = %.3f [%.3f, %.3f]\n", p["x"].get<std::string>().c_str(), p["y"].get<std::string>().c_str(),
                p["point"].get<double>(), p["low"].get<double>(), p["high"].get<double>());
  for (const auto& n : r.notes) std::fprintf(stderr, "note: %s\n", n.c_str());
  std::printf("wrote %s/{compare.md,compare.json%s}\n", o.out.c_str(), r.written.size() > 2 ? ",figures/" : "");
  return 0;
}

}  // namespace

Action add_compare(CLI::App& app) {
  auto o = std::make_shared<CompareOptions>();
  app.add_option("sources", o->sources, "LABEL=SWEEP_DIR[:METHOD]: a method's runs from a sweep's aggregate "
                                        "(SWEEP_DIR/aggregate/scores/METHOD.csv; METHOD may be left out when it is the only one)")
      ->required()->expected(2, -1);
  app.add_option("--out", o->out, "Directory for compare.md, compare.json and figures/")->required();
  app.add_option("--task", o->tasks, "SOURCE_NAME=NAME: a task under another name in some sweep (e.g. "
                                     "paper-2d-shaped=paper-2d: the same starts and success test)");
  app.add_option("--bootstrap", o->bootstrap, "Bootstrap resamples for the confidence intervals");
  app.add_option("--seed", o->seed, "Seed of the bootstrap");
  app.add_flag("--no-figures", o->no_figures, "Write the tables only (no tools/plot_sweep.py)");
  app.add_flag("--force", o->force, "Replace --out whole if it exists and is not empty (a docksim output directory only)");
  return [o] { return compare(*o); };
}

}  // namespace docksim::cli
