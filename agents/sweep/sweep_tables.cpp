#include "docksim/agents/sweep/sweep_tables.h"

#include <cmath>

#include <fmt/format.h>

namespace docksim::sweep {

using nlohmann::json;

namespace {

std::string num(const json& v, int digits = 1, double scale = 1.0) {
  return v.is_number() ? fmt::format("{:.{}f}", scale * v.get<double>(), digits) : "–";
}
// "99.0 % [98.0, 100.0]" from {point, low, high}
std::string ci(const json& e, int digits = 1, double scale = 1.0, const char* unit = "") {
  if (!e.is_object() || !e["point"].is_number()) return "–";
  return fmt::format("{}{} [{}, {}]", num(e["point"], digits, scale), unit, num(e["low"], digits, scale),
                     num(e["high"], digits, scale));
}
std::string joined(const json& a, int digits = 1) {
  std::string out;
  for (const auto& v : a) out += (out.empty() ? "" : ", ") + num(v, digits);
  return out.empty() ? "–" : out;
}

}  // namespace

std::string rliable_markdown(const json& j, const std::vector<std::string>& methods) {
  std::string md = "| method | runs | median | IQM | mean | optimality gap |\n|---|---|---|---|---|---|\n";
  for (const auto& m : methods) {
    if (!j["aggregate"].contains(m)) continue;
    const json& a = j["aggregate"][m];
    md += fmt::format("| {} | {} | {} | {} | {} | {} |\n", m, a["runs"].get<int>(), ci(a["median"], 3),
                      ci(a["iqm"], 3), ci(a["mean"], 3), ci(a["optimality_gap"], 3));
  }
  md += "\nThe optimality gap is 1 − mean(min(score, 1)): the shortfall from docking every time (lower is better).\n\n";

  md += "### Probability of improvement\n\nP(X > Y): the chance that a run of X scores higher than a run of Y on a "
        "task (Mann–Whitney U over run pairs, ties counting half), averaged over tasks.\n\n"
        "| X | Y | P(X > Y) [95% CI] |\n|---|---|---|\n";
  for (const auto& p : j["probability_of_improvement"])
    md += fmt::format("| {} | {} | {} |\n", p["x"].get<std::string>(), p["y"].get<std::string>(), ci(p, 3));

  md += "\n### Performance profile\n\nThe fraction of runs × tasks with a success rate above τ (rliable's score "
        "distribution; the curve over τ ∈ [0, 1] is in the figure).\n\n| method | τ = 0.25 | τ = 0.5 | τ = 0.75 | "
        "τ = 0.9 | τ = 0.95 |\n|---|---|---|---|---|---|\n";
  const json& prof = j["performance_profile"];
  for (const auto& m : methods) {
    if (!prof.contains(m)) continue;
    md += "| " + m;
    for (int k : {25, 50, 75, 90, 95})
      md += " | " + ci(json{{"point", prof[m]["point"][k]}, {"low", prof[m]["low"][k]}, {"high", prof[m]["high"][k]}}, 2);
    md += " |\n";
  }

  return md;
}

std::string results_markdown(const json& j, const json& figures) {
  const auto tasks = j["tasks"].get<std::vector<std::string>>();
  const auto methods = j["methods"].get<std::vector<std::string>>();
  const int episodes = j["eval"]["episodes"].get<int>();
  std::string md = fmt::format(
      "# Sweep `{}`: results\n\n"
      "From `{}`: {} of {} cells finished. Training {} steps per run; evaluation: the {} protocol, {} episodes per "
      "run, the {} policy. Intervals are 95 % stratified-bootstrap confidence intervals ({} resamples, seed {}; "
      "rliable, Agarwal et al. 2021). The score is the success rate (docked episodes / episodes).\n\n",
      j["sweep"].get<std::string>(), j["file"].get<std::string>(), j["cells"]["finished"].get<int>(),
      j["cells"]["total"].get<int>(), j["train_steps"].get<std::int64_t>(), j["eval"]["protocol"].get<std::string>(),
      episodes, j["eval"]["policy"].get<std::string>(), j["bootstrap"]["reps"].get<int>(),
      j["bootstrap"]["seed"].get<std::int64_t>());
  if (!j["cells"]["unfinished"].empty()) {
    md += "Not finished (left out of every table):";
    for (const auto& c : j["cells"]["unfinished"]) md += " `" + c.get<std::string>() + "`";
    md += "\n\n";
  }

  // ---- per task ---------------------------------------------------------------------------
  md += "## Per task (IQM over seeds)\n\n";
  for (const auto& t : tasks) {
    md += fmt::format("### {}\n\n| method | seeds | docked per seed (of {}) | IQM success [95% CI] | IQM steps to goal "
                      "[95% CI] | IQM return [95% CI] | training episodes per seed | wall clock per run [s] |\n"
                      "|---|---|---|---|---|---|---|---|\n", t, episodes);
    for (const auto& m : methods) {
      const json& e = j["per_task"][t][m];
      md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", m, e["seeds"].size(), joined(e["docked"], 0),
                        ci(e["iqm_success_rate"], 1, 100, " %"), ci(e["iqm_steps_to_goal"]), ci(e["iqm_return"], 0),
                        joined(e["training_episodes"], 0), joined(e["wall_time_s"], 0));
    }
    md += "\n";
  }

  // ---- over the tasks: rliable ------------------------------------------------------------
  md += fmt::format("## Over all {} tasks (rliable)\n\nSuccess rate of runs × tasks; a method's runs are the seeds "
                    "finished on every task.\n\n", tasks.size());
  md += rliable_markdown(j, methods);
  md += "\n### Sample efficiency\n\nIQM over runs × tasks of the success rate of the deterministic evaluations "
        "during training (at the steps every run has).\n\n| method | evaluations | first step: IQM [95% CI] | last step: "
        "IQM [95% CI] |\n|---|---|---|---|\n";
  for (const auto& m : methods) {
    if (!j["sample_efficiency"].contains(m)) continue;
    const json& c = j["sample_efficiency"][m];
    const std::size_t n = c["steps"].size();
    if (n == 0) continue;
    auto at = [&](std::size_t k) {
      return fmt::format("{}: {}", c["steps"][k].get<std::int64_t>(),
                         ci(json{{"point", c["point"][k]}, {"low", c["low"][k]}, {"high", c["high"][k]}}, 3));
    };
    md += fmt::format("| {} | {} | {} | {} |\n", m, n, at(0), at(n - 1));
  }

  if (!figures.empty()) {
    md += "\n## Figures\n\n";
    for (const auto& f : figures) md += fmt::format("![{0}]({0})\n\n", f.get<std::string>());
  }
  md += "\nFiles: `scores.npz` (one runs × tasks array per method: rliable's score_dict), `scores/<method>.csv`, "
        "`runs.csv` (every finished run), `aggregate.json` (every number here).\n";
  return md;
}

}  // namespace docksim::sweep
