// docksim nn — the big batch products on two threads, with the arithmetic of one.
//
// A SplitScope makes the calling thread's large products run as two halves side by side on a
// TwoWay runner (the agents' thread pool): a layer's forward Y = W X and its dX = Wᵀ dY split
// the batch's columns; in an MLP's backward pass a layer's dW = dY Xᵀ (with db) runs whole
// beside its dX; Adam's step and the Polyak update split each parameter vector (elementwise). Every output value is
// computed by the same Eigen kernel over the same depth as without the split — the column
// split points are multiples of 16 and the halves large enough that Eigen takes its blocked
// GEMM path for both, whose depth blocking depends on the depth only — so a run gives the same
// bits on one thread and on two (tests/agents/test_nn_split.cpp checks this at the agents'
// sizes). Splitting dW's rows instead does NOT keep the bits (Eigen's row tiles and its
// vectorised row sums change with the row offset): it is not done.
// Without a scope (the default, and inside a TwoWay's own halves) everything runs on the caller.
#pragma once

#include <functional>

#include "docksim/agents/nn/tensor.h"

namespace docksim::nn {

// Runs half(0) and half(1), possibly at the same time, and returns when both are done.
class TwoWay {
 public:
  virtual ~TwoWay() = default;
  virtual void run(const std::function<void(int)>& half) = 0;
};

// The calling thread's runner while a SplitScope is alive on it, else null.
TwoWay* split_runner();

// Sets the calling thread's runner (null: no split) until the scope ends; scopes nest.
class SplitScope {
 public:
  explicit SplitScope(TwoWay* runner);
  ~SplitScope();
  SplitScope(const SplitScope&) = delete;
  SplitScope& operator=(const SplitScope&) = delete;

 private:
  TwoWay* previous_;
};

// runner.run(half), each half with no split of its own (a half runs on the calling thread).
void run_halves(TwoWay& runner, const std::function<void(int)>& half);

// Where to cut n columns (or rows) into two halves for a product of `work` multiply-adds: a
// multiple of 16 near n / 2, or 0 when the product is too small to gain from a second thread.
Index split_point(Index n, double work);

// part(start, size) over [0, n): as two halves cut at split_point(n, work) on the calling
// thread's runner when there is one and the work pays for it, else once over the whole range
// (then directly: no std::function, no allocation). What each part computes must depend only
// on its own range (columns, or elements).
template <class Part>
void in_halves(Index n, double work, const Part& part) {
  TwoWay* runner = split_runner();
  const Index h = runner ? split_point(n, work) : 0;
  if (h == 0) {
    part(Index{0}, n);
    return;
  }
  run_halves(*runner, [&](int i) { i == 0 ? part(Index{0}, h) : part(h, n - h); });
}

}  // namespace docksim::nn
