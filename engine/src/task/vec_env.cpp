#include "docksim/vec_env.h"

#include <stdexcept>

#include <fmt/format.h>

namespace docksim {

namespace {
void check_sizes(int num_envs) {
  if (num_envs < 1) throw std::invalid_argument(fmt::format("num_envs must be >= 1 (got {})", num_envs));
}
}  // namespace

VecEnv::VecEnv(std::shared_ptr<const ScenarioDef> scenario, int num_envs, int num_threads, AutoresetMode autoreset)
    : autoreset_(autoreset) {
  check_sizes(num_envs);
  if (num_threads < 1) throw std::invalid_argument(fmt::format("num_threads must be >= 1 (got {})", num_threads));
  const EnvFactory make = docking_env_factory(std::move(scenario));
  for (int i = 0; i < num_envs; ++i) envs_.push_back(make());
  out_.resize(static_cast<std::size_t>(num_envs));
  ended_.assign(static_cast<std::size_t>(num_envs), 0);
  own_pool_ = std::make_unique<ThreadPool>(std::min(num_threads, num_envs));
  pool_ = own_pool_.get();
}

VecEnv::VecEnv(const EnvFactory& make_env, int num_envs, ThreadPool& pool, AutoresetMode autoreset)
    : pool_(&pool), autoreset_(autoreset) {
  check_sizes(num_envs);
  for (int i = 0; i < num_envs; ++i) envs_.push_back(make_env());
  out_.resize(static_cast<std::size_t>(num_envs));
  ended_.assign(static_cast<std::size_t>(num_envs), 0);
}

VecEnv::~VecEnv() = default;

// Environments share nothing, so which worker steps one does not matter: they are taken in turn
// as workers free up (a step in contact costs up to 100 free-water steps).
void VecEnv::run_each(const std::function<void(int)>& job) { pool_->run_dynamic(size(), job); }

const std::vector<VecStep>& VecEnv::reset(std::uint64_t seed) { return reset_all(seed); }

const std::vector<VecStep>& VecEnv::reset() { return reset_all(std::nullopt); }

// Every environment: environment i re-seeded with base + i, or (no base) continuing its RNG.
const std::vector<VecStep>& VecEnv::reset_all(std::optional<std::uint64_t> base) {
  run_each([&](int i) {
    const auto k = static_cast<std::size_t>(i);
    reset_one(k, base ? std::optional<std::uint64_t>(*base + k) : std::nullopt);
  });
  return out_;
}

void VecEnv::reset_one(std::size_t k, std::optional<std::uint64_t> seed) {
  VecStep& o = out_[k];
  o = VecStep{};
  o.result = envs_[k]->reset(seed);
  ended_[k] = 0;
}

const std::vector<VecStep>& VecEnv::reset_some(std::span<const int> which,
                                               std::span<const std::optional<std::uint64_t>> seeds) {
  if (seeds.size() != which.size())
    throw std::invalid_argument(fmt::format("reset_some: {} environments but {} seeds", which.size(), seeds.size()));
  std::vector<int> slot(envs_.size(), -1);  // environment k is which[slot[k]], or not listed (-1)
  for (std::size_t j = 0; j < which.size(); ++j) {
    const int i = which[j];
    if (i < 0 || i >= size())
      throw std::invalid_argument(fmt::format("reset_some: environment {} out of range [0, {})", i, size()));
    if (slot[static_cast<std::size_t>(i)] >= 0)
      throw std::invalid_argument(fmt::format("reset_some: environment {} given twice", i));
    slot[static_cast<std::size_t>(i)] = static_cast<int>(j);
  }
  run_each([&](int i) {
    const auto k = static_cast<std::size_t>(i);
    if (slot[k] >= 0) reset_one(k, seeds[static_cast<std::size_t>(slot[k])]);
  });
  return out_;
}

template <class ActionOf>
const std::vector<VecStep>& VecEnv::step_each(const ActionOf& action_of) {
  if (autoreset_ == AutoresetMode::kDisabled)  // checked before any environment steps
    for (int i = 0; i < size(); ++i)
      if (ended_[static_cast<std::size_t>(i)])
        throw std::logic_error(fmt::format("environment {} is stepped after its episode ended without a reset "
                                           "(AutoresetMode::kDisabled: reset it with reset_some)", i));
  run_each([&](int i) {
    const auto k = static_cast<std::size_t>(i);
    VecStep& o = out_[k];
    switch (autoreset_) {
      case AutoresetMode::kDisabled:
        o.result = envs_[k]->step(action_of(k));
        ended_[k] = o.result.terminated || o.result.truncated;
        o.has_final = false;
        return;
      case AutoresetMode::kNextStep:
        if (ended_[k]) {
          o.result = envs_[k]->reset();  // the action is ignored; reward 0, not ended
        } else {
          o.result = envs_[k]->step(action_of(k));
        }
        ended_[k] = o.result.terminated || o.result.truncated;
        o.has_final = false;
        return;
      case AutoresetMode::kSameStep: {
        o.result = envs_[k]->step(action_of(k));
        o.has_final = o.result.terminated || o.result.truncated;
        if (o.has_final) {
          o.final_obs = o.result.obs;
          o.final_info = o.result.info;
          StepResult first = envs_[k]->reset();  // autoreset: obs and info of the new episode,
          o.result.obs = std::move(first.obs);     // reward/terminated/truncated stay this step's
          o.result.info = std::move(first.info);
        }
        return;
      }
    }
  });
  return out_;
}

const std::vector<VecStep>& VecEnv::step(const std::vector<std::vector<double>>& actions) {
  if (actions.size() != envs_.size())
    throw std::invalid_argument(fmt::format("expected actions for {} environments (got {})", envs_.size(), actions.size()));
  return step_each([&](std::size_t k) { return std::span<const double>(actions[k]); });
}

const std::vector<VecStep>& VecEnv::step_flat(std::span<const double> actions) {
  const std::size_t a = action_space().size();
  if (actions.size() != envs_.size() * a)
    throw std::invalid_argument(fmt::format("expected {} action values ({} environments x {}; got {})",
                                            envs_.size() * a, envs_.size(), a, actions.size()));
  return step_each([&](std::size_t k) { return actions.subspan(k * a, a); });
}

}  // namespace docksim
