#include "docksim/thread_pool.h"

#include <chrono>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

namespace docksim {

namespace {

// A hand-over between threads through a condition variable costs tens of microseconds on a
// virtual machine — more than a free-water environment step (about 12 us). So both sides first
// wait on the atomic: spinning for up to kSpin, then yielding the core (so that on a machine
// with more runnable threads than cores the thread being waited for can run) up to kYield, and
// only then sleep on the condition variable; a pool with nothing to do sleeps and costs nothing.
constexpr auto kSpin = std::chrono::microseconds(20);
constexpr auto kYield = std::chrono::microseconds(200);

template <class Ready>
bool spin_until(Ready ready) {
  const auto start = std::chrono::steady_clock::now();
  while (true) {
    for (int k = 0; k < 64; ++k) {
      if (ready()) return true;
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();
#endif
    }
    const auto waited = std::chrono::steady_clock::now() - start;
    if (waited > kYield) return false;
    if (waited > kSpin) std::this_thread::yield();
  }
}

}  // namespace

ThreadPool::ThreadPool(int workers) {
  if (workers < 1) throw std::invalid_argument(fmt::format("a thread pool needs >= 1 worker (got {})", workers));
  workers_ = workers;
  for (int t = 1; t < workers_; ++t) threads_.emplace_back(&ThreadPool::worker, this, t);  // the caller is worker 0
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
    generation_.store(kStop, std::memory_order_release);
  }
  cv_start_.notify_all();
  for (auto& t : threads_) t.join();
}

void ThreadPool::worker(int t) {
  std::uint64_t seen = 0;
  while (true) {
    if (!spin_until([&] { return generation_.load(std::memory_order_acquire) != seen; })) {
      std::unique_lock<std::mutex> lock(mu_);
      cv_start_.wait(lock, [&] { return stop_ || generation_.load(std::memory_order_acquire) != seen; });
      if (stop_) return;
    }
    seen = generation_.load(std::memory_order_acquire);
    if (seen == kStop) return;
    const std::function<void(int)>* job = job_;
    const int n = n_;
    std::exception_ptr err;
    try {
      take(t, n, *job);
    } catch (...) {
      err = std::current_exception();
    }
    if (err) {
      std::lock_guard<std::mutex> lock(mu_);
      if (!error_) error_ = err;
    }
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      std::lock_guard<std::mutex> lock(mu_);
      cv_done_.notify_one();
    }
  }
}

// Worker t's share of this run: every T-th index from t, or the next free index until none is left.
void ThreadPool::take(int t, int n, const std::function<void(int)>& job) {
  if (dynamic_) {
    for (int i; (i = next_.fetch_add(1, std::memory_order_relaxed)) < n;) job(i);
  } else {
    for (int i = t; i < n; i += workers_) job(i);
  }
}

void ThreadPool::run(int n, const std::function<void(int)>& job) { dispatch(n, job, false); }

void ThreadPool::run_dynamic(int n, const std::function<void(int)>& job) { dispatch(n, job, true); }

void ThreadPool::dispatch(int n, const std::function<void(int)>& job, bool dynamic) {
  if (workers_ == 1 || n <= 1) {  // nothing to share out
    for (int i = 0; i < n; ++i) job(i);
    return;
  }
  job_ = &job;  // published to the workers by the release increment of generation_
  n_ = n;
  dynamic_ = dynamic;
  next_.store(0, std::memory_order_relaxed);
  error_ = nullptr;
  pending_.store(workers_ - 1, std::memory_order_relaxed);
  {
    std::lock_guard<std::mutex> lock(mu_);  // a worker between its predicate and its wait misses nothing
    generation_.fetch_add(1, std::memory_order_release);
  }
  cv_start_.notify_all();
  std::exception_ptr err;
  try {
    take(0, n, job);
  } catch (...) {
    err = std::current_exception();
  }
  if (!spin_until([&] { return pending_.load(std::memory_order_acquire) == 0; })) {
    std::unique_lock<std::mutex> lock(mu_);
    cv_done_.wait(lock, [&] { return pending_.load(std::memory_order_acquire) == 0; });
  }
  std::lock_guard<std::mutex> lock(mu_);
  if (!err) err = error_;
  if (err) std::rethrow_exception(err);
}

}  // namespace docksim
