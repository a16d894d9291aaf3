// Allocation-free steady state, page faults with and without tune_allocator(), and a printed
// (never asserted) timing of forward + backward for the paper's [400, 300, 200, 100] network.
//
// Counting allocations: this test binary defines malloc() itself, counting calls while a flag
// is set and forwarding to glibc's __libc_malloc (operator new and Eigen both end in malloc).
// That needs glibc and no sanitizer (which replaces malloc itself); elsewhere the counting
// tests are skipped.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "docksim/agents/nn/adam.h"
#include "docksim/agents/nn/allocator.h"
#include "docksim/agents/nn/grad_clip.h"
#include "docksim/agents/nn/init.h"
#include "docksim/agents/nn/losses.h"
#include "docksim/agents/nn/polyak.h"
#include "nn_test_util.h"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define DOCKSIM_NN_NO_MALLOC_HOOK 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define DOCKSIM_NN_NO_MALLOC_HOOK 1
#endif
#endif
#if defined(__GLIBC__) && !defined(DOCKSIM_NN_NO_MALLOC_HOOK)
#define DOCKSIM_NN_COUNT_MALLOC 1
#endif

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_mallocs{0};
}  // namespace

#if DOCKSIM_NN_COUNT_MALLOC
extern "C" void* __libc_malloc(size_t size);
extern "C" void* malloc(size_t size) noexcept {
  if (g_counting.load(std::memory_order_relaxed)) g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
#endif

namespace docksim::nn {
namespace {

using testing::random_mat;

// Number of malloc calls made by f().
template <typename F>
long count_mallocs(F&& f) {
  g_mallocs = 0;
  g_counting = true;
  f();
  g_counting = false;
  return g_mallocs.load();
}

long minor_faults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

TEST(NnAlloc, TheCounterSeesAllocations) {
#if !DOCKSIM_NN_COUNT_MALLOC
  GTEST_SKIP() << "malloc counting needs glibc without sanitizers";
#endif
  Mlp net(MlpDef{12, {64, 64}, 3});
  const Matrix X = random_mat<float>(12, 32, 1);
  EXPECT_GT(count_mallocs([&] { net.forward(X); }), 0);       // first call sizes the workspaces
  EXPECT_GT(count_mallocs([&] { Matrix copy = X; (void)copy; }), 0);
}

TEST(NnAlloc, SteadyStateUpdatesDoNotAllocate) {
#if !DOCKSIM_NN_COUNT_MALLOC
  GTEST_SKIP() << "malloc counting needs glibc without sanitizers";
#endif
  // Small networks, so every Eigen GEMM keeps its packing buffers on the stack (< 128 KiB):
  // any malloc here would be ours (a temporary, a resize).
  const Index obs = 12, act = 3, B = 32;
  Mlp actor(MlpDef{obs, {64, 64}, act, Activation::kReLU, Activation::kTanh});
  QCritic q1(obs, act, {64, 64}), q2(obs, act, {64, 64});
  QCritic q1_target = q1;
  TanhGaussianPolicy sac(TanhGaussianPolicy::trunk_def(obs, {64, 64}, act));
  DiagGaussianPolicy ppo(MlpDef{obs, {64, 64}, act});
  Mlp value(MlpDef{obs, {64, 64}, 1});
  Rng rng(2);
  for (Mlp* n : {&actor, &q1.net(), &q2.net(), &sac.trunk(), &ppo.mean_net(), &value}) init_orthogonal(*n, rng);
  const Matrix s = random_mat<float>(obs, B, 3), a = random_mat<float>(act, B, 4);
  const RowVector y = random_mat<float>(1, B, 5), adv = random_mat<float>(1, B, 6);
  Matrix noise(act, B);
  fill_standard_normal<float>(noise, rng);
  const Matrix& eps = noise;
  RowVector logp_old = RowVector::Constant(B, -2.0f), v_old = RowVector::Zero(B);
  Adam opt(AdamDef{}, {actor.param_block(), q1.param_block()});
  const std::vector<ParamBlock<float>> blocks = ppo.param_blocks();
  double dla = 0;
  auto update = [&](Index b) {
    const auto sb = s.leftCols(b), ab = a.leftCols(b), eb = eps.leftCols(b);
    critic_loss<float>(q1, sb, ab, y.leftCols(b));
    td3_actor_loss<float>(actor, q1, sb);
    sac_actor_loss<float>(sac, q1, q2, sb, eb, 0.2);
    sac_temperature_loss<float>(0.0, sac.log_prob(), -3.0, dla);
    ppo_policy_loss<float>(ppo, sb, ab, logp_old.leftCols(b), adv.leftCols(b), 0.2, 0.01);
    value_net_loss<float>(value, sb, y.leftCols(b), v_old.leftCols(b), 0.2, 0.5);
    clip_grad_norm(blocks, 0.5);
    opt.step();
    polyak_update(q1.net(), q1_target.net(), 0.005);
  };
  update(B);  // sizes every workspace
  EXPECT_EQ(count_mallocs([&] { for (int i = 0; i < 5; ++i) update(B); }), 0);
  EXPECT_EQ(count_mallocs([&] { update(B / 2); update(1); }), 0);  // smaller batches reuse them
}

TEST(NnAlloc, PaperNetworkTimingAndPageFaults) {
  // [400, 300, 200, 100] ReLU, tanh output, 12 inputs and 3 outputs: forward + backward
  // (parameter gradients), as in one actor update. The time is printed, not asserted. What is
  // asserted: after warm-up no iteration faults in new pages (the workspaces are reused and
  // Eigen's large GEMM buffers are recycled inside the heap), with glibc's default thresholds
  // and with tune_allocator()'s.
#if defined(DOCKSIM_NN_NO_MALLOC_HOOK)
  GTEST_SKIP() << "timing and page faults are meaningless under a sanitizer";
#endif
#if defined(NDEBUG)
  const int iters = 200, warmup = 10;
#else
  const int iters = 3, warmup = 2;  // unoptimised Eigen is ~300x slower: check the faults only
#endif
  const MlpDef def{12, {400, 300, 200, 100}, 3, Activation::kReLU, Activation::kTanh};
  auto measure = [&](Index B, long* faults, long* mallocs, double* median_ms) {
    Mlp net(def);
    Rng rng(7);
    init_orthogonal(net, rng);
    const Matrix X = random_mat<float>(12, B, 8), dY = random_mat<float>(3, B, 9, -1e-2, 1e-2);
    for (int i = 0; i < warmup; ++i) { net.forward(X); net.backward(dY); }
    std::vector<double> ms;
    ms.reserve(static_cast<size_t>(iters));
    const long f0 = minor_faults();
    *mallocs = count_mallocs([&] {
      for (int i = 0; i < iters; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        net.forward(X);
        net.backward(dY);
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      }
    });
    *faults = minor_faults() - f0;
    std::nth_element(ms.begin(), ms.begin() + iters / 2, ms.end());
    *median_ms = ms[static_cast<size_t>(iters / 2)];
  };
  for (bool tuned : {false, true}) {
    if (tuned) {
#if defined(__GLIBC__)
      ASSERT_TRUE(tune_allocator());
#else
      EXPECT_FALSE(tune_allocator());
#endif
    }
    for (Index B : {100, 256}) {
      long faults = 0, mallocs = 0;
      double ms = 0;
      measure(B, &faults, &mallocs, &ms);
      std::printf("[400,300,200,100] 12->3 B=%3ld %s: forward+backward %.3f ms (median of %d), "
                  "%.2f minor page faults and %.1f mallocs (Eigen GEMM buffers) per iteration\n",
                  static_cast<long>(B), tuned ? "tuned  " : "default", ms, iters,
                  double(faults) / iters, double(mallocs) / iters);
      EXPECT_LT(faults, iters) << "B=" << B << (tuned ? " tuned" : " default");
    }
  }
}

}  // namespace
}  // namespace docksim::nn
