#include "docksim/thread_pool.h"

#include <stdexcept>

#include <fmt/format.h>

namespace docksim {

ThreadPool::ThreadPool(int workers) {
  if (workers < 1) throw std::invalid_argument(fmt::format("a thread pool needs >= 1 worker (got {})", workers));
  workers_ = workers;
  for (int t = 1; t < workers_; ++t) threads_.emplace_back(&ThreadPool::worker, this, t);  // the caller is worker 0
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  cv_start_.notify_all();
  for (auto& t : threads_) t.join();
}

void ThreadPool::worker(int t) {
  std::uint64_t seen = 0;
  while (true) {
    const std::function<void(int)>* job = nullptr;
    int n = 0;
    {
      std::unique_lock<std::mutex> lock(mu_);
      cv_start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      job = job_;
      n = n_;
    }
    std::exception_ptr err;
    try {
      for (int i = t; i < n; i += workers_) (*job)(i);
    } catch (...) {
      err = std::current_exception();
    }
    std::lock_guard<std::mutex> lock(mu_);
    if (err && !error_) error_ = err;
    if (--pending_ == 0) cv_done_.notify_one();
  }
}

void ThreadPool::run(int n, const std::function<void(int)>& job) {
  if (workers_ == 1 || n <= 1) {  // nothing to share out
    for (int i = 0; i < n; ++i) job(i);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mu_);
    job_ = &job;
    n_ = n;
    pending_ = workers_ - 1;
    error_ = nullptr;
    ++generation_;
  }
  cv_start_.notify_all();
  std::exception_ptr err;
  try {
    for (int i = 0; i < n; i += workers_) job(i);
  } catch (...) {
    err = std::current_exception();
  }
  std::unique_lock<std::mutex> lock(mu_);
  cv_done_.wait(lock, [&] { return pending_ == 0; });
  if (!err) err = error_;
  if (err) std::rethrow_exception(err);
}

}  // namespace docksim
