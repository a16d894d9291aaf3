// docksim agents — one training run (train(), trainer.h) as named stages, each a method:
//   TrainingRun(config, options)   set up: checks, data-parallel share, environments, agent
//   start() / resume()             fresh logs and first observations, or checkpoint + replay
//   collect()                      act, step the environments (one VecEnv, in parallel), restart ended episodes
//   exchange()                     data parallel: gather every rank's finished episodes
//   log_episodes()                 the finished episodes into train_log.csv, in order
//   update()                       the agent learns from the step (agent->observe)
//   evaluate(periodic)             deterministic episodes, eval_log.csv, policy_best.npz
//   checkpoint()                   checkpoint.npz and policy.npz (atomic)
//   report()                       the progress callback
// run() is the loop over them. Private to agents/ (trainer.cpp and training_run.cpp).
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <deque>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "docksim/agents/trainer.h"
#include "docksim/thread_pool.h"
#include "docksim/vec_env.h"

namespace docksim::agents {

inline constexpr const char* kCheckpointFile = "checkpoint.npz";

class TrainingRun {
 public:
  TrainingRun(const RunConfig& config, const TrainOptions& options);
  TrainResult run();

 private:
  using Clock = std::chrono::steady_clock;
  // A training environment's current episode: enough to rebuild it by replay.
  struct EnvSlot {
    std::int64_t episode = 0;          // index of the current episode of this env
    std::vector<double> actions;       // every action of the current episode, flattened
    double ret = 0;
    std::int64_t length = 0;
    double start_scale = 1.0;          // the curriculum's start scale of this episode (trainer.h)
  };
  double start_scale() const;          // the curriculum's start scale for an episode starting now
  const std::vector<VecStep>& reset_envs();  // the environments of reset_which_ with reset_seeds_, at start_scale()

  void start();
  void resume();
  void collect();
  bool exchange_episodes();
  void log_episode(std::int64_t at, double ret, double length, double success);
  void log_episodes();
  void update();
  void evaluate(bool periodic);
  void checkpoint();
  void report();
  PolicyFile export_policy();
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }
  double sps() const { return static_cast<double>(step_ - step0_) / std::max(1e-9, elapsed()); }
  bool crossed(std::int64_t every, std::int64_t before) const {
    return every > 0 && step_ / every != before / every;
  }
  std::uint64_t episode_seed(int env, std::int64_t episode) const;

  // ---- set up -------------------------------------------------------------------------------
  const Clock::time_point t0_ = Clock::now();
  const RunConfig& cfg_;
  const TrainOptions& o_;
  const TrainerConfig& tc_;
  const std::uint64_t seed_;
  DataParallel* dp_ = nullptr;   // data-parallel ranks, null in one process (trainer.h)
  int K_ = 1, rank_ = 0;         // K ranks, this one is `rank`; rank 0 alone writes
  bool writer_ = true;
  RunConfig local_;              // what this rank's agent is built with
  ThreadPool pool_;
  std::unique_ptr<Env> eval_env_;
  Box obs_space_, act_space_;
  nn::Index D_ = 0, A_ = 0;
  std::unique_ptr<Agent> agent_;
  int N_ = 1, env0_ = 0;         // this rank's environments; its first among all ranks' K·N
  std::unique_ptr<VecEnv> envs_;  // the training environments (AutoresetMode::kDisabled: the
                                  // trainer seeds every episode), on pool_ with the agent
  std::vector<EnvSlot> slots_;
  std::string ckpt_path_, train_log_path_, eval_log_path_;
  nlohmann::json config_json_;
  std::ofstream train_log_, eval_log_;

  // ---- state of the loop (all of it goes into checkpoints) ----------------------------------
  std::int64_t step_ = 0, episodes_ = 0, step0_ = 0;
  double wall_before_ = 0;  // wall time of earlier processes of this run
  std::deque<std::pair<double, double>> recent_;  // (return, success) of the last episodes
  EvalResult last_eval_;
  // The best periodic evaluation so far (success rate, then mean return): policy_best.npz.
  double best_success_ = -1, best_return_;
  std::int64_t best_step_ = -1;
  nn::Matrix obs_, actions_, final_obs_, next_obs_;

  // ---- one step's data ----------------------------------------------------------------------
  std::vector<double> rewards_;
  std::vector<std::uint8_t> terminated_, truncated_;
  std::vector<double> flat_actions_;             // actions_ as doubles, environment by environment
  std::vector<int> reset_which_;                  // the environments whose episode just ended
  std::vector<std::optional<std::uint64_t>> reset_seeds_;  // and their next episode's seed
  std::vector<std::array<double, 3>> ended_;  // (return, length, success) of the episodes that just ended
  // Data parallel: this rank's finished episodes (step, return, length, success) and stop request
  // since the last exchange; exchange_episodes() gathers every rank's into `exchanged_`, ordered
  // by step, then rank (and returns whether any rank asked to stop).
  std::vector<std::array<double, 4>> pending_episodes_, exchanged_;
  bool stop_pending_ = false;
};

}  // namespace docksim::agents
