// Adam, gradient-norm clipping and Polyak averaging.
#include <gtest/gtest.h>

#include <cmath>

#include "docksim/agents/nn/adam.h"
#include "docksim/agents/nn/grad_clip.h"
#include "docksim/agents/nn/polyak.h"
#include "docksim/agents/nn/serialize.h"

namespace docksim::nn {
namespace {

// f(x) = ½ Σ a_i (x_i - c_i)², ∇f = a ⊙ (x - c), curvatures spanning 1e-2 .. 1e2.
struct Quadratic {
  Vector a, c;
  void grad(const Vector& x, Vector& g) const { g = a.cwiseProduct(x - c); }
};

TEST(NnAdam, ConvergesToTheMinimumOfAQuadratic) {
  Quadratic q{Vector(4), Vector(4)};
  q.a << 0.01f, 1.0f, 10.0f, 100.0f;
  q.c << 1.5f, -2.0f, 0.25f, 3.0f;
  Vector x = Vector::Zero(4), g = Vector::Zero(4);
  Adam adam(AdamDef{.lr = 0.05}, {{x.data(), g.data(), 4}});
  for (int t = 0; t < 3000; ++t) {
    q.grad(x, g);
    adam.step();
    if (t == 1500) adam.set_lr(0.005);  // Adam's fixed step size needs a smaller lr to settle
  }
  EXPECT_EQ(adam.step_count(), 3000);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(x(i), q.c(i), 1e-3) << i;
}

TEST(NnAdam, StepsMatchTheFormulaIncludingBiasCorrection) {
  // Three steps against a double implementation of the update written out here; the first
  // step is lr·sign(g) (the bias correction cancels (1-β1) and sqrt(1-β2)).
  const AdamDef def{.lr = 1e-2, .beta1 = 0.9, .beta2 = 0.999, .eps = 1e-8};
  Vector x(3), g(3);
  x << 0.5f, -1.0f, 2.0f;
  Eigen::Vector3d xd = x.cast<double>(), m = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
  Adam adam(def, {{x.data(), g.data(), 3}});
  const double gs[3][3] = {{0.3, -4.0, 1e-3}, {0.1, -3.0, 2e-3}, {-0.2, 1.0, 0.5}};
  for (int t = 1; t <= 3; ++t) {
    for (int i = 0; i < 3; ++i) g(i) = static_cast<float>(gs[t - 1][i]);
    adam.step();
    const Eigen::Vector3d gd = g.cast<double>();
    m = def.beta1 * m + (1 - def.beta1) * gd;
    v = def.beta2 * v + (1 - def.beta2) * gd.cwiseProduct(gd);
    const Eigen::Vector3d mh = m / (1 - std::pow(def.beta1, t)), vh = v / (1 - std::pow(def.beta2, t));
    const Eigen::Vector3d step = def.lr * mh.cwiseQuotient((vh.cwiseSqrt().array() + def.eps).matrix());
    if (t == 1) {
      EXPECT_NEAR(step(0), def.lr, 1e-9);
      EXPECT_NEAR(step(1), -def.lr, 1e-9);
    }
    xd -= step;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(x(i), xd(i), 2e-6) << "t=" << t << " i=" << i;
  }
}

TEST(NnAdam, StateRoundTripContinuesIdentically) {
  // g = sin(x) elementwise (scalar std::sin: GCC 12 warns falsely inside Eigen's AVX-512 sin).
  auto set_grad = [](const Vector& x, Vector& g, double phase) {
    for (Index i = 0; i < x.size(); ++i) g(i) = static_cast<float>(std::sin(x(i) + phase));
  };
  Vector x1 = Vector::LinSpaced(5, -1, 1), g1 = Vector::Zero(5);
  Adam a1(AdamDef{}, {{x1.data(), g1.data(), 5}});
  for (int t = 0; t < 4; ++t) { set_grad(x1, g1, 0.0); a1.step(); }
  // Checkpoint a1's state into a second optimiser over a copy of the parameters; a third
  // starts from the same parameters without the state.
  Vector x2 = x1, g2 = Vector::Zero(5), x3 = x1, g3 = Vector::Zero(5);
  Adam a2(AdamDef{}, {{x2.data(), g2.data(), 5}});
  Adam a3(AdamDef{}, {{x3.data(), g3.data(), 5}});
  load_tensors(save_tensors(a1.state_tensors("opt.")), a2.state_tensors("opt."));
  a2.set_step_count(a1.step_count());
  set_grad(x1, g1, 1.0);
  g2 = g1;
  g3 = g1;
  a1.step();
  a2.step();
  a3.step();
  EXPECT_EQ(x1, x2);  // bit-identical continuation
  EXPECT_GT((x1 - x3).cwiseAbs().maxCoeff(), 1e-4f);
}

TEST(NnGradClip, CapsTheGlobalNormExactlyAndKeepsTheDirection) {
  Vector p1 = Vector::Zero(3), g1(3), p2 = Vector::Zero(2), g2(2);
  g1 << 3.0f, -4.0f, 12.0f;  // |g1| = 13
  g2 << 0.0f, 84.0f;         // |(g1, g2)| = sqrt(169 + 7056) = 85
  const std::vector<ParamBlock<float>> blocks{{p1.data(), g1.data(), 3}, {p2.data(), g2.data(), 2}};
  const Vector before1 = g1, before2 = g2;
  EXPECT_DOUBLE_EQ(global_grad_norm(blocks), 85.0);
  EXPECT_DOUBLE_EQ(clip_grad_norm(blocks, 0.5), 85.0);  // returns the norm before clipping
  EXPECT_NEAR(global_grad_norm(blocks), 0.5, 0.5 * 1e-7);
  EXPECT_TRUE(g1.isApprox(before1 * (0.5f / 85.0f), 1e-6f));
  EXPECT_TRUE(g2.isApprox(before2 * (0.5f / 85.0f), 1e-6f));
  // Below the cap nothing changes, bit for bit.
  const Vector small1 = g1, small2 = g2;
  clip_grad_norm(blocks, 1.0);
  EXPECT_EQ(g1, small1);
  EXPECT_EQ(g2, small2);
  EXPECT_THROW(clip_grad_norm(blocks, 0.0), std::invalid_argument);
}

TEST(NnPolyak, SoftUpdateFormula) {
  Mlp source(MlpDef{2, {3}, 1}), target(MlpDef{2, {3}, 1});
  source.params().setLinSpaced(-1.0f, 1.0f);
  target.params().setConstant(2.0f);
  const Vector t0 = target.params();
  polyak_update(source, target, 0.005);
  EXPECT_TRUE(target.params().isApprox(0.995f * t0 + 0.005f * source.params(), 1e-7f));
  polyak_update(source, target, 0.0);
  EXPECT_TRUE(target.params().isApprox(0.995f * t0 + 0.005f * source.params(), 1e-7f));
  polyak_update(source, target, 1.0);
  EXPECT_EQ(target.params(), source.params());
  Mlp other(MlpDef{2, {4}, 1});
  EXPECT_THROW(polyak_update(source, other, 0.5), std::invalid_argument);
}

}  // namespace
}  // namespace docksim::nn
