#include "docksim/agents/trainer.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>

#include <fmt/format.h>

#include "docksim/agents/algorithms.h"
#include "docksim/error.h"
#include "docksim/random.h"
#include "training_run.h"  // TrainingRun, kCheckpointFile

namespace docksim::agents {

namespace fs = std::filesystem;

ConfigFields run_fields(RunConfig& c) {
  TrainerConfig& t = c.train;
  ConfigFields f = {
      {"train.steps", &t.steps, "environment steps in total (paper: 1e5)", between(1, 1e10)},
      {"train.seed", &t.seed, "the run's seed", between(0, 9.0e15)},
      {"train.eval_every", &t.eval_every, "steps between deterministic evaluations (0: end only)", at_least(0)},
      {"train.eval_episodes", &t.eval_episodes, "episodes per evaluation (paper: 10)", between(1, 1e6)},
      {"train.checkpoint_every", &t.checkpoint_every, "steps between checkpoints (0: end only)", at_least(0)},
      {"train.recent_episodes", &t.recent_episodes, "episodes in the progress line's averages", between(1, 1e6)},
      {"train.curriculum_steps", &t.curriculum_steps, "start-distance curriculum: training starts reach the scenario's distance at this step (0: off)", at_least(0)},
      {"train.curriculum_start", &t.curriculum_start, "start-distance curriculum: the first training starts' fraction of the scenario's distance to the goal", between(0, 1, true)},
      {"train.threads", &t.threads, "worker threads (environments in parallel, twin critics side by side); results do not depend on it", between(1, 256)},
  };
  for (const Algorithm& a : algorithms())
    for (auto& x : a.fields(c.algorithm_configs.at(a.name))) f.push_back(x);
  return f;
}

void check_run_config(const RunConfig& cfg) {
  RunConfig c = cfg;
  const auto fail = [](const std::string& key, const std::string& problem) {
    throw std::invalid_argument(fmt::format("{}: {}", key, problem));
  };
  for (const ConfigField& f : run_fields(c))  // values set in code (Python, tests) as well as parsed ones
    if (const std::string problem = value_problem(f); !problem.empty()) fail(f.key, problem);
  // Each algorithm's own limits across its keys (those of the one that trains: all of them).
  for (const Algorithm& a : algorithms())
    if (const std::string problem = a.problem(c.algorithm_configs.at(a.name), a.name == c.algo); !problem.empty())
      throw std::invalid_argument(problem);
}

nlohmann::json run_config_json(RunConfig c) {
  nlohmann::json j = config_to_json(run_fields(c));
  j["algo"] = c.algo;
  return j;
}

nlohmann::json with_later_keys(nlohmann::json recorded) {
  static const std::vector<std::pair<const char*, nlohmann::json>> later = {
      {"td3.n_step", 1}, {"sac.n_step", 1}, {"train.curriculum_steps", 0}, {"train.curriculum_start", 0.5}};
  for (const auto& [key, value] : later)
    if (recorded.is_object() && !recorded.contains(key)) recorded[key] = value;
  return recorded;
}

namespace {

RunConfig config_from(const nlohmann::json& recorded, const std::string& where) {
  RunConfig c;
  if (!recorded.contains("algo")) throw LoadError({where, 0, 0}, "config.algo", "missing");
  const nlohmann::json j = with_later_keys(recorded);
  c.algo = j.at("algo").get<std::string>();
  config_from_json(run_fields(c), j, where);
  return c;
}

}  // namespace

RunConfig read_run_config(const std::string& run_dir) {
  const std::string path = (fs::path(run_dir) / kCheckpointFile).string();
  if (!fs::is_regular_file(path)) throw LoadError({path, 0, 0}, "", "no checkpoint to resume from");
  const Archive ar = Archive::load(path);
  return config_from(ar.meta.at("config"), path);
}

std::unique_ptr<Agent> make_agent(const RunConfig& c, nn::Index D, nn::Index A, int rank) {
  std::uint64_t seed = derive_seed(static_cast<std::uint64_t>(c.train.seed), SeedStream::kAgent);
  if (rank > 0) seed = derive_seed(seed, static_cast<std::uint64_t>(rank));
  return algorithm(c.algo).make_agent(c.algorithm_configs.at(c.algo), D, A, seed);
}

std::string data_parallel_algorithms() {
  std::string s;
  for (const Algorithm& a : algorithms())
    if (a.split_for_ranks) {
      std::string upper = a.name;
      for (char& ch : upper) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
      s += (s.empty() ? "" : ", ") + upper;
    }
  return s;
}

void split_for_ranks(RunConfig& c, int ranks) {
  const Algorithm& a = algorithm(c.algo);
  if (!a.split_for_ranks)
    throw std::invalid_argument(fmt::format("data-parallel training over {} MPI ranks is implemented for {} only "
                                            "(got {}): train {} in one process, or run its seeds as a sweep",
                                            ranks, data_parallel_algorithms(), c.algo, c.algo));
  if (const std::string problem = a.split_for_ranks(c.algorithm_configs.at(c.algo), ranks); !problem.empty())
    throw std::invalid_argument(problem);
}

EvalResult evaluate(Env& env, PolicyNet& policy, int episodes, std::uint64_t seed) {
  EvalResult e;
  e.episodes = episodes;
  std::vector<double> returns;
  double steps_to_goal = 0, length = 0;
  for (int k = 0; k < episodes; ++k) {
    StepResult r = env.reset(k == 0 ? std::optional<std::uint64_t>(seed) : std::nullopt);
    double ret = 0;
    while (true) {
      r = env.step(policy.act(r.obs));
      ret += r.reward;
      if (r.terminated || r.truncated) break;
    }
    returns.push_back(ret);
    length += r.info.steps;
    if (r.info.success) {
      ++e.docked;
      steps_to_goal += r.info.steps;
    }
  }
  const double n = std::max(1, episodes);
  for (double r : returns) e.mean_return += r / n;
  for (double r : returns) e.std_return += (r - e.mean_return) * (r - e.mean_return);
  e.std_return = returns.size() > 1 ? std::sqrt(e.std_return / (n - 1)) : 0.0;  // as summarize()
  e.success_rate = e.docked / n;
  e.mean_steps_to_goal = e.docked ? steps_to_goal / e.docked : std::numeric_limits<double>::quiet_NaN();
  e.mean_length = length / n;
  return e;
}

TrainResult train(const RunConfig& cfg, const TrainOptions& o) { return TrainingRun(cfg, o).run(); }

}  // namespace docksim::agents
