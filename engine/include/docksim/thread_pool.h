// docksim — a fixed pool of worker threads for data-parallel loops, deterministic by design:
// run(n, job) calls job(i) for every i in [0, n), worker t taking i = t, t + T, t + 2T, ...
// (T workers, the calling thread is worker 0), and returns when all are done, rethrowing the
// first exception. With run(), which worker runs an index depends only on the index and T (the
// twin critics use it); run_dynamic(n, job) hands the indices out in
// turn as workers free up (the vector environment and so the trainer's environments). Jobs that
// share nothing give the same results for any T and either schedule. Hand-overs spin briefly
// before they sleep (thread_pool.cpp).
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace docksim {

class ThreadPool {
 public:
  explicit ThreadPool(int workers);  // >= 1; workers - 1 threads are started
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return workers_; }
  void run(int n, const std::function<void(int)>& job);
  // The same, but the workers take the next index as they finish one (an atomic counter), so
  // uneven jobs balance: for jobs that do not depend on which worker runs them (the vector
  // environment's steps, whose cost varies 100-fold between free water and contact). Which
  // worker runs an index then varies from run to run; what a job computes must not.
  void run_dynamic(int n, const std::function<void(int)>& job);

 private:
  void worker(int t);
  void dispatch(int n, const std::function<void(int)>& job, bool dynamic);
  void take(int t, int n, const std::function<void(int)>& job);

  int workers_ = 1;
  std::vector<std::thread> threads_;
  static constexpr std::uint64_t kStop = ~std::uint64_t{0};  // generation_ when the pool is destroyed
  std::mutex mu_;
  std::condition_variable cv_start_, cv_done_;
  const std::function<void(int)>* job_ = nullptr;
  int n_ = 0;
  bool dynamic_ = false;          // this run's schedule (published with generation_)
  std::atomic<int> next_{0};      // run_dynamic: the next index to take
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<int> pending_{0};
  bool stop_ = false;  // guarded by mu_
  std::exception_ptr error_;
};

}  // namespace docksim
