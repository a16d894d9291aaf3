// docksim — N docking environments stepped together on a thread pool, with Gymnasium's
// vector semantics (SyncVectorEnv/AsyncVectorEnv of Gymnasium 0.29, same-step autoreset):
//   reset(seed): environment i is reset with seed + i;
//   step(actions): every environment steps; one that terminates or truncates is reset at once
//   (continuing its own RNG), its returned observation and info are the new episode's first,
//   and the finished episode's last observation and info are kept in final_obs / final_info.
// With AutoresetMode::kNextStep (Gymnasium 1.x's default, AutoresetMode.NEXT_STEP) an environment
// that terminates or truncates is not reset in that step; the next step() resets it instead of
// stepping it: its action is ignored, reward 0, terminated and truncated false, the obs and info
// of the new episode (continuing its own RNG); final_obs / final_info are not used.
// Environment i always runs on the same worker, and environments share nothing, so results
// are bit-identical to stepping the N environments one after another, for any thread count.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "docksim/env.h"
#include "docksim/thread_pool.h"

namespace docksim {

struct VecStep {
  StepResult result;               // reward/terminated/truncated of this step; obs and info
                                   // of the new episode when the env was reset
  bool has_final = false;          // the episode ended in this step and the env was reset
  std::vector<float> final_obs;    // last observation of the finished episode
  StepInfo final_info;             // its info
};

enum class AutoresetMode {
  kSameStep,  // reset inside the step that ended the episode (Gymnasium 0.29; final_obs)
  kNextStep,  // reset by the next step, which ignores the action (Gymnasium 1.x default)
};

class VecEnv {
 public:
  VecEnv(std::shared_ptr<const ScenarioDef> scenario, int num_envs, int num_threads,
         AutoresetMode autoreset = AutoresetMode::kSameStep);
  ~VecEnv();
  VecEnv(const VecEnv&) = delete;
  VecEnv& operator=(const VecEnv&) = delete;

  int size() const { return static_cast<int>(envs_.size()); }
  const Box& observation_space() const { return envs_[0]->observation_space(); }
  const Box& action_space() const { return envs_[0]->action_space(); }
  const DockingEnv& env(int i) const { return *envs_[static_cast<std::size_t>(i)]; }
  AutoresetMode autoreset_mode() const { return autoreset_; }
  int num_threads() const { return pool_->size(); }

  const std::vector<VecStep>& reset(std::uint64_t seed);
  // Every environment starts a new episode continuing its own RNG (Gymnasium's reset(seed=None)).
  const std::vector<VecStep>& reset();
  // actions[i] for environment i (each of action_space().size() values).
  const std::vector<VecStep>& step(const std::vector<std::vector<double>>& actions);

 private:
  std::vector<std::unique_ptr<DockingEnv>> envs_;
  std::vector<VecStep> out_;
  std::unique_ptr<ThreadPool> pool_;  // environment i runs on worker i mod T
  AutoresetMode autoreset_ = AutoresetMode::kSameStep;
  std::vector<char> ended_;           // kNextStep: the env's episode ended in the last step
};

}  // namespace docksim
