// The large products on two threads (nn/split.h) give the bits of one thread: an MLP's forward
// pass, its backward pass (input and parameter gradients), an Adam step and a Polyak update, at
// the agents' sizes (the paper's [400, 300, 200, 100] on the planar and 6-DOF tasks' inputs, TD3's
// and SAC's batches) and at awkward ones (odd widths and batches, a batch just over the split threshold).
#include <gtest/gtest.h>

#include <cstring>
#include <thread>

#include "docksim/agents/nn/adam.h"
#include "docksim/agents/nn/init.h"
#include "docksim/agents/nn/mlp.h"
#include "docksim/agents/nn/polyak.h"
#include "docksim/agents/nn/split.h"
#include "nn_test_util.h"

namespace docksim::nn {
namespace {

// Half 1 on a thread of its own, half 0 on the caller; counts the splits.
struct ThreadHalves : TwoWay {
  int runs = 0;
  void run(const std::function<void(int)>& half) override {
    ++runs;
    std::thread other([&] { half(1); });
    half(0);
    other.join();
  }
};

template <class A, class B>
bool same_bits(const A& a, const B& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(float) * static_cast<std::size_t>(a.size())) == 0;
}

struct Pass {
  Matrix y, dx;
  Vector grads, params_after_adam, target_after_polyak;
};

// Forward, backward (input and parameter gradients) and one Adam step of a fresh network.
Pass pass(const MlpDef& def, const Matrix& x, const Matrix& dy, TwoWay* halves) {
  Mlp net(def);
  Rng rng(7);
  init_pytorch_default(net, rng);
  Adam adam({1e-3}, {net.param_block()});
  const SplitScope scope(halves);
  Pass p;
  p.y = net.forward(x);
  p.dx = net.backward(dy, /*want_input_grad=*/true, /*want_param_grads=*/true);
  p.grads = net.grads();
  adam.step();
  p.params_after_adam = net.params();
  Mlp target(def);
  target.params() = testing::random_mat<float>(net.num_params(), 1, 3);
  polyak_update(net, target, 0.005);
  p.target_after_polyak = target.params();
  return p;
}

TEST(NnSplit, TwoThreadsGiveTheBitsOfOne) {
  struct Case {
    Index in;
    std::vector<Index> hidden;
    Index out;
    Index batch;
  };
  const std::vector<Case> cases = {
      {12, {400, 300, 200, 100}, 1, 100},   // a TD3 critic, planar task
      {12, {400, 300, 200, 100}, 1, 256},   // a SAC critic
      {9, {400, 300, 200, 100}, 6, 256},    // the SAC policy's trunk
      {9, {400, 300, 200, 100}, 3, 100},    // the TD3 actor
      {17, {400, 300, 200, 100}, 1, 256},   // a critic on the 6-DOF task (12 + 5)
      {12, {400, 300, 200, 100}, 1, 64},    // the authors' SAC batch
      {12, {400, 300, 200, 100}, 1, 128},   // the authors' TD3 batch
      {11, {257, 131, 77}, 5, 255},         // odd widths and batch
      {12, {400, 300}, 1, 1000},
      {12, {32, 32}, 3, 64},                // below the threshold: no split
  };
  int split_cases = 0;
  for (const Case& c : cases) {
    const MlpDef def{c.in, c.hidden, c.out};
    const Matrix x = testing::random_mat<float>(c.in, c.batch, 1, -3, 3);
    const Matrix dy = testing::random_mat<float>(c.out, c.batch, 2);
    ThreadHalves halves;
    const Pass one = pass(def, x, dy, nullptr);
    const Pass two = pass(def, x, dy, &halves);
    SCOPED_TRACE("in " + std::to_string(c.in) + ", batch " + std::to_string(c.batch) + ", first hidden " +
                 std::to_string(c.hidden[0]) + ", splits " + std::to_string(halves.runs));
    EXPECT_TRUE(same_bits(one.y, two.y));
    EXPECT_TRUE(same_bits(one.dx, two.dx));
    EXPECT_TRUE(same_bits(one.grads, two.grads));
    EXPECT_TRUE(same_bits(one.params_after_adam, two.params_after_adam));
    EXPECT_TRUE(same_bits(one.target_after_polyak, two.target_after_polyak));
    split_cases += halves.runs > 0;
  }
  // The comparison means something only if the large cases did split (and the small one not).
  EXPECT_EQ(split_cases, static_cast<int>(cases.size()) - 1);
}

TEST(NnSplit, SplitPointsAreMultiplesOfSixteenAndSmallProductsStayWhole) {
  EXPECT_EQ(split_point(256, 1e7), 128);
  EXPECT_EQ(split_point(100, 1e7), 48);
  EXPECT_EQ(split_point(255, 1e7), 112);
  EXPECT_EQ(split_point(63, 1e7), 0);    // too few columns or rows
  EXPECT_EQ(split_point(256, 1000), 0);  // too little work to pay for the hand-over
}

TEST(NnSplit, ScopesNestAndRestore) {
  ThreadHalves a, b;
  EXPECT_EQ(split_runner(), nullptr);
  {
    const SplitScope outer(&a);
    EXPECT_EQ(split_runner(), &a);
    {
      const SplitScope inner(&b);
      EXPECT_EQ(split_runner(), &b);
      const SplitScope none(nullptr);
      EXPECT_EQ(split_runner(), nullptr);
    }
    EXPECT_EQ(split_runner(), &a);
  }
  EXPECT_EQ(split_runner(), nullptr);
}

}  // namespace
}  // namespace docksim::nn
