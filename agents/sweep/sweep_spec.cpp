#include "docksim/agents/sweep/sweep_spec.h"

#include <algorithm>
#include <filesystem>
#include <regex>
#include <set>

#include <fmt/format.h>

#include "docksim/agents/algorithms.h"
#include "docksim/error.h"
#include "docksim/scenario.h"
#include "docksim/yaml_node.h"
#include "docksim/agents/trainer.h"

namespace docksim::sweep {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string>& kAlgorithms = agents::algorithm_names();

std::string where_of(const YamlNode& n) {
  const SourceLocation w = n.where();
  return fmt::format("{}:{}:{}", w.file, w.line, w.col);
}

// A name that becomes a directory: letters, digits, '_', '-', '.' (not starting with '.').
void check_name(const YamlNode& n, const std::string& value, const std::string& what) {
  static const std::regex ok("[A-Za-z0-9_][A-Za-z0-9_.-]*");
  if (!std::regex_match(value, ok))
    n.fail(fmt::format("{} '{}' is not a plain name (expected letters, digits, '_', '-' or '.'; it names a "
                       "directory)", what, value));
}

std::vector<std::string> strings(const YamlNode& n) {
  if (!n.is_sequence()) n.fail(fmt::format("expected a list (got {})", n.describe_value()));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(n.at(i).as_string());
  return out;
}

// key=value overrides: the syntax here, the keys and values by check_cells (at these places).
std::vector<std::string> assignments(const YamlNode& n, std::vector<std::string>* places) {
  std::vector<std::string> out = strings(n);
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (out[i].find('=') == std::string::npos || out[i].front() == '=')
      n.at(i).fail(fmt::format("expected key=value, e.g. train.threads=1 (got '{}')", out[i]));
    places->push_back(where_of(n.at(i)));
  }
  return out;
}

std::string resolve_scenario(const std::string& text, const fs::path& base, const std::string& shipped) {
  const bool bare = text.find('/') == std::string::npos && !text.ends_with(".yaml") && !text.ends_with(".yml");
  const fs::path p = bare ? fs::path(shipped) / (text + ".yaml") : base / text;
  return p.lexically_normal().string();
}

}  // namespace

std::string EvalSpec::json_name() const {
  return std::string(protocol == "paper" ? "eval" : "eval_full") + (policy == "best" ? "_best" : "") + ".json";
}

nlohmann::json Cell::spec_json(const EvalSpec& e) const {
  nlohmann::json j = {{"cell", name()},    {"scenario", scenario}, {"algo", algo},   {"config", config},
                      {"seed", seed},      {"steps", steps},       {"sets", sets},
                      {"eval", {{"protocol", e.protocol}, {"episodes", e.expected_episodes()}, {"policy", e.policy}}}};
  if (e.seed) j["eval"]["seed"] = *e.seed;
  return j;
}

SweepSpec load_sweep(const std::string& path, const std::string& shipped) {
  const YamlNode root = YamlNode::load_file(path);
  root.check_keys({"name", "out", "scenarios", "algorithms", "configs", "seeds", "train", "eval", "aggregate"});
  const fs::path base = fs::path(path).parent_path();
  SweepSpec s;
  s.file = path;

  // ---- name, out ---------------------------------------------------------------------------
  s.name = fs::path(path).stem().string();
  if (auto n = root.find("name")) {
    s.name = n->as_string();
    check_name(*n, s.name, "name");
  }
  s.out = root.get_string("out", "runs/sweeps/" + s.name);
  if (s.out.empty()) root["out"].fail("expected a directory (got '')");

  // ---- the grid ----------------------------------------------------------------------------
  const YamlNode scen = root["scenarios"];
  const auto scen_text = strings(scen);
  if (scen_text.empty()) scen.fail("expected at least one scenario");
  std::set<std::string> names;
  for (std::size_t i = 0; i < scen_text.size(); ++i) {
    ScenarioRef r{"", resolve_scenario(scen_text[i], base, shipped)};
    r.name = fs::path(r.file).stem().string();
    std::error_code ec;  // (a name the file system refuses, e.g. too long, is "no such file" too)
    if (!fs::is_regular_file(r.file, ec))
      scen.at(i).fail(fmt::format("no such scenario file (got '{}', looked for {})", scen_text[i], r.file));
    if (!names.insert(r.name).second)
      scen.at(i).fail(fmt::format("a second scenario named '{}' (scenarios are named by their file's stem)", r.name));
    check_name(scen.at(i), r.name, "scenario");
    s.scenarios.push_back(r);
  }
  const YamlNode algos = root["algorithms"];
  s.algorithms = strings(algos);
  if (s.algorithms.empty()) algos.fail("expected at least one algorithm");
  for (std::size_t i = 0; i < s.algorithms.size(); ++i) {
    const std::string& a = s.algorithms[i];
    if (std::find(kAlgorithms.begin(), kAlgorithms.end(), a) == kAlgorithms.end()) {
      const std::string hint = closest_match(a, kAlgorithms);
      algos.at(i).fail(fmt::format("unknown algorithm (got '{}'{}, expected td3, sac or ppo)", a,
                                   hint.empty() ? "" : ", did you mean '" + hint + "'?"));
    }
    if (std::count(s.algorithms.begin(), s.algorithms.begin() + static_cast<std::ptrdiff_t>(i), a))
      algos.at(i).fail(fmt::format("'{}' is listed twice", a));
  }
  if (auto c = root.find("configs")) {
    c->expect_map();
    const YAML::Node& raw = c->yaml();  // for the keys' order and names
    for (auto it = raw.begin(); it != raw.end(); ++it) {
      const std::string cname = it->first.as<std::string>();
      const YamlNode set = (*c)[cname];
      check_name(set, cname, "config set");
      ConfigSet cs{cname, "", {}, "", {}};
      if (!set.is_map() && !(set.is_scalar() && set.as_string().empty()))
        set.fail(fmt::format("expected a map with file and set (got {})", set.describe_value()));
      if (set.is_map()) {
        set.check_keys({"file", "set"});
        if (auto f = set.find("file")) {
          cs.file = (base / f->as_string()).lexically_normal().string();
          cs.file_where = where_of(*f);
          for (const auto& algo : s.algorithms) {
            std::string resolved = cs.file;
            if (auto at = resolved.find("{algo}"); at != std::string::npos) resolved.replace(at, 6, algo);
            std::error_code ec;
            if (!fs::is_regular_file(resolved, ec))
              f->fail(fmt::format("no such config file (got '{}', looked for {}{})", f->as_string(), resolved,
                                  cs.file == resolved ? "" : " for " + algo));
          }
        }
        if (auto st = set.find("set")) cs.sets = assignments(*st, &cs.set_where);
      }
      s.configs.push_back(cs);
    }
    if (s.configs.empty()) c->fail("expected at least one config set (or leave configs out for 'default')");
  } else {
    s.configs.push_back({"default", "", {}, "", {}});
  }
  const YamlNode seeds = root["seeds"];
  if (seeds.is_scalar()) {
    const int n = seeds.as_int();
    if (n < 1) seeds.fail(fmt::format("out of range (got {}, expected a number of seeds >= 1 or a list)", n));
    for (int k = 0; k < n; ++k) s.seeds.push_back(k);
  } else {
    if (!seeds.is_sequence() || seeds.size() == 0)
      seeds.fail(fmt::format("expected a number of seeds or a list of seeds (got {})", seeds.describe_value()));
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      const int k = seeds.at(i).as_int();
      if (k < 0) seeds.at(i).fail(fmt::format("out of range (got {}, expected a seed >= 0)", k));
      if (std::count(s.seeds.begin(), s.seeds.end(), k)) seeds.at(i).fail(fmt::format("seed {} is listed twice", k));
      s.seeds.push_back(k);
    }
  }

  // ---- train, eval, aggregate --------------------------------------------------------------
  if (auto t = root.find("train")) {
    t->check_keys({"steps", "set"});
    if (auto st = t->find("steps")) {
      const double v = st->as_double(1, 1e12);
      if (v != static_cast<double>(static_cast<std::int64_t>(v))) st->fail(fmt::format("expected an integer (got {})", st->describe_value()));
      s.steps = static_cast<std::int64_t>(v);
    }
    if (auto st = t->find("set")) s.train_sets = assignments(*st, &s.train_set_where);
  }
  if (auto e = root.find("eval")) {
    e->check_keys({"protocol", "episodes", "policy", "seed"});
    if (auto p = e->find("protocol")) {
      s.eval.protocol = p->as_string();
      if (s.eval.protocol != "paper" && s.eval.protocol != "full")
        p->fail(fmt::format("unknown protocol (got '{}', expected paper or full)", s.eval.protocol));
    }
    if (auto p = e->find("episodes")) {
      s.eval.episodes = p->as_int();
      if (s.eval.episodes < 1) p->fail(fmt::format("out of range (got {}, expected >= 1)", s.eval.episodes));
      if (s.eval.protocol == "paper") p->fail("the paper protocol has 2 runs x 5 episodes: leave episodes out");
    }
    if (auto p = e->find("policy")) {
      s.eval.policy = p->as_string();
      if (s.eval.policy != "last" && s.eval.policy != "best")
        p->fail(fmt::format("unknown policy (got '{}', expected last or best)", s.eval.policy));
    }
    if (auto p = e->find("seed")) {
      const int v = p->as_int();
      if (v < 0) p->fail(fmt::format("out of range (got {}, expected >= 0)", v));
      s.eval.seed = v;
    }
  }
  if (auto a = root.find("aggregate")) {
    a->check_keys({"bootstrap", "seed"});
    if (auto p = a->find("bootstrap")) {
      s.aggregate.bootstrap = p->as_int();
      if (s.aggregate.bootstrap < 100)
        p->fail(fmt::format("out of range (got {}, expected >= 100 resamples)", s.aggregate.bootstrap));
    }
    if (auto p = a->find("seed")) {
      const int v = p->as_int();
      if (v < 0) p->fail(fmt::format("out of range (got {}, expected >= 0)", v));
      s.aggregate.seed = v;
    }
  }
  return s;
}

std::vector<Cell> expand(const SweepSpec& s) {
  std::vector<Cell> cells;
  for (std::int64_t seed : s.seeds)
    for (const auto& sc : s.scenarios)
      for (const auto& algo : s.algorithms)
        for (const auto& cs : s.configs) {
          Cell c;
          c.index = static_cast<int>(cells.size());
          c.scenario = sc.name;
          c.scenario_file = sc.file;
          c.algo = algo;
          c.config = cs.name;
          c.config_file = cs.file;
          if (auto at = c.config_file.find("{algo}"); at != std::string::npos) c.config_file.replace(at, 6, algo);
          c.sets = s.train_sets;
          c.sets.insert(c.sets.end(), cs.sets.begin(), cs.sets.end());
          c.seed = seed;
          c.steps = s.steps;
          cells.push_back(c);
        }
  return cells;
}

void check_cells(const SweepSpec& s) {
  for (const auto& sc : s.scenarios) (void)load_scenario(sc.file);  // its own file:line:col on error
  for (const auto& algo : s.algorithms)
    for (const auto& cs : s.configs) {
      agents::RunConfig cfg;
      const agents::ConfigFields fields = agents::run_fields(cfg);
      std::string file = cs.file;
      if (auto at = file.find("{algo}"); at != std::string::npos) file.replace(at, 6, algo);
      if (!file.empty()) {
        agents::apply_yaml_file(fields, file, {"algo"});
        const std::string file_algo = agents::yaml_top_level(file, "algo");
        if (!file_algo.empty() && file_algo != algo)
          throw LoadError({cs.file_where, 0, 0}, "configs." + cs.name + ".file",
                          fmt::format("{} is a config for {} (its algo: {}), but the sweep trains {} with it "
                                      "(write {{algo}} in the file name for one file per algorithm)",
                                      file, file_algo, file_algo, algo));
      }
      auto apply = [&](const std::vector<std::string>& sets, const std::vector<std::string>& where) {
        for (std::size_t i = 0; i < sets.size(); ++i) {
          const auto eq = sets[i].find('=');
          std::string key = sets[i].substr(0, eq);
          key.erase(key.find_last_not_of(" \t") + 1);
          agents::set_config(fields, key, sets[i].substr(eq + 1), where[i]);
        }
      };
      apply(s.train_sets, s.train_set_where);
      apply(cs.sets, cs.set_where);
      cfg.algo = algo;
      cfg.train.steps = s.steps;
      if (cfg.train.steps < 1) throw std::invalid_argument("train.steps must be >= 1");
      try {  // the limits across keys (a batch larger than the buffer, ...) as `docksim train` checks them
        agents::check_run_config(cfg);
      } catch (const std::invalid_argument& e) {
        const std::string where = !cs.set_where.empty() ? cs.set_where.back() : !cs.file_where.empty() ? cs.file_where : s.file;
        throw LoadError({where, 0, 0}, "configs." + cs.name,
                        fmt::format("{} with this config set: {}", algo, e.what()));
      }
    }
}

std::vector<std::string> train_args(const Cell& c, const std::string& run_dir, bool resume) {
  std::vector<std::string> a = {"train", c.scenario_file, "--algo", c.algo, "--seed", std::to_string(c.seed),
                                "--steps", std::to_string(c.steps)};
  if (!c.config_file.empty()) a.insert(a.end(), {"--config", c.config_file});
  for (const auto& s : c.sets) a.insert(a.end(), {"--set", s});
  a.insert(a.end(), {"--out", run_dir});
  // Not resumed: start afresh, replacing what a training killed before its first checkpoint left
  // (train keeps the cell's own files, cmd_train.cpp).
  a.push_back(resume ? "--resume" : "--force");
  return a;
}

std::vector<std::string> eval_args(const EvalSpec& e, const std::string& run_dir) {
  std::vector<std::string> a = {"eval", run_dir, "--protocol", e.protocol};
  if (e.protocol == "full") a.insert(a.end(), {"--episodes", std::to_string(e.episodes)});
  if (e.policy == "best") a.insert(a.end(), {"--policy", "best"});
  if (e.seed) a.insert(a.end(), {"--seed", std::to_string(*e.seed)});
  a.push_back("--force");  // a cell is evaluated again only when its eval file is missing or incomplete
  return a;
}

}  // namespace docksim::sweep
