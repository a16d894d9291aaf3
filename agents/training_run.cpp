// One training run in named stages (training_run.h). The numbers are those of the single
// function it was split from: the same operations in the same order.
#include "training_run.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

#include <fmt/format.h>

#include "docksim/agents/algorithms.h"
#include "docksim/agents/archive.h"
#include "docksim/agents/ppo.h"  // data parallel: the exchange at each rollout's end
#include "docksim/csv_io.h"
#include "docksim/error.h"
#include "docksim/random.h"

namespace docksim::agents {

namespace fs = std::filesystem;

namespace {
std::string csv_number(double v) { return std::isfinite(v) ? format_double(v) : "nan"; }
}  // namespace

std::uint64_t TrainingRun::episode_seed(int env, std::int64_t episode) const {
  const auto stream = static_cast<std::uint64_t>(SeedStream::kTrainingEnvs) + static_cast<std::uint64_t>(env);
  return derive_seed(derive_seed(seed_, stream), static_cast<std::uint64_t>(episode));
}

// ---- set up: checks, this rank's share, environments and agent -------------------------------
TrainingRun::TrainingRun(const RunConfig& cfg, const TrainOptions& o)
    : cfg_(cfg), o_(o), tc_(cfg.train), seed_(static_cast<std::uint64_t>(cfg.train.seed)),
      local_((check_run_config(cfg), cfg)), pool_(static_cast<int>(cfg.train.threads)),
      best_return_(-std::numeric_limits<double>::infinity()) {
  dp_ = o.parallel && o.parallel->size() > 1 ? o.parallel : nullptr;
  K_ = dp_ ? dp_->size() : 1;
  rank_ = dp_ ? dp_->rank() : 0;
  writer_ = rank_ == 0;
  if (dp_) split_for_ranks(local_, K_);
  eval_env_ = o.make_env();
  obs_space_ = eval_env_->observation_space();
  act_space_ = eval_env_->action_space();
  for (std::size_t i = 0; i < act_space_.size(); ++i)
    if (act_space_.low[i] != -1.0f || act_space_.high[i] != 1.0f)
      throw std::invalid_argument(fmt::format("action '{}' must range over [-1, 1] (got [{}, {}])", act_space_.names[i],
                                              act_space_.low[i], act_space_.high[i]));
  D_ = static_cast<nn::Index>(obs_space_.size());
  A_ = static_cast<nn::Index>(act_space_.size());
  agent_ = make_agent(local_, D_, A_, rank_);
  agent_->set_thread_pool(&pool_);
  if (dp_) agent_->set_data_parallel(dp_);
  N_ = agent_->num_envs();
  env0_ = rank_ * N_;
  envs_ = std::make_unique<VecEnv>(o.make_env, N_, pool_, AutoresetMode::kDisabled);
  slots_.resize(static_cast<std::size_t>(N_));
  if (tc_.curriculum_steps > 0 && !envs_->env(0).set_start_scale(tc_.curriculum_start))
    throw std::invalid_argument("train.curriculum_steps: this environment has no start distance to scale (only docksim's "
                                "docking environments have one)");
  last_eval_.success_rate = -1;
  obs_.resize(D_, N_);
  final_obs_.resize(D_, N_);
  next_obs_.resize(D_, N_);
  rewards_.resize(static_cast<std::size_t>(N_));
  terminated_.resize(static_cast<std::size_t>(N_));
  truncated_.resize(static_cast<std::size_t>(N_));
  flat_actions_.resize(static_cast<std::size_t>(N_ * A_));

  fs::create_directories(o.run_dir);
  ckpt_path_ = (fs::path(o.run_dir) / kCheckpointFile).string();
  train_log_path_ = (fs::path(o.run_dir) / "train_log.csv").string();
  eval_log_path_ = (fs::path(o.run_dir) / "eval_log.csv").string();
  config_json_ = run_config_json(cfg);
}

// ---- resume: checkpoint, logs cut back, episodes replayed ------------------------------------
void TrainingRun::resume() {
  const Archive main_ar = Archive::load(ckpt_path_);
  const int recorded_ranks = main_ar.meta.value("mpi_ranks", 1);
  if (recorded_ranks != K_)
    throw LoadError({ckpt_path_, 0, 0}, "mpi_ranks",
                    fmt::format("the run was trained on {} MPI rank{} and resumes only on as many (got {}{})",
                                recorded_ranks, recorded_ranks == 1 ? "" : "s", K_,
                                recorded_ranks == 1 ? ": resume it without mpirun" : fmt::format(
                                    ": resume it with mpirun -n {}", recorded_ranks)));
  // Rank r > 0 continues from its own state, which rank 0 stored inside its checkpoint.
  const Archive ar = rank_ == 0 ? main_ar
                                : Archive::from_bytes(main_ar.get(fmt::format("mpi.rank.{}", rank_)).bytes,
                                                      fmt::format("{} (rank {})", ckpt_path_, rank_));
  nlohmann::json recorded = with_later_keys(ar.meta.at("config")), now = config_json_;
  for (const char* free_key : {"train.steps", "train.threads"}) {  // neither changes the run's numbers
    recorded.erase(free_key);
    now.erase(free_key);
  }
  if (recorded != now)
    for (auto& [k, v] : now.items())
      if (!recorded.contains(k) || recorded[k] != v)
        throw LoadError({ckpt_path_, 0, 0}, k, fmt::format("differs from the checkpoint's configuration (got {}, expected {})",
                                                           v.dump(), recorded.contains(k) ? recorded[k].dump() : "none"));
  const std::string recorded_sha = ar.meta.value("scenario_sha256", "");
  if (!recorded_sha.empty() && recorded_sha != o_.scenario_sha256)
    throw LoadError({ckpt_path_, 0, 0}, "scenario",
                    fmt::format("the run was trained on another scenario file content (sha256 {}, now {} for {})",
                                recorded_sha.substr(0, 12), o_.scenario_sha256.substr(0, 12), o_.scenario_file));
  const auto& m = ar.meta.at("trainer");
  step_ = m.at("step").get<std::int64_t>();
  episodes_ = m.at("episodes").get<std::int64_t>();
  wall_before_ = m.at("wall_time_s").get<double>();
  for (const auto& r : m.at("recent")) recent_.emplace_back(r[0].get<double>(), r[1].get<double>());
  last_eval_.success_rate = m.at("eval_success").get<double>();
  best_success_ = m.at("best_success").get<double>();
  best_return_ = m.at("best_return").is_null() ? -std::numeric_limits<double>::infinity()
                                               : m.at("best_return").get<double>();
  best_step_ = m.at("best_step").get<std::int64_t>();
  for (const auto& [path, key] : {std::pair{train_log_path_, "train_log_bytes"}, {eval_log_path_, "eval_log_bytes"}}) {
    if (!writer_) break;
    const auto bytes = main_ar.meta.at("trainer").at(key).get<std::uintmax_t>();
    if (!fs::is_regular_file(path) || fs::file_size(path) < bytes)
      throw LoadError({path, 0, 0}, "", fmt::format("log shorter than at the checkpoint (expected {} bytes)", bytes));
    fs::resize_file(path, bytes);
  }
  const nn::Matrix saved_obs = ar.get_matrix("trainer.obs");
  for (int i = 0; i < N_; ++i) {
    EnvSlot& s = slots_[static_cast<std::size_t>(i)];
    const auto& e = m.at("envs").at(static_cast<std::size_t>(i));
    s.episode = e.at("episode").get<std::int64_t>();
    s.ret = e.at("return").get<double>();
    s.length = e.at("length").get<std::int64_t>();
    s.actions = ar.get_f64(fmt::format("trainer.env.{}.actions", i), static_cast<std::size_t>(s.length * A_));
    s.start_scale = e.value("start_scale", 1.0);  // (checkpoints before the curriculum: 1)
    Env& env = envs_->env(i);  // the episode replayed in environment i alone (vec_env.h)
    if (!env.set_start_scale(s.start_scale))
      throw std::runtime_error(fmt::format("resume: environment {} cannot scale its starts", i));
    StepResult r = env.reset(episode_seed(env0_ + i, s.episode));
    for (std::int64_t t = 0; t < s.length; ++t)
      r = env.step(std::span<const double>(s.actions).subspan(static_cast<std::size_t>(t * A_), static_cast<std::size_t>(A_)));
    for (nn::Index d = 0; d < D_; ++d)
      if (std::memcmp(&r.obs[static_cast<std::size_t>(d)], &saved_obs(d, i), sizeof(float)) != 0)
        throw std::runtime_error(fmt::format("resume: replaying episode {} of environment {} gave another observation "
                                             "({} is {} instead of {}): the environment is not deterministic",
                                             s.episode, i, obs_space_.names[static_cast<std::size_t>(d)],
                                             r.obs[static_cast<std::size_t>(d)], saved_obs(d, i)));
    obs_.col(i) = saved_obs.col(i);
  }
  agent_->load(ar);
  if (writer_) {
    train_log_.open(train_log_path_, std::ios::app);
    eval_log_.open(eval_log_path_, std::ios::app);
  }
}

// ---- fresh start: config.json, log headers, every environment's first observation ----------
void TrainingRun::start() {
  if (writer_) {
    {
      nlohmann::json j = {{"config", config_json_}, {"scenario", {{"file", o_.scenario_file}, {"sha256", o_.scenario_sha256}}}};
      if (dp_) j["mpi_ranks"] = K_;
      AtomicFile f((fs::path(o_.run_dir) / "config.json").string());
      f.out() << j.dump(1) << "\n";
      f.commit();
    }
    train_log_.open(train_log_path_, std::ios::trunc);
    train_log_ << "step,episode,return,length,success,steps_per_s,wall_time_s";
    for (const auto& n : agent_->loss_names()) train_log_ << "," << n;
    train_log_ << "\n";
    eval_log_.open(eval_log_path_, std::ios::trunc);
    eval_log_ << "step,episodes,success_rate,mean_return,std_return,mean_steps_to_goal,mean_length\n";
  }
  reset_which_.clear();
  reset_seeds_.clear();
  for (int i = 0; i < N_; ++i) {
    reset_which_.push_back(i);
    reset_seeds_.emplace_back(episode_seed(env0_ + i, 0));
  }
  const std::vector<VecStep>& first = reset_envs();
  for (int i = 0; i < N_; ++i) obs_.col(i) = nn::ConstVecMap<float>(first[static_cast<std::size_t>(i)].result.obs.data(), D_);
  agent_->normalizer().update(obs_);
  if (dp_) agent_->sync_statistics();  // every rank's first observations
}

PolicyFile TrainingRun::export_policy() {
  PolicyFile p = agent_->export_policy();
  p.observation_space = obs_space_;
  p.action_space = act_space_;
  p.scenario_file = o_.scenario_file;
  p.scenario_sha256 = o_.scenario_sha256;
  nlohmann::json numbers = config_json_;  // what decides the network: not the thread count
  numbers.erase("train.threads");
  p.training = {{"seed", tc_.seed}, {"steps", step_}, {"config", numbers}};
  if (dp_) p.training["mpi_ranks"] = K_;
  return p;
}

// ---- evaluate: periodic ones (on the train.eval_every schedule) are the only ones that select
//      policy_best.npz (the off-schedule final one is dropped by a resume, so it must not) -------
void TrainingRun::evaluate(bool periodic) {
  const PolicyFile pf = export_policy();
  PolicyNet policy(pf);
  last_eval_ = agents::evaluate(*eval_env_, policy, static_cast<int>(tc_.eval_episodes),
                                derive_seed(seed_, SeedStream::kEvaluation));
  last_eval_.step = step_;
  const EvalResult& e = last_eval_;
  if (periodic && (e.success_rate > best_success_ || (e.success_rate == best_success_ && e.mean_return > best_return_))) {
    best_success_ = e.success_rate;
    best_return_ = e.mean_return;
    best_step_ = step_;
    PolicyFile best = pf;
    best.training["selected"] = {{"rule", "best periodic evaluation: success rate, then mean return"},
                                 {"eval_success_rate", e.success_rate}, {"eval_mean_return", e.mean_return},
                                 {"eval_episodes", e.episodes}, {"step", step_}};
    save_policy((fs::path(o_.run_dir) / "policy_best.npz").string(), best);
  }
  eval_log_ << step_ << "," << e.episodes << "," << csv_number(e.success_rate) << "," << csv_number(e.mean_return) << ","
            << csv_number(e.std_return) << "," << csv_number(e.mean_steps_to_goal) << "," << csv_number(e.mean_length)
            << "\n";
}

// ---- checkpoint: the agent, every environment's episode so far, the loop's state -----------
void TrainingRun::checkpoint() {
  if (writer_) {
    train_log_.flush();
    eval_log_.flush();
  }
  Archive ar;
  agent_->save(ar);
  nlohmann::json envs = nlohmann::json::array(), rec = nlohmann::json::array();
  for (int i = 0; i < N_; ++i) {
    const EnvSlot& s = slots_[static_cast<std::size_t>(i)];
    envs.push_back({{"episode", s.episode}, {"return", s.ret}, {"length", s.length}, {"start_scale", s.start_scale}});
    ar.put_f64(fmt::format("trainer.env.{}.actions", i), s.actions);
  }
  for (const auto& [r, s] : recent_) rec.push_back({r, s});
  ar.put_matrix("trainer.obs", obs_);
  ar.meta["config"] = config_json_;
  ar.meta["scenario_sha256"] = o_.scenario_sha256;
  ar.meta["trainer"] = {{"step", step_}, {"episodes", episodes_}, {"wall_time_s", wall_before_ + elapsed()},
                        {"envs", envs}, {"recent", rec}, {"eval_success", last_eval_.success_rate},
                        {"best_success", best_success_},
                        {"best_return", std::isfinite(best_return_) ? nlohmann::json(best_return_) : nlohmann::json(nullptr)},
                        {"best_step", best_step_},
                        {"train_log_bytes", writer_ ? fs::file_size(train_log_path_) : 0},  // flushed above
                        {"eval_log_bytes", writer_ ? fs::file_size(eval_log_path_) : 0}};
  if (dp_) {  // every rank's own state into rank 0's file (trainer.h)
    const auto parts = dp_->gather_bytes(writer_ ? std::vector<std::uint8_t>{} : ar.to_bytes());
    if (!writer_) return;
    ar.meta["mpi_ranks"] = K_;
    for (int r = 1; r < K_; ++r) ar.put(NpyArray::u8(fmt::format("mpi.rank.{}", r), parts[static_cast<std::size_t>(r)]));
  }
  save_policy((fs::path(o_.run_dir) / "policy.npz").string(), export_policy());
  ar.save(ckpt_path_);
}

void TrainingRun::report() {
  if (!o_.on_progress || !writer_) return;
  TrainProgress p{step_, tc_.steps, episodes_, wall_before_ + elapsed(), sps(), 0, 0, last_eval_.success_rate,
                  algorithm(cfg_.algo).learning_starts(cfg_.algorithm_configs.at(cfg_.algo))};
  for (const auto& [r, s] : recent_) {
    p.recent_return += r / static_cast<double>(recent_.size());
    p.recent_success += s / static_cast<double>(recent_.size());
  }
  o_.on_progress(p);
}

// ---- collect: act, every environment steps in parallel (one VecEnv on pool_, vec_env.h), then
//      in order the bookkeeping; the episodes that ended are restarted,
//      each with its own seed, in parallel too -------------------------------------------------
void TrainingRun::collect() {
  agent_->act(obs_, actions_);
  step_ += static_cast<std::int64_t>(N_) * K_;
  for (int i = 0; i < N_; ++i)
    for (nn::Index k = 0; k < A_; ++k)
      flat_actions_[static_cast<std::size_t>(i * A_ + k)] = static_cast<double>(actions_(k, i));
  const std::vector<VecStep>& out = envs_->step_flat(flat_actions_);
  ended_.clear();
  reset_which_.clear();
  reset_seeds_.clear();
  for (int i = 0; i < N_; ++i) {
    EnvSlot& s = slots_[static_cast<std::size_t>(i)];
    const StepResult& r = out[static_cast<std::size_t>(i)].result;
    const auto a_i = flat_actions_.begin() + static_cast<std::ptrdiff_t>(i * A_);
    s.actions.insert(s.actions.end(), a_i, a_i + static_cast<std::ptrdiff_t>(A_));
    s.ret += r.reward;
    ++s.length;
    rewards_[static_cast<std::size_t>(i)] = r.reward;
    terminated_[static_cast<std::size_t>(i)] = r.terminated;
    truncated_[static_cast<std::size_t>(i)] = r.truncated;
    final_obs_.col(i) = nn::ConstVecMap<float>(r.obs.data(), D_);
    next_obs_.col(i) = final_obs_.col(i);
    if (!r.terminated && !r.truncated) continue;
    ended_.push_back({s.ret, static_cast<double>(s.length), r.info.success ? 1.0 : 0.0});
    s.actions.clear();
    s.ret = 0;
    s.length = 0;
    reset_which_.push_back(i);
    reset_seeds_.emplace_back(episode_seed(env0_ + i, ++s.episode));
  }
  if (!reset_which_.empty()) {
    const std::vector<VecStep>& first = reset_envs();
    for (int i : reset_which_) next_obs_.col(i) = nn::ConstVecMap<float>(first[static_cast<std::size_t>(i)].result.obs.data(), D_);
  }
  agent_->normalizer().update(next_obs_);
}

double TrainingRun::start_scale() const {
  if (tc_.curriculum_steps <= 0) return 1.0;
  const double x = std::min(1.0, static_cast<double>(step_) / static_cast<double>(tc_.curriculum_steps));
  return x >= 1.0 ? 1.0 : tc_.curriculum_start + (1.0 - tc_.curriculum_start) * x;
}

const std::vector<VecStep>& TrainingRun::reset_envs() {
  const double f = start_scale();
  for (int i : reset_which_) {
    slots_[static_cast<std::size_t>(i)].start_scale = f;
    envs_->env(i).set_start_scale(f);
  }
  return envs_->reset_some(reset_which_, reset_seeds_);
}

// ---- data parallel: every rank's finished episodes and stop requests -------------------------
bool TrainingRun::exchange_episodes() {
  std::vector<std::uint64_t> counts(static_cast<std::size_t>(K_));
  const std::uint64_t mine_n = pending_episodes_.size() * 2 + (stop_pending_ ? 1 : 0);  // count, and the stop bit
  dp_->allgather(std::span<const std::uint64_t>(&mine_n, 1), counts);
  std::size_t most = 0;
  bool any_stop = false;
  for (auto c : counts) {
    most = std::max<std::size_t>(most, c / 2);
    any_stop = any_stop || (c & 1);
  }
  std::vector<double> mine(4 * most, -1.0), all(4 * most * static_cast<std::size_t>(K_));
  for (std::size_t e = 0; e < pending_episodes_.size(); ++e)
    std::copy(pending_episodes_[e].begin(), pending_episodes_[e].end(), mine.begin() + static_cast<std::ptrdiff_t>(4 * e));
  if (most > 0) dp_->allgather(mine, all);
  for (int k = 0; k < K_; ++k)
    for (std::size_t e = 0; e < counts[static_cast<std::size_t>(k)] / 2; ++e) {
      const double* p = all.data() + 4 * (most * static_cast<std::size_t>(k) + e);
      exchanged_.push_back({p[0], p[1], p[2], p[3]});
    }
  std::stable_sort(exchanged_.begin(), exchanged_.end(), [](const auto& a, const auto& b) { return a[0] < b[0]; });
  pending_episodes_.clear();
  stop_pending_ = false;
  return any_stop;
}

void TrainingRun::log_episode(std::int64_t at, double ret, double length, double success) {
  ++episodes_;
  const std::vector<double> losses = agent_->take_losses();
  if (writer_) {
    train_log_ << at << "," << episodes_ << "," << csv_number(ret) << "," << static_cast<std::int64_t>(length) << ","
               << static_cast<int>(success) << "," << csv_number(sps()) << "," << csv_number(wall_before_ + elapsed());
    for (double v : losses) train_log_ << "," << csv_number(v);
    train_log_ << "\n";
  }
  recent_.emplace_back(ret, success);
  while (static_cast<std::int64_t>(recent_.size()) > tc_.recent_episodes) recent_.pop_front();
}

// ---- the finished episodes, in environment order (data parallel: every rank's, by step) -----
void TrainingRun::log_episodes() {
  for (const auto& [ret, length, success] : ended_) log_episode(step_, ret, length, success);
  if (dp_)
    for (const auto& [at, ret, length, success] : exchanged_) log_episode(static_cast<std::int64_t>(at), ret, length, success);
  exchanged_.clear();
}

// ---- update: the agent learns from the step (its own schedule: train_freq, rollouts) --------
void TrainingRun::update() {
  agent_->observe({obs_, actions_, rewards_, terminated_, truncated_, final_obs_, next_obs_});
  obs_ = next_obs_;
}

// ---- the loop ---------------------------------------------------------------------------------
TrainResult TrainingRun::run() {
  if (o_.resume) resume();
  else start();
  if (writer_ && (!train_log_ || !eval_log_)) throw std::runtime_error("cannot write the logs in " + o_.run_dir);
  step0_ = step_;
  double last_report = elapsed();
  report();
  bool evaluated_now = false, checkpointed_now = false, stopped = false;
  while (step_ < tc_.steps) {
    const std::int64_t before = step_;
    collect();
    bool stop = o_.stop_requested && o_.stop_requested();
    if (dp_) {
      // Data parallel: episodes (and a stop) wait for the next exchange: at each rollout's end,
      // before a checkpoint and at the end (no communication on the other steps).
      for (const auto& e : ended_) pending_episodes_.push_back({static_cast<double>(step_), e[0], e[1], e[2]});
      ended_.clear();
      stop_pending_ = stop_pending_ || stop;
      stop = false;
      const std::int64_t iteration = step_ / (static_cast<std::int64_t>(N_) * K_);
      if (iteration % local_.of<PpoConfig>().n_steps == 0 ||  // data parallel is PPO's (algorithms.cpp)
          crossed(tc_.checkpoint_every, before) || step_ >= tc_.steps)
        stop = exchange_episodes();
    }
    log_episodes();
    update();
    evaluated_now = crossed(tc_.eval_every, before);
    if (evaluated_now && writer_) evaluate(true);
    checkpointed_now = crossed(tc_.checkpoint_every, before);
    if (checkpointed_now) checkpoint();
    if (elapsed() - last_report >= 0.5) {
      last_report = elapsed();
      report();
    }
    if (stop && step_ < tc_.steps) {
      stopped = true;
      break;
    }
  }
  // The end: a checkpoint and a final evaluation unless this step just had them. The
  // off-schedule evaluation row comes after the checkpoint, so a resumed run drops it and its
  // logs stay those of an uninterrupted run. A stopped run ends with its checkpoint only: the
  // resumed run evaluates where it would have.
  if (step_ > step0_) {
    if (!checkpointed_now) checkpoint();
    if (!evaluated_now && !stopped && writer_) evaluate(false);
    if (writer_) eval_log_.flush();
  }
  report();
  return {step_, episodes_, wall_before_ + elapsed(), sps(), last_eval_, stopped};
}

}  // namespace docksim::agents
