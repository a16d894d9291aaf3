#include "docksim/vec_env.h"

#include <stdexcept>

#include <fmt/format.h>

namespace docksim {

VecEnv::VecEnv(std::shared_ptr<const ScenarioDef> scenario, int num_envs, int num_threads, AutoresetMode autoreset)
    : autoreset_(autoreset) {
  if (num_envs < 1) throw std::invalid_argument(fmt::format("num_envs must be >= 1 (got {})", num_envs));
  if (num_threads < 1) throw std::invalid_argument(fmt::format("num_threads must be >= 1 (got {})", num_threads));
  for (int i = 0; i < num_envs; ++i) envs_.push_back(std::make_unique<DockingEnv>(scenario));
  out_.resize(static_cast<std::size_t>(num_envs));
  ended_.assign(static_cast<std::size_t>(num_envs), 0);
  pool_ = std::make_unique<ThreadPool>(std::min(num_threads, num_envs));
}

VecEnv::~VecEnv() = default;

const std::vector<VecStep>& VecEnv::reset(std::uint64_t seed) {
  pool_->run(size(), [&](int i) {
    VecStep& o = out_[static_cast<std::size_t>(i)];
    o = VecStep{};
    o.result = envs_[static_cast<std::size_t>(i)]->reset(seed + static_cast<std::uint64_t>(i));
    ended_[static_cast<std::size_t>(i)] = 0;
  });
  return out_;
}

const std::vector<VecStep>& VecEnv::reset() {
  pool_->run(size(), [&](int i) {
    VecStep& o = out_[static_cast<std::size_t>(i)];
    o = VecStep{};
    o.result = envs_[static_cast<std::size_t>(i)]->reset();
    ended_[static_cast<std::size_t>(i)] = 0;
  });
  return out_;
}

const std::vector<VecStep>& VecEnv::step(const std::vector<std::vector<double>>& actions) {
  if (actions.size() != envs_.size())
    throw std::invalid_argument(fmt::format("expected actions for {} environments (got {})", envs_.size(), actions.size()));
  pool_->run(size(), [&](int i) {
    const auto k = static_cast<std::size_t>(i);
    VecStep& o = out_[k];
    if (autoreset_ == AutoresetMode::kNextStep) {
      if (ended_[k]) {
        o.result = envs_[k]->reset();  // the action is ignored; reward 0, not ended
      } else {
        o.result = envs_[k]->step(actions[k]);
      }
      ended_[k] = o.result.terminated || o.result.truncated;
      o.has_final = false;
      return;
    }
    o.result = envs_[k]->step(actions[k]);
    o.has_final = o.result.terminated || o.result.truncated;
    if (o.has_final) {
      o.final_obs = o.result.obs;
      o.final_info = o.result.info;
      StepResult first = envs_[k]->reset();  // autoreset: obs and info of the new episode,
      o.result.obs = std::move(first.obs);     // reward/terminated/truncated stay this step's
      o.result.info = std::move(first.info);
    }
  });
  return out_;
}

}  // namespace docksim
