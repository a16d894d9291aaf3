#include "docksim/agents/sweep/sweep_aggregate.h"

#include <algorithm>
#include <functional>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "docksim/agents/eval_stats.h"
#include "docksim/agents/rliable_metrics.h"
#include "docksim/agents/sweep/cell_claim.h"

namespace docksim::sweep {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

json jnum(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
double num(const json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : kNaN;
}

// One finished cell: its evaluation summary and what its logs say.
struct RunData {
  json summary;                    // runs[0] of the evaluation JSON
  int training_episodes = 0;
  double wall_time_s = kNaN;
  std::map<std::int64_t, double> eval_curve;  // step -> success rate of the periodic evaluations
};

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    rows.push_back(std::move(cells));
  }
  return rows;
}

double to_double(const std::string& s) {
  try {
    return std::stod(s);
  } catch (const std::exception&) {
    return kNaN;
  }
}

RunData read_run(const std::string& dir, const EvalSpec& eval) {
  RunData r;
  std::ifstream in(fs::path(dir) / eval.json_name());
  r.summary = json::parse(in).at("runs").at(0);
  r.summary.erase("records");
  const auto log = read_csv((fs::path(dir) / "train_log.csv").string());
  if (log.size() > 1) {
    r.training_episodes = static_cast<int>(log.size() - 1);
    const auto& h = log[0];
    const auto w = std::find(h.begin(), h.end(), "wall_time_s") - h.begin();
    if (static_cast<std::size_t>(w) < log.back().size()) r.wall_time_s = to_double(log.back()[static_cast<std::size_t>(w)]);
  }
  const auto ev = read_csv((fs::path(dir) / "eval_log.csv").string());
  for (std::size_t i = 1; i < ev.size(); ++i)
    if (ev[i].size() > 2) r.eval_curve[static_cast<std::int64_t>(to_double(ev[i][0]))] = to_double(ev[i][2]);
  return r;
}

json interval(const agents::Interval& i) {
  return {{"point", jnum(i.estimate)}, {"low", jnum(i.low)}, {"high", jnum(i.high)}, {"n", i.n}};
}
json interval(const agents::IntervalEstimates& e, std::size_t k) {
  return {{"point", jnum(e.point[k])}, {"low", jnum(e.low[k])}, {"high", jnum(e.high[k])}};
}

std::vector<double> linspace(double a, double b, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(a + (b - a) * i / (n - 1));
  return v;
}

}  // namespace

json rliable_numbers(const std::map<std::string, agents::ScoreMatrix>& scores, const std::vector<std::string>& methods,
                     int reps, const std::function<std::uint64_t()>& next_seed) {
  json j;
  json agg = json::object(), profile = json::object(), poi = json::array();
  const std::vector<double> taus = linspace(0.0, 1.0, 101);
  profile["taus"] = taus;
  for (const auto& [m, x] : scores) {
    const auto e = agents::stratified_bootstrap(
        x,
        [](const agents::ScoreMatrix& s) {
          return std::vector<double>{agents::aggregate_median(s), agents::aggregate_iqm(s), agents::aggregate_mean(s),
                                     agents::aggregate_optimality_gap(s)};
        },
        reps, next_seed());
    agg[m] = {{"runs", x.rows()}, {"tasks", x.cols()}, {"median", interval(e, 0)}, {"iqm", interval(e, 1)},
              {"mean", interval(e, 2)}, {"optimality_gap", interval(e, 3)}};
    const auto p = agents::stratified_bootstrap(
        x, [&](const agents::ScoreMatrix& s) { return agents::score_distribution(s, taus); }, reps, next_seed());
    profile[m] = {{"point", p.point}, {"low", p.low}, {"high", p.high}};
  }
  for (std::size_t a = 0; a < methods.size(); ++a)
    for (std::size_t b = 0; b < methods.size(); ++b) {
      if (a == b || !scores.count(methods[a]) || !scores.count(methods[b])) continue;
      const auto e = agents::stratified_bootstrap(
          scores.at(methods[a]), scores.at(methods[b]),
          [](const agents::ScoreMatrix& x, const agents::ScoreMatrix& y) {
            return std::vector<double>{agents::probability_of_improvement(x, y)};
          },
          reps, next_seed());
      json p = interval(e, 0);
      p["x"] = methods[a];
      p["y"] = methods[b];
      poi.push_back(p);
    }
  j["aggregate"] = agg;
  j["performance_profile"] = profile;
  j["probability_of_improvement"] = poi;
  return j;
}

json aggregate_numbers(const SweepSpec& spec, const std::vector<Cell>& cells, const std::string& out) {
  // ---- methods, tasks, and the finished runs -----------------------------------------------
  std::vector<std::string> tasks, methods;
  for (const auto& s : spec.scenarios) tasks.push_back(s.name);
  std::map<std::pair<std::string, std::string>, std::string> method_of;  // (algo, config) -> name
  for (const auto& a : spec.algorithms)
    for (const auto& c : spec.configs) {
      methods.push_back(spec.configs.size() == 1 ? a : a + "-" + c.name);
      method_of[{a, c.name}] = methods.back();
    }
  std::map<std::tuple<std::string, std::string, std::int64_t>, RunData> runs;  // (task, method, seed)
  json unfinished = json::array();
  for (const auto& c : cells) {
    const std::string dir = c.dir(out);
    if (cell_done(dir, spec.eval))
      runs[{c.scenario, method_of[{c.algo, c.config}], c.seed}] = read_run(dir, spec.eval);
    else
      unfinished.push_back(c.name());
  }
  const int reps = spec.aggregate.bootstrap;
  const auto seed = static_cast<std::uint64_t>(spec.aggregate.seed);
  std::uint64_t stream = 0;  // each interval its own bootstrap stream, in a fixed order
  auto next_seed = [&] { return seed * 1000003ull + ++stream; };

  json j = {{"sweep", spec.name},
            {"file", spec.file},
            {"score", "success_rate"},
            {"tasks", tasks},
            {"methods", methods},
            {"eval", {{"protocol", spec.eval.protocol}, {"episodes", spec.eval.expected_episodes()},
                      {"policy", spec.eval.policy}}},
            {"train_steps", spec.steps},
            {"cells", {{"total", cells.size()}, {"finished", runs.size()}, {"unfinished", unfinished}}},
            {"bootstrap", {{"reps", reps}, {"seed", spec.aggregate.seed}, {"confidence", 0.95},
                           {"method", "stratified bootstrap over runs (rliable), percentile intervals"}}}};

  // ---- per task and method: every seed, IQM over seeds with its 95% CI ---------------------
  json per_task = json::object();
  for (const auto& t : tasks)
    for (const auto& m : methods) {
      json e = {{"seeds", json::array()}, {"success_rate", json::array()}, {"docked", json::array()},
                {"episodes", spec.eval.expected_episodes()}, {"mean_steps_to_goal", json::array()},
                {"mean_return", json::array()}, {"std_return", json::array()}, {"mean_contacts", json::array()},
                {"training_episodes", json::array()}, {"wall_time_s", json::array()}};
      std::vector<double> sr, stg, ret;
      for (std::int64_t s : spec.seeds) {
        auto it = runs.find({t, m, s});
        if (it == runs.end()) continue;
        const json& r = it->second.summary;
        e["seeds"].push_back(s);
        for (const char* k : {"success_rate", "mean_steps_to_goal", "mean_return", "std_return", "mean_contacts"})
          e[k].push_back(jnum(num(r, k)));
        e["docked"].push_back(r.value("docked", 0));
        e["training_episodes"].push_back(it->second.training_episodes);
        e["wall_time_s"].push_back(jnum(it->second.wall_time_s));
        sr.push_back(num(r, "success_rate"));
        stg.push_back(num(r, "mean_steps_to_goal"));
        ret.push_back(num(r, "mean_return"));
      }
      e["iqm_success_rate"] = interval(agents::iqm_bootstrap_ci(sr, reps, next_seed()));
      e["iqm_steps_to_goal"] = interval(agents::iqm_bootstrap_ci(stg, reps, next_seed()));
      e["iqm_return"] = interval(agents::iqm_bootstrap_ci(ret, reps, next_seed()));
      per_task[t][m] = e;
    }
  j["per_task"] = per_task;

  // ---- score matrices: the seeds finished on every task -----------------------------------
  std::map<std::string, agents::ScoreMatrix> scores;
  json matrix_seeds = json::object();
  for (const auto& m : methods) {
    std::vector<std::int64_t> complete;
    for (std::int64_t s : spec.seeds)
      if (std::all_of(tasks.begin(), tasks.end(), [&](const std::string& t) { return runs.count({t, m, s}) > 0; }))
        complete.push_back(s);
    matrix_seeds[m] = complete;
    if (complete.empty()) continue;
    agents::ScoreMatrix x(static_cast<Eigen::Index>(complete.size()), static_cast<Eigen::Index>(tasks.size()));
    for (std::size_t r = 0; r < complete.size(); ++r)
      for (std::size_t t = 0; t < tasks.size(); ++t)
        x(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(t)) =
            num(runs.at({tasks[t], m, complete[r]}).summary, "success_rate");
    scores[m] = x;
  }
  j["matrix_seeds"] = matrix_seeds;

  // ---- rliable: aggregate metrics, probability of improvement, performance profiles --------
  j.update(rliable_numbers(scores, methods, reps, next_seed));

  // ---- sample efficiency: IQM success of the periodic evaluations, at the steps all have ----
  json eff = json::object();
  for (const auto& m : methods) {
    if (!scores.count(m)) continue;
    std::set<std::int64_t> common;
    bool first = true;
    for (std::int64_t s : matrix_seeds[m].get<std::vector<std::int64_t>>())
      for (const auto& t : tasks) {
        std::set<std::int64_t> steps;
        for (const auto& [st, v] : runs.at({t, m, s}).eval_curve) steps.insert(st);
        if (first) common = steps;
        else {
          std::set<std::int64_t> both;
          std::set_intersection(common.begin(), common.end(), steps.begin(), steps.end(), std::inserter(both, both.end()));
          common = both;
        }
        first = false;
      }
    json curve = {{"steps", json::array()}, {"point", json::array()}, {"low", json::array()}, {"high", json::array()}};
    const auto seeds_m = matrix_seeds[m].get<std::vector<std::int64_t>>();
    for (std::int64_t st : common) {
      agents::ScoreMatrix x(static_cast<Eigen::Index>(seeds_m.size()), static_cast<Eigen::Index>(tasks.size()));
      for (std::size_t r = 0; r < seeds_m.size(); ++r)
        for (std::size_t t = 0; t < tasks.size(); ++t)
          x(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(t)) = runs.at({tasks[t], m, seeds_m[r]}).eval_curve.at(st);
      const auto e = agents::stratified_bootstrap(
          x, [](const agents::ScoreMatrix& s) { return std::vector<double>{agents::aggregate_iqm(s)}; }, reps,
          next_seed());
      curve["steps"].push_back(st);
      curve["point"].push_back(e.point[0]);
      curve["low"].push_back(e.low[0]);
      curve["high"].push_back(e.high[0]);
    }
    eff[m] = curve;
  }
  j["sample_efficiency"] = eff;
  return j;
}

}  // namespace docksim::sweep
