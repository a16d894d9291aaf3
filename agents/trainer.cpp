#include "docksim/agents/trainer.h"

#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <deque>
#include <filesystem>
#include <cctype>
#include <fstream>
#include <limits>

#include <fmt/format.h>

#include "docksim/agents/algorithms.h"
#include "docksim/agents/ppo.h"  // data parallel: the exchange at each rollout's end
#include "docksim/csv_io.h"
#include "docksim/error.h"
#include "docksim/random.h"
#include "docksim/thread_pool.h"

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

namespace {

const char* kCheckpoint = "checkpoint.npz";

RunConfig config_from(const nlohmann::json& j, const std::string& where) {
  RunConfig c;
  if (!j.contains("algo")) throw LoadError({where, 0, 0}, "config.algo", "missing");
  c.algo = j.at("algo").get<std::string>();
  config_from_json(run_fields(c), j, where);
  return c;
}

std::uint64_t episode_seed(std::uint64_t seed, int env, std::int64_t episode) {
  const auto stream = static_cast<std::uint64_t>(SeedStream::kTrainingEnvs) + static_cast<std::uint64_t>(env);
  return derive_seed(derive_seed(seed, stream), static_cast<std::uint64_t>(episode));
}

// A training environment's current episode: enough to rebuild it by replay.
struct EnvSlot {
  std::unique_ptr<TrainEnv> env;
  std::int64_t episode = 0;          // index of the current episode of this env
  std::vector<double> actions;       // every action of the current episode, flattened
  double ret = 0;
  std::int64_t length = 0;
};

std::string csv_number(double v) { return std::isfinite(v) ? format_double(v) : "nan"; }

}  // namespace

RunConfig read_run_config(const std::string& run_dir) {
  const std::string path = (fs::path(run_dir) / kCheckpoint).string();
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

EvalResult evaluate(TrainEnv& env, PolicyNet& policy, int episodes, std::uint64_t seed) {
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

TrainResult train(const RunConfig& cfg, const TrainOptions& o) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const TrainerConfig& tc = cfg.train;
  const auto seed = static_cast<std::uint64_t>(tc.seed);
  check_run_config(cfg);
  // ---- data parallel: K ranks, this one is `rank`; rank 0 alone writes (see trainer.h) ------
  DataParallel* dp = o.parallel && o.parallel->size() > 1 ? o.parallel : nullptr;
  const int K = dp ? dp->size() : 1, rank = dp ? dp->rank() : 0;
  const bool writer = rank == 0;
  RunConfig local = cfg;  // what this rank's agent is built with
  if (dp) split_for_ranks(local, K);
  ThreadPool pool(static_cast<int>(tc.threads));

  // ---- environments and agent -------------------------------------------------------------
  auto eval_env = o.make_env();
  const Box obs_space = eval_env->observation_space(), act_space = eval_env->action_space();
  for (std::size_t i = 0; i < act_space.size(); ++i)
    if (act_space.low[i] != -1.0f || act_space.high[i] != 1.0f)
      throw std::invalid_argument(fmt::format("action '{}' must range over [-1, 1] (got [{}, {}])", act_space.names[i],
                                              act_space.low[i], act_space.high[i]));
  const auto D = static_cast<nn::Index>(obs_space.size()), A = static_cast<nn::Index>(act_space.size());
  std::unique_ptr<Agent> agent = make_agent(local, D, A, rank);
  agent->set_thread_pool(&pool);
  if (dp) agent->set_data_parallel(dp);
  const int N = agent->num_envs();
  const int env0 = rank * N;  // this rank's first environment among all ranks' K·N
  std::vector<EnvSlot> slots(static_cast<std::size_t>(N));
  for (auto& s : slots) s.env = o.make_env();

  // ---- state of the loop (all of it goes into checkpoints) --------------------------------
  std::int64_t step = 0, episodes = 0;
  double wall_before = 0;  // wall time of earlier processes of this run
  std::deque<std::pair<double, double>> recent;  // (return, success) of the last episodes
  EvalResult last_eval;
  last_eval.success_rate = -1;
  // The best periodic evaluation so far (success rate, then mean return): policy_best.npz.
  double best_success = -1, best_return = -std::numeric_limits<double>::infinity();
  std::int64_t best_step = -1;
  nn::Matrix obs(D, N), actions, final_obs(D, N), next_obs(D, N);

  fs::create_directories(o.run_dir);
  const std::string ckpt_path = (fs::path(o.run_dir) / kCheckpoint).string();
  const std::string train_log_path = (fs::path(o.run_dir) / "train_log.csv").string();
  const std::string eval_log_path = (fs::path(o.run_dir) / "eval_log.csv").string();
  const nlohmann::json config_json = run_config_json(cfg);

  std::ofstream train_log, eval_log;
  if (o.resume) {
    // ---- resume: checkpoint, logs cut back, episodes replayed -----------------------------
    const Archive main_ar = Archive::load(ckpt_path);
    const int recorded_ranks = main_ar.meta.value("mpi_ranks", 1);
    if (recorded_ranks != K)
      throw LoadError({ckpt_path, 0, 0}, "mpi_ranks",
                      fmt::format("the run was trained on {} MPI rank{} and resumes only on as many (got {}{})",
                                  recorded_ranks, recorded_ranks == 1 ? "" : "s", K,
                                  recorded_ranks == 1 ? ": resume it without mpirun" : fmt::format(
                                      ": resume it with mpirun -n {}", recorded_ranks)));
    // Rank r > 0 continues from its own state, which rank 0 stored inside its checkpoint.
    const Archive ar = rank == 0 ? main_ar
                                 : Archive::from_bytes(main_ar.get(fmt::format("mpi.rank.{}", rank)).bytes,
                                                       fmt::format("{} (rank {})", ckpt_path, rank));
    nlohmann::json recorded = ar.meta.at("config"), now = config_json;
    for (const char* free_key : {"train.steps", "train.threads"}) {  // neither changes the run's numbers
      recorded.erase(free_key);
      now.erase(free_key);
    }
    if (recorded != now)
      for (auto& [k, v] : now.items())
        if (!recorded.contains(k) || recorded[k] != v)
          throw LoadError({ckpt_path, 0, 0}, k, fmt::format("differs from the checkpoint's configuration (got {}, expected {})",
                                                            v.dump(), recorded.contains(k) ? recorded[k].dump() : "none"));
    const std::string recorded_sha = ar.meta.value("scenario_sha256", "");
    if (!recorded_sha.empty() && recorded_sha != o.scenario_sha256)
      throw LoadError({ckpt_path, 0, 0}, "scenario",
                      fmt::format("the run was trained on another scenario file content (sha256 {}, now {} for {})",
                                  recorded_sha.substr(0, 12), o.scenario_sha256.substr(0, 12), o.scenario_file));
    const auto& m = ar.meta.at("trainer");
    step = m.at("step").get<std::int64_t>();
    episodes = m.at("episodes").get<std::int64_t>();
    wall_before = m.at("wall_time_s").get<double>();
    for (const auto& r : m.at("recent")) recent.emplace_back(r[0].get<double>(), r[1].get<double>());
    last_eval.success_rate = m.at("eval_success").get<double>();
    best_success = m.at("best_success").get<double>();
    best_return = m.at("best_return").is_null() ? -std::numeric_limits<double>::infinity()
                                                : m.at("best_return").get<double>();
    best_step = m.at("best_step").get<std::int64_t>();
    for (const auto& [path, key] : {std::pair{train_log_path, "train_log_bytes"}, {eval_log_path, "eval_log_bytes"}}) {
      if (!writer) break;
      const auto bytes = main_ar.meta.at("trainer").at(key).get<std::uintmax_t>();
      if (!fs::is_regular_file(path) || fs::file_size(path) < bytes)
        throw LoadError({path, 0, 0}, "", fmt::format("log shorter than at the checkpoint (expected {} bytes)", bytes));
      fs::resize_file(path, bytes);
    }
    const nn::Matrix saved_obs = ar.get_matrix("trainer.obs");
    for (int i = 0; i < N; ++i) {
      EnvSlot& s = slots[static_cast<std::size_t>(i)];
      const auto& e = m.at("envs").at(static_cast<std::size_t>(i));
      s.episode = e.at("episode").get<std::int64_t>();
      s.ret = e.at("return").get<double>();
      s.length = e.at("length").get<std::int64_t>();
      s.actions = ar.get_f64(fmt::format("trainer.env.{}.actions", i), static_cast<std::size_t>(s.length * A));
      StepResult r = s.env->reset(episode_seed(seed, env0 + i, s.episode));
      for (std::int64_t t = 0; t < s.length; ++t)
        r = s.env->step(std::span<const double>(s.actions).subspan(static_cast<std::size_t>(t * A), static_cast<std::size_t>(A)));
      for (nn::Index d = 0; d < D; ++d)
        if (std::memcmp(&r.obs[static_cast<std::size_t>(d)], &saved_obs(d, i), sizeof(float)) != 0)
          throw std::runtime_error(fmt::format("resume: replaying episode {} of environment {} gave another observation "
                                               "({} is {} instead of {}): the environment is not deterministic",
                                               s.episode, i, obs_space.names[static_cast<std::size_t>(d)],
                                               r.obs[static_cast<std::size_t>(d)], saved_obs(d, i)));
      obs.col(i) = saved_obs.col(i);
    }
    agent->load(ar);
    if (writer) {
      train_log.open(train_log_path, std::ios::app);
      eval_log.open(eval_log_path, std::ios::app);
    }
  } else if (writer) {
    // ---- fresh start ------------------------------------------------------------------------
    {
      nlohmann::json j = {{"config", config_json}, {"scenario", {{"file", o.scenario_file}, {"sha256", o.scenario_sha256}}}};
      if (dp) j["mpi_ranks"] = K;
      AtomicFile f((fs::path(o.run_dir) / "config.json").string());
      f.out() << j.dump(1) << "\n";
      f.commit();
    }
    train_log.open(train_log_path, std::ios::trunc);
    train_log << "step,episode,return,length,success,steps_per_s,wall_time_s";
    for (const auto& n : agent->loss_names()) train_log << "," << n;
    train_log << "\n";
    eval_log.open(eval_log_path, std::ios::trunc);
    eval_log << "step,episodes,success_rate,mean_return,std_return,mean_steps_to_goal,mean_length\n";
  }
  if (!o.resume) {
    for (int i = 0; i < N; ++i) {
      const StepResult r = slots[static_cast<std::size_t>(i)].env->reset(episode_seed(seed, env0 + i, 0));
      obs.col(i) = nn::ConstVecMap<float>(r.obs.data(), D);
    }
    agent->normalizer().update(obs);
    if (dp) agent->sync_statistics();  // every rank's first observations
  }
  if (writer && (!train_log || !eval_log)) throw std::runtime_error("cannot write the logs in " + o.run_dir);

  // ---- the pieces of the loop ---------------------------------------------------------------
  const std::int64_t step0 = step;
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  auto sps = [&] { return static_cast<double>(step - step0) / std::max(1e-9, elapsed()); };
  auto export_policy = [&] {
    PolicyFile p = agent->export_policy();
    p.observation_space = obs_space;
    p.action_space = act_space;
    p.scenario_file = o.scenario_file;
    p.scenario_sha256 = o.scenario_sha256;
    nlohmann::json numbers = config_json;  // what decides the network: not the thread count
    numbers.erase("train.threads");
    p.training = {{"seed", tc.seed}, {"steps", step}, {"config", numbers}};
    if (dp) p.training["mpi_ranks"] = K;
    return p;
  };
  // periodic: an evaluation on the train.eval_every schedule, the only ones that select
  // policy_best.npz (the off-schedule final one is dropped by a resume, so it must not).
  auto run_eval = [&](bool periodic) {
    const PolicyFile pf = export_policy();
    PolicyNet policy(pf);
    last_eval = evaluate(*eval_env, policy, static_cast<int>(tc.eval_episodes), derive_seed(seed, SeedStream::kEvaluation));
    last_eval.step = step;
    const EvalResult& e = last_eval;
    if (periodic && (e.success_rate > best_success || (e.success_rate == best_success && e.mean_return > best_return))) {
      best_success = e.success_rate;
      best_return = e.mean_return;
      best_step = step;
      PolicyFile best = pf;
      best.training["selected"] = {{"rule", "best periodic evaluation: success rate, then mean return"},
                                   {"eval_success_rate", e.success_rate}, {"eval_mean_return", e.mean_return},
                                   {"eval_episodes", e.episodes}, {"step", step}};
      save_policy((fs::path(o.run_dir) / "policy_best.npz").string(), best);
    }
    eval_log << step << "," << e.episodes << "," << csv_number(e.success_rate) << "," << csv_number(e.mean_return) << ","
             << csv_number(e.std_return) << "," << csv_number(e.mean_steps_to_goal) << "," << csv_number(e.mean_length)
             << "\n";
  };
  auto checkpoint = [&] {
    if (writer) {
      train_log.flush();
      eval_log.flush();
    }
    Archive ar;
    agent->save(ar);
    nlohmann::json envs = nlohmann::json::array(), rec = nlohmann::json::array();
    for (int i = 0; i < N; ++i) {
      const EnvSlot& s = slots[static_cast<std::size_t>(i)];
      envs.push_back({{"episode", s.episode}, {"return", s.ret}, {"length", s.length}});
      ar.put_f64(fmt::format("trainer.env.{}.actions", i), s.actions);
    }
    for (const auto& [r, s] : recent) rec.push_back({r, s});
    ar.put_matrix("trainer.obs", obs);
    ar.meta["config"] = config_json;
    ar.meta["scenario_sha256"] = o.scenario_sha256;
    ar.meta["trainer"] = {{"step", step}, {"episodes", episodes}, {"wall_time_s", wall_before + elapsed()},
                          {"envs", envs}, {"recent", rec}, {"eval_success", last_eval.success_rate},
                          {"best_success", best_success},
                          {"best_return", std::isfinite(best_return) ? nlohmann::json(best_return) : nlohmann::json(nullptr)},
                          {"best_step", best_step},
                          {"train_log_bytes", writer ? fs::file_size(train_log_path) : 0},  // flushed above
                          {"eval_log_bytes", writer ? fs::file_size(eval_log_path) : 0}};
    if (dp) {  // every rank's own state into rank 0's file (trainer.h)
      const auto parts = dp->gather_bytes(writer ? std::vector<std::uint8_t>{} : ar.to_bytes());
      if (!writer) return;
      ar.meta["mpi_ranks"] = K;
      for (int r = 1; r < K; ++r) ar.put(NpyArray::u8(fmt::format("mpi.rank.{}", r), parts[static_cast<std::size_t>(r)]));
    }
    save_policy((fs::path(o.run_dir) / "policy.npz").string(), export_policy());
    ar.save(ckpt_path);
  };
  auto report = [&] {
    if (!o.on_progress || !writer) return;
    TrainProgress p{step, tc.steps, episodes, wall_before + elapsed(), sps(), 0, 0, last_eval.success_rate,
                    algorithm(cfg.algo).learning_starts(cfg.algorithm_configs.at(cfg.algo))};
    for (const auto& [r, s] : recent) {
      p.recent_return += r / static_cast<double>(recent.size());
      p.recent_success += s / static_cast<double>(recent.size());
    }
    o.on_progress(p);
  };
  auto crossed = [&](std::int64_t every, std::int64_t before) { return every > 0 && step / every != before / every; };

  // ---- the loop: act, step every env (episodes end and restart here), learn ---------------
  std::vector<double> rewards(static_cast<std::size_t>(N));
  std::vector<std::uint8_t> terminated(static_cast<std::size_t>(N)), truncated(static_cast<std::size_t>(N));
  double last_report = elapsed();
  report();
  bool evaluated_now = false, checkpointed_now = false, stopped = false;
  std::vector<StepResult> results(static_cast<std::size_t>(N));
  std::vector<std::array<double, 3>> ended;  // (return, length, success) of the episodes that just ended
  auto log_episode = [&](std::int64_t at, double ret, double length, double success) {
    ++episodes;
    const std::vector<double> losses = agent->take_losses();
    if (writer) {
      train_log << at << "," << episodes << "," << csv_number(ret) << "," << static_cast<std::int64_t>(length) << ","
                << static_cast<int>(success) << "," << csv_number(sps()) << "," << csv_number(wall_before + elapsed());
      for (double v : losses) train_log << "," << csv_number(v);
      train_log << "\n";
    }
    recent.emplace_back(ret, success);
    while (static_cast<std::int64_t>(recent.size()) > tc.recent_episodes) recent.pop_front();
  };
  // Data parallel: this rank's finished episodes (step, return, length, success) and stop request
  // since the last exchange; exchange_episodes() gathers every rank's into `exchanged`, ordered by
  // step, then rank (and returns whether any rank asked to stop).
  std::vector<std::array<double, 4>> pending_episodes, exchanged;
  bool stop_pending = false;
  auto exchange_episodes = [&] {
    std::vector<std::uint64_t> counts(static_cast<std::size_t>(K));
    const std::uint64_t mine_n = pending_episodes.size() * 2 + (stop_pending ? 1 : 0);  // count, and the stop bit
    dp->allgather(std::span<const std::uint64_t>(&mine_n, 1), counts);
    std::size_t most = 0;
    bool any_stop = false;
    for (auto c : counts) {
      most = std::max<std::size_t>(most, c / 2);
      any_stop = any_stop || (c & 1);
    }
    std::vector<double> mine(4 * most, -1.0), all(4 * most * static_cast<std::size_t>(K));
    for (std::size_t e = 0; e < pending_episodes.size(); ++e)
      std::copy(pending_episodes[e].begin(), pending_episodes[e].end(), mine.begin() + static_cast<std::ptrdiff_t>(4 * e));
    if (most > 0) dp->allgather(mine, all);
    for (int k = 0; k < K; ++k)
      for (std::size_t e = 0; e < counts[static_cast<std::size_t>(k)] / 2; ++e) {
        const double* p = all.data() + 4 * (most * static_cast<std::size_t>(k) + e);
        exchanged.push_back({p[0], p[1], p[2], p[3]});
      }
    std::stable_sort(exchanged.begin(), exchanged.end(), [](const auto& a, const auto& b) { return a[0] < b[0]; });
    pending_episodes.clear();
    stop_pending = false;
    return any_stop;
  };
  while (step < tc.steps) {
    agent->act(obs, actions);
    const std::int64_t before = step;
    step += static_cast<std::int64_t>(N) * K;
    // ---- every environment steps, in parallel (environment i on worker i mod T) ------------
    pool.run(N, [&](int i) {
      EnvSlot& s = slots[static_cast<std::size_t>(i)];
      std::vector<double> a_i(static_cast<std::size_t>(A));
      for (nn::Index k = 0; k < A; ++k) a_i[static_cast<std::size_t>(k)] = static_cast<double>(actions(k, i));
      results[static_cast<std::size_t>(i)] = s.env->step(a_i);
      s.actions.insert(s.actions.end(), a_i.begin(), a_i.end());
    });
    // ---- then, in order, the bookkeeping; an episode that ended is restarted ---------------
    ended.clear();
    for (int i = 0; i < N; ++i) {
      EnvSlot& s = slots[static_cast<std::size_t>(i)];
      const StepResult& r = results[static_cast<std::size_t>(i)];
      s.ret += r.reward;
      ++s.length;
      rewards[static_cast<std::size_t>(i)] = r.reward;
      terminated[static_cast<std::size_t>(i)] = r.terminated;
      truncated[static_cast<std::size_t>(i)] = r.truncated;
      final_obs.col(i) = nn::ConstVecMap<float>(r.obs.data(), D);
      next_obs.col(i) = final_obs.col(i);
      if (!r.terminated && !r.truncated) continue;
      ended.push_back({s.ret, static_cast<double>(s.length), r.info.success ? 1.0 : 0.0});
      s.actions.clear();
      s.ret = 0;
      s.length = 0;
      const StepResult r0 = s.env->reset(episode_seed(seed, env0 + i, ++s.episode));
      next_obs.col(i) = nn::ConstVecMap<float>(r0.obs.data(), D);
    }
    bool stop = o.stop_requested && o.stop_requested();
    agent->normalizer().update(next_obs);
    if (dp) {
      // ---- data parallel: episodes (and a stop) wait for the next exchange: at each rollout's
      //      end, before a checkpoint and at the end (no communication on the other steps) ----
      for (const auto& e : ended) pending_episodes.push_back({static_cast<double>(step), e[0], e[1], e[2]});
      ended.clear();
      stop_pending = stop_pending || stop;
      stop = false;
      const std::int64_t iteration = step / (static_cast<std::int64_t>(N) * K);
      if (iteration % local.of<PpoConfig>().n_steps == 0 ||  // data parallel is PPO's (algorithms.cpp)
          crossed(tc.checkpoint_every, before) || step >= tc.steps)
        stop = exchange_episodes();
    }
    // ---- the finished episodes, in environment order, are logged --------------------------
    for (const auto& [ret, length, success] : ended) log_episode(step, ret, length, success);
    if (dp)
      for (const auto& [at, ret, length, success] : exchanged) log_episode(static_cast<std::int64_t>(at), ret, length, success);
    exchanged.clear();
    agent->observe({obs, actions, rewards, terminated, truncated, final_obs, next_obs});
    obs = next_obs;
    evaluated_now = crossed(tc.eval_every, before);
    if (evaluated_now && writer) run_eval(true);
    checkpointed_now = crossed(tc.checkpoint_every, before);
    if (checkpointed_now) checkpoint();
    if (elapsed() - last_report >= 0.5) {
      last_report = elapsed();
      report();
    }
    if (stop && step < tc.steps) {
      stopped = true;
      break;
    }
  }
  // ---- the end: a checkpoint and a final evaluation unless this step just had them. The
  //      off-schedule evaluation row comes after the checkpoint, so a resumed run drops it
  //      and its logs stay those of an uninterrupted run. -----------------------------------
  //      A stopped run ends with its checkpoint only: the resumed run evaluates where it would have.
  if (step > step0) {
    if (!checkpointed_now) checkpoint();
    if (!evaluated_now && !stopped && writer) run_eval(false);
    if (writer) eval_log.flush();
  }
  report();
  return {step, episodes, wall_before + elapsed(), sps(), last_eval, stopped};
}

}  // namespace docksim::agents
