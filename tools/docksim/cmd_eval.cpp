// docksim eval — deterministic evaluation of trained policies, alone and aggregated over runs.
//   paper protocol: 2 runs × 5 episodes (run r starts from seed + r and continues), as the
//                   paper's Tables II–IV; full protocol: --episodes N from one seed.
// Per policy: docked, success rate, mean steps to goal over docked episodes, return mean ± std,
// thrust impulse and energy (docs/outputs.md has every field of the JSON). Over several
// policies (seeds): the interquartile mean of each per-run figure with a 95% bootstrap
// confidence interval (agents/include/docksim/agents/eval_stats.h, rliable style). Writes eval.json and eval.md
// (paper protocol; eval_full.json / eval_full.md for the full one) into each run directory
// (an earlier evaluation's are replaced only with --force), and the aggregate into --out
// (default: the directory of seed_* runs given).
// "baseline" (with --scenario) evaluates the classical controller under the same protocol.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "docksim/csv_io.h"
#include "docksim/error.h"
#include "docksim/output_dir.h"
#include "docksim/scenario.h"
#include "docksim/agents/episode_json.h"
#include "docksim/agents/eval_stats.h"
#include "controllers.h"
#include "docksim/agents/policy_file.h"
#include "docksim/agents/policy_scenario.h"
#include "docksim/agents/rollout.h"

namespace docksim::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct EvalOptions {
  std::vector<std::string> inputs;
  std::string scenario, protocol = "paper", out;
  int episodes = 100;
  bool episodes_given = false;  // --episodes on the command line (the paper protocol has its own)
  std::optional<std::uint64_t> seed;
  int bootstrap = 10000;
  std::string which = "last";  // policy.npz or policy_best.npz of run directories
  bool force = false;          // overwrite earlier eval outputs
};

struct PolicyRef {
  std::string policy, run_dir, label;
};

std::vector<PolicyRef> expand(const std::string& arg, const std::string& file, std::string& group_dir) {
  if (is_baseline(arg) && !fs::exists(arg)) return {{arg, "", "baseline"}};
  if (fs::is_regular_file(arg)) return {{arg, "", fs::path(arg).filename().string()}};
  if (!fs::is_directory(arg)) throw LoadError({arg, 0, 0}, "", "no such policy file or run directory");
  if (fs::is_regular_file(fs::path(arg) / file))
    return {{(fs::path(arg) / file).string(), arg, fs::path(arg).lexically_normal().filename().string()}};
  std::vector<PolicyRef> refs;
  std::vector<fs::path> dirs;
  for (const auto& e : fs::directory_iterator(arg))
    if (e.is_directory() && fs::is_regular_file(e.path() / file)) dirs.push_back(e.path());
  std::sort(dirs.begin(), dirs.end());
  for (const auto& d : dirs) refs.push_back({(d / file).string(), d.string(), d.filename().string()});
  if (refs.empty()) throw LoadError({arg, 0, 0}, "", fmt::format("no {} in this directory or its subdirectories", file));
  group_dir = arg;
  return refs;
}

std::string num(double v, int digits = 1) { return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : "-"; }
json jnum(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

struct PolicyEval {
  PolicyRef ref;
  std::string algorithm;
  agents::RunSummary s;
  std::vector<agents::EpisodeRecord> records;
};

json summary_json(const PolicyEval& e) {
  json eps = json::array();
  for (const auto& r : e.records) eps.push_back(agents::episode_json(r));
  json j = {{"policy", e.ref.policy}, {"label", e.ref.label}, {"algorithm", e.algorithm}};
  agents::add_summary_json(j, e.s);
  j["records"] = std::move(eps);
  return j;
}

std::string table(const std::vector<PolicyEval>& evals, const json* agg) {
  std::string md = "| policy | algorithm | docked | success rate | steps to goal | return (mean ± std) | contacts per "
                   "episode (outside / inside) | largest impulse [N s] | thrust impulse [N s] | thrust energy [J] |\n"
                   "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& e : evals)
    md += fmt::format("| {} | {} | {}/{} | {}% | {} | {} ± {} | {} ({} / {}) | {} | {} | {} |\n", e.ref.label, e.algorithm,
                      e.s.docked, e.s.episodes, num(100 * e.s.success_rate), num(e.s.mean_steps_to_goal),
                      num(e.s.mean_return), num(e.s.std_return), num(e.s.mean_contacts, 2),
                      num(e.s.mean_by_zone[static_cast<std::size_t>(ContactZone::kOutside)], 2),
                      num(e.s.mean_by_zone[static_cast<std::size_t>(ContactZone::kMouth)] +
                              e.s.mean_by_zone[static_cast<std::size_t>(ContactZone::kCone)] +
                              e.s.mean_by_zone[static_cast<std::size_t>(ContactZone::kBore)], 2),
                      num(e.s.max_impulse, 2), num(e.s.mean_thrust_impulse), num(e.s.mean_thrust_energy));
  if (agg) {
    auto cell = [&](const char* k, double scale, const char* unit) {
      const json& c = (*agg)[k];
      if (c["iqm"].is_null()) return std::string("-");
      return fmt::format("{}{} [{}, {}]", num(scale * c["iqm"].get<double>()), unit,
                         num(scale * c["ci_low"].get<double>()), num(scale * c["ci_high"].get<double>()));
    };
    md += fmt::format("| **IQM [95% CI], {} runs** | | | {} | {} | {} | {} | | {} | {} |\n", evals.size(),
                      cell("success_rate", 100, "%"), cell("mean_steps_to_goal", 1, ""), cell("mean_return", 1, ""),
                      cell("mean_contacts", 1, ""), cell("mean_thrust_impulse_Ns", 1, ""),
                      cell("mean_thrust_energy_J", 1, ""));
  }
  return md;
}

// eval.json / eval.md for the paper protocol, eval_full.json / eval_full.md for the full one.
void write_outputs(const std::string& dir, const std::string& stem, const json& j, const std::string& md) {
  fs::create_directories(dir);
  AtomicFile jf((fs::path(dir) / (stem + ".json")).string());
  jf.out() << j.dump(1) << "\n";
  jf.commit();
  AtomicFile mf((fs::path(dir) / (stem + ".md")).string());
  mf.out() << md;
  mf.commit();
}

int eval(const EvalOptions& o) {
  if (o.protocol != "paper" && o.protocol != "full")
    throw std::invalid_argument(fmt::format("--protocol must be paper or full (got '{}')", o.protocol));
  if (o.episodes < 1) throw std::invalid_argument("--episodes must be >= 1");
  if (o.episodes_given && o.protocol == "paper")
    throw std::invalid_argument(fmt::format("--episodes: the paper protocol always runs 2 runs x 5 episodes (got "
                                            "--episodes {}); give --protocol full for {} episodes", o.episodes,
                                            o.episodes));
  if (o.which != "last" && o.which != "best")
    throw std::invalid_argument(fmt::format("--policy must be last or best (got '{}')", o.which));
  const std::string file = o.which == "best" ? "policy_best.npz" : "policy.npz";
  std::vector<PolicyRef> refs;
  std::string group_dir;
  for (const auto& a : o.inputs) {
    auto r = expand(a, file, group_dir);
    refs.insert(refs.end(), r.begin(), r.end());
  }
  if (refs.size() > 1 && o.inputs.size() > 1) group_dir.clear();
  std::string scenario_path = o.scenario;
  if (scenario_path.empty()) {
    if (is_baseline(refs[0].policy))
      throw std::invalid_argument("the baseline needs a scenario: give --scenario");
    scenario_path = agents::find_policy_scenario(agents::load_policy(refs[0].policy), refs[0].policy);
  }
  auto scenario = std::make_shared<const ScenarioDef>(load_scenario(scenario_path));
  const std::uint64_t seed = o.seed.value_or(scenario->seed);
  const std::string stem = std::string(o.protocol == "paper" ? "eval" : "eval_full") + (o.which == "best" ? "_best" : "");
  const std::string out = !o.out.empty() ? o.out : group_dir;
  const bool write_group = !out.empty() && (refs.size() > 1 || refs[0].run_dir.empty());
  {  // an earlier evaluation's files are kept unless --force (before anything is evaluated)
    std::vector<std::string> dirs;
    for (const auto& r : refs)
      if (!r.run_dir.empty()) dirs.push_back(r.run_dir);
    if (write_group) dirs.push_back(out);
    for (const auto& d : dirs)
      for (const char* ext : {".json", ".md"})
        if (const fs::path f = fs::path(d) / (stem + ext); !o.force && fs::exists(f))
          throw std::invalid_argument(fmt::format("{}: an earlier evaluation's output: give --force to replace it{}",
                                                  f.string(), o.out.empty() ? "" : ", or choose another --out"));
    for (const auto& d : dirs)  // a read-only place fails before the episodes, not after them
      check_can_create((fs::path(d) / (stem + ".json")).string(),
                       write_group && d == out && !o.out.empty() ? "--out" : "");
  }
  const int runs = o.protocol == "paper" ? 2 : 1, per_run = o.protocol == "paper" ? 5 : o.episodes;
  const std::string protocol = o.protocol == "paper" ? "paper (2 runs x 5 episodes, deterministic policy)"
                                                     : fmt::format("full ({} episodes, deterministic policy)", per_run);

  // ---- every policy under the protocol ----------------------------------------------------
  std::vector<PolicyEval> evals;
  for (const auto& ref : refs) {
    DockingEnv env(scenario);
    std::string algorithm;
    auto controller = make_controller(ref.policy, env, &algorithm);
    PolicyEval e{ref, algorithm, {}, {}};
    for (int r = 0; r < runs; ++r)
      for (int k = 0; k < per_run; ++k) {
        auto rec = agents::run_episode(env, *controller, k == 0 ? std::optional<std::uint64_t>(seed + r) : std::nullopt);
        rec.run = r;
        rec.index = k;
        e.records.push_back(rec);
      }
    e.s = agents::summarize(e.records);
    evals.push_back(std::move(e));
  }

  // ---- aggregate over runs: IQM and bootstrap CI of each per-run figure --------------------
  // (only over runs of one algorithm: an IQM across PPO and TD3, or the baseline, means nothing)
  json agg;
  const bool one_algorithm = std::all_of(evals.begin(), evals.end(),
                                         [&](const PolicyEval& e) { return e.algorithm == evals[0].algorithm; });
  if (evals.size() > 1 && one_algorithm) {
    auto ci = [&](auto get, std::uint64_t stream) {
      std::vector<double> x;
      for (const auto& e : evals) x.push_back(get(e.s));
      const agents::Interval i = agents::iqm_bootstrap_ci(x, o.bootstrap, seed + stream);
      return json{{"iqm", jnum(i.estimate)}, {"ci_low", jnum(i.low)}, {"ci_high", jnum(i.high)}, {"runs", i.n}};
    };
    agg = {{"runs", evals.size()},
           {"success_rate", ci([](const agents::RunSummary& s) { return s.success_rate; }, 1)},
           {"mean_steps_to_goal", ci([](const agents::RunSummary& s) { return s.mean_steps_to_goal; }, 2)},
           {"mean_return", ci([](const agents::RunSummary& s) { return s.mean_return; }, 3)},
           {"mean_thrust_impulse_Ns", ci([](const agents::RunSummary& s) { return s.mean_thrust_impulse; }, 4)},
           {"mean_contacts", ci([](const agents::RunSummary& s) { return s.mean_contacts; }, 5)},
           {"mean_thrust_energy_J", ci([](const agents::RunSummary& s) { return s.mean_thrust_energy; }, 6)},
           {"bootstrap", {{"reps", o.bootstrap}, {"confidence", 0.95}, {"seed", seed},
                          {"method", "percentile bootstrap of the IQM, runs resampled with replacement "
                                     "(rliable's stratified bootstrap with one task)"}}}};
  }
  const json base = {{"scenario", scenario->file}, {"protocol", o.protocol}, {"seed", seed}};
  const std::string title = fmt::format("docksim eval: {} ({}), protocol {}, seed {}\n\n", scenario->name,
                                        scenario->file, protocol, seed);
  for (const auto& e : evals)
    if (!e.ref.run_dir.empty()) {
      json j = base;
      j["runs"] = json::array({summary_json(e)});
      write_outputs(e.ref.run_dir, stem, j, title + table({e}, nullptr));
    }
  const std::string md = title + table(evals, agg.is_null() ? nullptr : &agg);
  std::printf("%s", md.c_str());
  if (write_group) {
    json j = base;
    j["runs"] = json::array();
    for (const auto& e : evals) j["runs"].push_back(summary_json(e));
    if (!agg.is_null()) j["aggregate"] = agg;
    write_outputs(out, stem, j, md);
    std::printf("\nwrote %s/%s.json and %s.md\n", fs::absolute(out).lexically_normal().c_str(), stem.c_str(), stem.c_str());
  }
  return 0;
}

}  // namespace

Action add_eval(CLI::App& app) {
  auto o = std::make_shared<EvalOptions>();
  app.add_option("runs", o->inputs,
                 "Policy files, run directories, directories of seed_* run directories, or 'baseline' (with --scenario)")
      ->required();
  app.add_option("--scenario", o->scenario, "Scenario (default: the one recorded in the first policy)");
  app.add_option("--protocol", o->protocol, "paper (2 runs x 5 episodes) or full (--episodes)")->capture_default_str();
  auto* episodes = app.add_option("--episodes", o->episodes, "Episodes of the full protocol (refused with the paper protocol)")
                       ->capture_default_str();
  app.add_option("--seed", o->seed, "Seed of the episodes (default: the scenario's seed) and of the bootstrap");
  app.add_option("--bootstrap", o->bootstrap, "Bootstrap resamples for the confidence intervals")->capture_default_str();
  app.add_option("--out", o->out, "Directory for the aggregate eval.json / eval.md");
  app.add_option("--policy", o->which,
                 "Of a run directory: last (policy.npz) or best (policy_best.npz, the best periodic evaluation; "
                 "outputs eval*_best.*)")->capture_default_str();
  app.add_flag("--force", o->force, "Replace the eval*.json / eval*.md an earlier evaluation left (else refused)");
  return [o, episodes] {
    o->episodes_given = episodes->count() > 0;
    return eval(*o);
  };
}

}  // namespace docksim::cli
