// The thread pool behind VecEnv and the trainer: every index exactly once, on the worker the
// documented rule names, for many hand-overs in a row (the spin-then-sleep handshake), with
// exceptions rethrown and the pool still usable afterwards.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "docksim/thread_pool.h"

using docksim::ThreadPool;

TEST(ThreadPool, EveryIndexExactlyOnceOverManyRounds) {
  for (int workers : {1, 2, 3}) {
    ThreadPool pool(workers);
    for (int round = 0; round < 5000; ++round) {
      const int n = round % 7;  // 0..6 jobs: fewer, as many and more than the workers
      std::vector<std::atomic<int>> hits(static_cast<std::size_t>(n));
      pool.run(n, [&](int i) { hits[static_cast<std::size_t>(i)].fetch_add(1); });
      for (int i = 0; i < n; ++i) ASSERT_EQ(hits[static_cast<std::size_t>(i)].load(), 1) << workers << " " << round;
    }
  }
}

TEST(ThreadPool, IndexIGoesToWorkerIModuloT) {
  ThreadPool pool(2);
  std::vector<std::thread::id> who(8);
  pool.run(8, [&](int i) { who[static_cast<std::size_t>(i)] = std::this_thread::get_id(); });
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(who[static_cast<std::size_t>(i)] == std::this_thread::get_id(), i % 2 == 0) << i;  // caller is worker 0
    EXPECT_EQ(who[static_cast<std::size_t>(i)], who[static_cast<std::size_t>(i % 2)]) << i;
  }
}

TEST(ThreadPool, HandsOverAfterTheWorkersHaveGoneToSleep) {
  ThreadPool pool(2);
  for (int round = 0; round < 5; ++round) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));  // longer than the spin: the workers sleep
    std::atomic<int> sum{0};
    pool.run(4, [&](int i) { sum += i + 1; });
    EXPECT_EQ(sum.load(), 10);
  }
}

TEST(ThreadPool, RethrowsAWorkersExceptionAndStaysUsable) {
  ThreadPool pool(2);
  EXPECT_THROW(pool.run(2, [](int i) { if (i == 1) throw std::runtime_error("job 1"); }), std::runtime_error);
  EXPECT_THROW(pool.run(2, [](int i) { if (i == 0) throw std::runtime_error("job 0"); }), std::runtime_error);
  std::atomic<int> count{0};
  pool.run(5, [&](int) { ++count; });
  EXPECT_EQ(count.load(), 5);
  EXPECT_THROW(ThreadPool(0), std::invalid_argument);
}

// run_dynamic: every index exactly once too, mixed with run() on the same pool, and uneven jobs
// balance — with one job 100 times longer than the rest, the other worker takes the rest
// (static shares would give it only every other index).
TEST(ThreadPool, DynamicScheduleRunsEveryIndexOnceAndBalancesUnevenJobs) {
  for (int workers : {1, 2, 3}) {
    ThreadPool pool(workers);
    for (int round = 0; round < 3000; ++round) {
      const int n = round % 9;
      std::vector<std::atomic<int>> hits(static_cast<std::size_t>(n));
      auto job = [&](int i) { hits[static_cast<std::size_t>(i)].fetch_add(1); };
      if (round % 2) pool.run_dynamic(n, job);
      else pool.run(n, job);
      for (int i = 0; i < n; ++i) ASSERT_EQ(hits[static_cast<std::size_t>(i)].load(), 1) << workers << " " << round;
    }
  }
  ThreadPool pool(2);
  std::vector<std::thread::id> who(12);
  pool.run_dynamic(12, [&](int i) {
    who[static_cast<std::size_t>(i)] = std::this_thread::get_id();
    std::this_thread::sleep_for(std::chrono::milliseconds(i == 0 ? 100 : 1));
  });
  int with_job0 = 0;
  for (const auto& id : who) with_job0 += id == who[0];
  EXPECT_LE(with_job0, 3) << "the worker with the long job took few others";
  EXPECT_THROW(pool.run_dynamic(4, [](int i) { if (i == 3) throw std::runtime_error("job 3"); }), std::runtime_error);
}
