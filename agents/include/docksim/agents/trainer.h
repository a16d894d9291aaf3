// docksim agents — the training loop shared by TD3, SAC and PPO: environment stepping with
// seeded episodes, logging, periodic deterministic evaluation, atomic checkpoints, resume.
//
// Seeds (docksim/random.h: derive_seed and the named SeedStreams): the agent's RNG from
// (seed, kAgent = 1); episode e of training environment i is reset with
// derive_seed(derive_seed(seed, kTrainingEnvs + i = 100 + i), e); every evaluation resets its
// first episode with derive_seed(seed, kEvaluation = 2) and continues (the same episodes each
// time, the semantics of `docksim run`).
//
// RUN_DIR/
//   config.json     the full configuration (every key) and the scenario
//   train_log.csv   one row per finished training episode: step,episode,return,length,success,
//                   steps_per_s,wall_time_s, then the algorithm's losses (means over the updates
//                   since the last row; repeated when none ran)
//   eval_log.csv    step,episodes,success_rate,mean_return,std_return,mean_steps_to_goal,mean_length
//   checkpoint.npz  everything needed to continue bit-identically (written atomically every
//                   train.checkpoint_every steps and at the end); policy.npz alongside it
//   policy.npz      the latest deterministic policy (policy_file.h)
//   policy_best.npz the policy of the best periodic evaluation (every train.eval_every steps, on
//                   the evaluation starts, which training never uses): highest success rate, then
//                   highest mean return; its training.selected says when and how it scored
// Resume (TrainOptions::resume): the logs are cut back to their length at the checkpoint, each
// environment's current episode is replayed from its seeded reset with the recorded actions
// (and its observation checked bit for bit), the agent's state is loaded. The continuation is
// bit-identical to an uninterrupted run with the same build, except the wall-clock columns.
//
// Stop (TrainOptions::stop_requested, e.g. on SIGTERM): the loop ends after the current step
// with a checkpoint, so a resumed run loses nothing and continues bit-identically.
//
// Data parallel (TrainOptions::parallel with K > 1 ranks, PPO only; as Spinning Up's MPI PPO):
// rank r steps environments r·N .. r·N+N-1 (N = ppo.num_envs; their episode seeds are those of
// environments of one process with K·N), the step counter and train.steps count the steps of
// every rank, each rank collects ppo.n_steps / K steps per environment and takes
// ppo.batch_size / K samples per minibatch (both must divide), gradients are averaged over the
// ranks (ppo.h). At the end of every rollout the ranks merge their observation and return
// statistics; then, before a checkpoint and at the end they exchange their finished episodes
// and stop requests: the statistics, the episode counter and the logs are those of all K·N
// environments, the same on every rank, and between those points the ranks do not
// communicate. Rank 0 alone evaluates and writes config.json, the logs, the policies and
// checkpoint.npz, which carries every other rank's own state (its environments' episodes,
// rollout, random generator) as the array "mpi.rank.<r>"; a resume needs the same number of
// ranks.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "docksim/agents/agent.h"
#include "docksim/agents/algorithms.h"
#include "docksim/agents/config.h"
#include "docksim/env_api.h"

namespace docksim::agents {

struct TrainerConfig {
  std::int64_t steps = 100000;          // environment steps in total (paper: 1e5)
  std::int64_t seed = 0;                // the run's seed (see above)
  std::int64_t eval_every = 5000;       // steps between deterministic evaluations (0: at the end only)
  std::int64_t eval_episodes = 10;      // episodes per evaluation (paper: 10)
  std::int64_t checkpoint_every = 10000;  // steps between checkpoints (0: at the end only)
  std::int64_t recent_episodes = 20;    // window of the progress line's return and success rate
  std::int64_t curriculum_steps = 0;    // start-distance curriculum (0: off): a training episode that
                                        // starts at step t starts f(t) times as far from the goal as
                                        // the scenario's spawn, f rising linearly from
                                        // curriculum_start at step 0 to 1 at this step (Env::set_start_scale);
                                        // the periodic evaluations always use the scenario's starts
  double curriculum_start = 0.5;        // f(0), in (0, 1]
  std::int64_t threads = 2;             // worker threads (the calling one included): environments
                                        // stepped in parallel, the twin critics of TD3/SAC side by
                                        // side; results are bit-identical for any value
};

struct RunConfig {
  std::string algo = "td3";             // the algorithm that trains: td3, sac or ppo (algorithms.h)
  TrainerConfig train;
  // Every registered algorithm's configuration, by name (each a std::any holding its config
  // struct; the others' are kept so a config file or sweep may set any of them).
  AlgorithmConfigs algorithm_configs;
  // One algorithm's configuration: c.of<Td3Config>().batch_size (include that algorithm's header).
  template <class C> C& of() { return std::any_cast<C&>(algorithm_configs.at(C::kAlgorithm)); }
  template <class C> const C& of() const { return std::any_cast<const C&>(algorithm_configs.at(C::kAlgorithm)); }
};
// Every key: train.*, then each algorithm's (td3.*, sac.*, ppo.*) in registration order ("algo"
// is separate).
ConfigFields run_fields(RunConfig& c);
// Every key in its domain (agents/include/docksim/agents/config.h), the activations known, and the cross-field limits of
// the chosen algorithm (batch <= replay buffer; PPO batch <= rollout); std::invalid_argument
// "key: problem (got X, expected Y)". train() calls it before it writes anything.
void check_run_config(const RunConfig& c);
nlohmann::json run_config_json(RunConfig c);
// A recorded configuration (a checkpoint's) with every key added to docksim after it was written
// (td3.n_step, sac.n_step) filled in with the value that reproduces the runs made before it.
nlohmann::json with_later_keys(nlohmann::json recorded);
// The configuration recorded in RUN_DIR/checkpoint.npz (LoadError if there is none).
RunConfig read_run_config(const std::string& run_dir);

// The agent of rank `rank` (data parallel): rank 0's random generator is the single process's.
std::unique_ptr<Agent> make_agent(const RunConfig& c, nn::Index obs_size, nn::Index action_size, int rank = 0);
// Data-parallel training over `ranks` processes (ranks > 1): c becomes one rank's share of the
// algorithm's configuration; std::invalid_argument if the algorithm does not train
// data-parallel or its keys do not split.
void split_for_ranks(RunConfig& c, int ranks);
// The algorithms that train data-parallel, upper case ("PPO"), for messages.
std::string data_parallel_algorithms();

struct EvalResult {
  std::int64_t step = 0;
  int episodes = 0, docked = 0;
  double success_rate = 0, mean_return = 0, std_return = 0;
  double mean_steps_to_goal = 0;  // over successful episodes (NaN if none)
  double mean_length = 0;
};
// Deterministic episodes of `policy`: the first reset with `seed`, the others continuing.
EvalResult evaluate(Env& env, PolicyNet& policy, int episodes, std::uint64_t seed);

struct TrainProgress {
  std::int64_t step = 0, total = 0, episodes = 0;
  double elapsed_s = 0, steps_per_s = 0;   // steps/s over this process's part of the run
  double recent_return = 0, recent_success = 0;  // over the last recent_episodes episodes
  double eval_success = -1;                // the last evaluation's success rate (-1: none yet)
  std::int64_t learning_starts = 0;        // the step learning starts at (TD3/SAC: after the random
                                           // warm-up; PPO: 0): a progress line's rate counts from it
};

struct TrainOptions {
  EnvFactory make_env;
  std::string run_dir;
  bool resume = false;
  std::string scenario_file, scenario_sha256;  // recorded in config.json and policy files
  std::function<void(const TrainProgress&)> on_progress;  // about twice a second, and at the end
  std::function<bool()> stop_requested;  // polled every step: true ends the run with a checkpoint
  DataParallel* parallel = nullptr;      // data-parallel ranks (PPO; see above); null: one process
};

struct TrainResult {
  std::int64_t steps = 0, episodes = 0;
  double wall_time_s = 0;   // of the whole run, resumed parts included
  double steps_per_s = 0;   // of this process
  EvalResult last_eval;
  bool stopped = false;     // ended by stop_requested before train.steps (resume to continue)
};

TrainResult train(const RunConfig& config, const TrainOptions& options);

}  // namespace docksim::agents
