#include "docksim/vec_env.h"

#include <stdexcept>

#include <fmt/format.h>

namespace docksim {

VecEnv::VecEnv(std::shared_ptr<const ScenarioDef> scenario, int num_envs, int num_threads) {
  if (num_envs < 1) throw std::invalid_argument(fmt::format("num_envs must be >= 1 (got {})", num_envs));
  if (num_threads < 1) throw std::invalid_argument(fmt::format("num_threads must be >= 1 (got {})", num_threads));
  for (int i = 0; i < num_envs; ++i) envs_.push_back(std::make_unique<DockingEnv>(scenario));
  out_.resize(static_cast<std::size_t>(num_envs));
  workers_ = std::min(num_threads, num_envs);
  for (int t = 1; t < workers_; ++t) threads_.emplace_back(&VecEnv::worker, this, t);  // the caller is worker 0
}

VecEnv::~VecEnv() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  cv_start_.notify_all();
  for (auto& t : threads_) t.join();
}

void VecEnv::worker(int t) {
  std::uint64_t seen = 0;
  const int stride = workers_;
  while (true) {
    const std::function<void(int)>* job = nullptr;
    {
      std::unique_lock<std::mutex> lock(mu_);
      cv_start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      job = job_;
    }
    std::exception_ptr err;
    try {
      for (int i = t; i < size(); i += stride) (*job)(i);
    } catch (...) {
      err = std::current_exception();
    }
    std::lock_guard<std::mutex> lock(mu_);
    if (err && !error_) error_ = err;
    if (--pending_ == 0) cv_done_.notify_one();
  }
}

void VecEnv::run_parallel(const std::function<void(int)>& job) {
  const int stride = workers_;
  {
    std::lock_guard<std::mutex> lock(mu_);
    job_ = &job;
    pending_ = workers_ - 1;
    error_ = nullptr;
    ++generation_;
  }
  cv_start_.notify_all();
  std::exception_ptr err;
  try {
    for (int i = 0; i < size(); i += stride) job(i);
  } catch (...) {
    err = std::current_exception();
  }
  std::unique_lock<std::mutex> lock(mu_);
  cv_done_.wait(lock, [&] { return pending_ == 0; });
  if (!err) err = error_;
  if (err) std::rethrow_exception(err);
}

const std::vector<VecStep>& VecEnv::reset(std::uint64_t seed) {
  run_parallel([&](int i) {
    VecStep& o = out_[static_cast<std::size_t>(i)];
    o = VecStep{};
    o.result = envs_[static_cast<std::size_t>(i)]->reset(seed + static_cast<std::uint64_t>(i));
  });
  return out_;
}

const std::vector<VecStep>& VecEnv::step(const std::vector<std::vector<double>>& actions) {
  if (actions.size() != envs_.size())
    throw std::invalid_argument(fmt::format("expected actions for {} environments (got {})", envs_.size(), actions.size()));
  run_parallel([&](int i) {
    const auto k = static_cast<std::size_t>(i);
    VecStep& o = out_[k];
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
