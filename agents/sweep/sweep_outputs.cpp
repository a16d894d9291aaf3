// docksim sweep — the files of a sweep's aggregate (sweep_aggregate.h): score matrices (.npz,
// CSV), every run (runs.csv), the numbers (aggregate.json), the figures, results.md.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <sys/wait.h>

#include <fmt/format.h>

#include "docksim/csv_io.h"
#include "docksim/agents/episode_json.h"
#include "docksim/agents/npz.h"
#include "docksim/agents/sweep/cell_claim.h"
#include "docksim/agents/sweep/shell.h"
#include "docksim/agents/sweep/sweep_aggregate.h"
#include "docksim/agents/sweep/sweep_tables.h"

namespace docksim::sweep {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

AggregateResult aggregate_sweep(const SweepSpec& spec, const std::vector<Cell>& cells, const std::string& out,
                                const AggregateOptions& o) {
  AggregateResult res;
  res.dir = (fs::path(out) / "aggregate").string();
  res.cells = static_cast<int>(cells.size());
  const json j = aggregate_numbers(spec, cells, out);
  res.numbers = j;
  res.finished = j["cells"]["finished"].get<int>();
  fs::create_directories(fs::path(res.dir) / "scores");
  auto write_text = [&](const std::string& rel, const std::string& text) {
    AtomicFile f((fs::path(res.dir) / rel).string());
    f.out() << text;
    f.commit();
    res.written.push_back(rel);
  };
  const auto tasks = j["tasks"].get<std::vector<std::string>>();

  // ---- score matrices: .npz and CSV --------------------------------------------------------
  std::vector<agents::NpyArray> arrays;
  for (const auto& m : j["methods"].get<std::vector<std::string>>()) {
    const auto seeds = j["matrix_seeds"][m].get<std::vector<std::int64_t>>();
    if (seeds.empty()) continue;
    std::vector<double> v;  // row-major runs × tasks
    std::string csv;
    for (std::size_t t = 0; t < tasks.size(); ++t) csv += (t ? "," : "") + tasks[t];
    csv += "\n";
    for (std::int64_t s : seeds) {
      for (std::size_t t = 0; t < tasks.size(); ++t) {
        const json& e = j["per_task"][tasks[t]][m];
        const auto& ss = e["seeds"];
        const auto k = static_cast<std::size_t>(std::find(ss.begin(), ss.end(), s) - ss.begin());
        const double x = e["success_rate"][k].is_number() ? e["success_rate"][k].get<double>() : kNaN;
        v.push_back(x);
        csv += (t ? "," : "") + format_double(x);
      }
      csv += "\n";
    }
    arrays.push_back(agents::NpyArray::f64(m, {static_cast<std::int64_t>(seeds.size()), static_cast<std::int64_t>(tasks.size())}, v));
    write_text("scores/" + m + ".csv", csv);
  }
  agents::write_npz((fs::path(res.dir) / "scores.npz").string(), arrays);
  res.written.push_back("scores.npz");

  // ---- every finished run, one row each -----------------------------------------------------
  {
    std::string csv = "scenario,algorithm,config,method,seed,episodes,docked,success_rate,mean_steps_to_goal,"
                      "mean_return,std_return,mean_contacts,mean_thrust_impulse_Ns,mean_thrust_energy_J,training_episodes,"
                      "wall_time_s\n";
    for (const auto& c : cells) {
      const std::string method = spec.configs.size() == 1 ? c.algo : c.algo + "-" + c.config;
      const json& e = j["per_task"][c.scenario][method];
      const auto& ss = e["seeds"];
      const auto it = std::find(ss.begin(), ss.end(), c.seed);
      if (it == ss.end()) continue;
      const auto k = static_cast<std::size_t>(it - ss.begin());
      std::ifstream in(fs::path(c.dir(out)) / spec.eval.json_name());
      const json r = json::parse(in).at("runs").at(0);
      auto f = [&](const char* key) {  // older eval files: the old names (episode_json.h)
        const json* v = agents::field_of(r, key);
        return v && v->is_number() ? format_double(v->get<double>()) : "";
      };
      csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", c.scenario, c.algo, c.config, method, c.seed,
                         f("episodes"), f("docked"), f("success_rate"), f("mean_steps_to_goal"), f("mean_return"),
                         f("std_return"), f("mean_contacts"), f("mean_thrust_impulse_Ns"), f("mean_thrust_energy_J"),
                         e["training_episodes"][k].get<int>(),
                         e["wall_time_s"][k].is_number() ? format_double(e["wall_time_s"][k].get<double>()) : "");
    }
    write_text("runs.csv", csv);
  }
  write_text("aggregate.json", j.dump(1) + "\n");

  // ---- figures: rliable's four plots, and learning curves per task and method ---------------
  json figures = json::array();
  if (o.figures && res.finished > 0) {
    fs::create_directories(fs::path(res.dir) / "figures");
    const std::string log = (fs::path(res.dir) / "figures" / "plot.log").string();
    const std::string cmd = "MPLBACKEND=Agg " + shell_quote(o.python) + " " +
                            shell_quote((fs::path(o.tools_dir) / "plot_sweep.py").string()) + " " +
                            shell_quote((fs::path(res.dir) / "aggregate.json").string()) + " --out " +
                            shell_quote((fs::path(res.dir) / "figures").string());
    if (int rc = run_command(cmd, log); rc != 0) {
      res.notes.push_back(fmt::format("figures skipped: {} tools/plot_sweep.py failed (exit status {}; needs numpy "
                                      "and matplotlib: Debian's python3-matplotlib); see {}", o.python, rc, log));
    } else {
      for (const char* f : {"interval_estimates.png", "performance_profile.png", "probability_of_improvement.png",
                            "sample_efficiency.png"})
        if (fs::exists(fs::path(res.dir) / "figures" / f)) figures.push_back(std::string("figures/") + f);
      for (const auto& t : tasks)
        for (const auto& m : j["methods"].get<std::vector<std::string>>()) {
          std::string c2 = "MPLBACKEND=Agg " + shell_quote(o.python) + " " +
                           shell_quote((fs::path(o.tools_dir) / "plot_learning_curves.py").string());
          const std::string png = fmt::format("figures/learning_{}_{}.png", t, m);
          c2 += " --out " + shell_quote((fs::path(res.dir) / png).string()) + " --title " + shell_quote(t + ", " + m);
          int n = 0;
          for (const auto& c : cells) {
            const std::string method = spec.configs.size() == 1 ? c.algo : c.algo + "-" + c.config;
            if (c.scenario != t || method != m || !cell_done(c.dir(out), spec.eval)) continue;
            c2 += " --label " + shell_quote("seed_" + std::to_string(c.seed)) + " " +
                  shell_quote((fs::path(c.dir(out)) / "train_log.csv").string());
            ++n;
          }
          if (n > 0 && run_command(c2, log + ".learning") == 0) figures.push_back(png);
        }
    }
    for (const auto& f : figures) res.written.push_back(f.get<std::string>());
  }
  write_text("results.md", results_markdown(j, figures));
  return res;
}

}  // namespace docksim::sweep
