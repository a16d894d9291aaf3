// docksim — N environments stepped together on a thread pool, with Gymnasium's vector semantics
// (the one stepping path of the Python vector env, the trainer and the benchmarks):
//   reset(seed): environment i is reset with seed + i;
//   step(actions): every environment steps, then by the autoreset mode:
// AutoresetMode::kSameStep (Gymnasium 0.29's SyncVectorEnv/AsyncVectorEnv): one that terminates
// or truncates is reset at once (continuing its own RNG), its returned observation and info are
// the new episode's first, and the finished episode's last observation and info are kept in
// final_obs / final_info.
// AutoresetMode::kNextStep (Gymnasium 1.x's default, AutoresetMode.NEXT_STEP): an environment
// that terminates or truncates is not reset in that step; the next step() resets it instead of
// stepping it: its action is ignored, reward 0, terminated and truncated false, the obs and info
// of the new episode (continuing its own RNG); final_obs / final_info are not used.
// AutoresetMode::kDisabled (Gymnasium 1.1's AutoresetMode.DISABLED): nothing is reset by step();
// the caller resets the environments that ended with reset_some(which, seeds) — the trainer,
// which seeds every training episode itself — and stepping an ended one throws.
// Environments share nothing but the compiled task (docking_model.h, read-only), so results are
// bit-identical to stepping the N environments one after another, for any number of threads T;
// the workers take the environments in turn as they free up (ThreadPool::run_dynamic), which
// balances batches where some environments are in contact and others in free water.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "docksim/env.h"
#include "docksim/thread_pool.h"

namespace docksim {

struct VecStep {
  StepResult result;               // reward/terminated/truncated of this step; obs and info
                                   // of the new episode when the env was reset
  bool has_final = false;          // kSameStep: the episode ended in this step and the env was reset
  std::vector<float> final_obs;    // last observation of the finished episode
  StepInfo final_info;             // its info
};

enum class AutoresetMode {
  kSameStep,  // reset inside the step that ended the episode (Gymnasium 0.29; final_obs)
  kNextStep,  // reset by the next step, which ignores the action (Gymnasium 1.x default)
  kDisabled,  // never reset by step(): the caller uses reset_some (Gymnasium 1.1 DISABLED)
};

class VecEnv {
 public:
  // num_envs docking environments of one scenario, on a pool of min(num_threads, num_envs) workers.
  VecEnv(std::shared_ptr<const ScenarioDef> scenario, int num_envs, int num_threads,
         AutoresetMode autoreset = AutoresetMode::kSameStep);
  // num_envs environments made by make_env, on the caller's pool (which must outlive this; the
  // trainer shares its pool between its environments and its agent).
  VecEnv(const EnvFactory& make_env, int num_envs, ThreadPool& pool, AutoresetMode autoreset);
  ~VecEnv();
  VecEnv(const VecEnv&) = delete;
  VecEnv& operator=(const VecEnv&) = delete;

  int size() const { return static_cast<int>(envs_.size()); }
  const Box& observation_space() const { return envs_[0]->observation_space(); }
  const Box& action_space() const { return envs_[0]->action_space(); }
  const Env& env(int i) const { return *envs_[static_cast<std::size_t>(i)]; }
  // One environment by itself (the trainer's resume replays an episode in it). Stepping it this
  // way bypasses the autoreset bookkeeping: end the direct use mid-episode or after a reset.
  Env& env(int i) { return *envs_[static_cast<std::size_t>(i)]; }
  AutoresetMode autoreset_mode() const { return autoreset_; }
  int num_threads() const { return pool_->size(); }

  const std::vector<VecStep>& reset(std::uint64_t seed);
  // Every environment starts a new episode continuing its own RNG (Gymnasium's reset(seed=None)).
  const std::vector<VecStep>& reset();
  // Environments which[j] (distinct, in [0, size())) start a new episode, re-seeded with seeds[j]
  // if it has a value (Gymnasium 1.1's reset(options={"reset_mask": ...})); only their entries
  // of the returned vector change.
  const std::vector<VecStep>& reset_some(std::span<const int> which,
                                         std::span<const std::optional<std::uint64_t>> seeds);
  // actions[i] for environment i (each of action_space().size() values).
  const std::vector<VecStep>& step(const std::vector<std::vector<double>>& actions);
  // The same with the actions in one array, environment by environment (size() × action size).
  const std::vector<VecStep>& step_flat(std::span<const double> actions);

 private:
  void run_each(const std::function<void(int)>& job);  // job(i) for every environment, in parallel
  const std::vector<VecStep>& reset_all(std::optional<std::uint64_t> base);
  void reset_one(std::size_t k, std::optional<std::uint64_t> seed);  // out_[k]: the new episode's first
  template <class ActionOf>
  const std::vector<VecStep>& step_each(const ActionOf& action_of);

  std::vector<std::unique_ptr<Env>> envs_;
  std::vector<VecStep> out_;
  std::unique_ptr<ThreadPool> own_pool_;  // the scenario constructor's; null on a caller's pool
  ThreadPool* pool_ = nullptr;            // the workers (run_dynamic)
  AutoresetMode autoreset_ = AutoresetMode::kSameStep;
  std::vector<char> ended_;               // the env's episode ended in its last step
};

}  // namespace docksim
