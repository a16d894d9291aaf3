// Seeded random transforms and initialisers: orthogonality and gain, bounds, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "docksim/agents/nn/init.h"
#include "docksim/agents/nn/random.h"

namespace docksim::nn {
namespace {

TEST(NnRandom, TransformsAreTheDocumentedFormulas) {
  // The generator is the standard's mt19937_64 (its 10000th output is fixed by [rand.predef]).
  Rng check;
  check.discard(9999);
  EXPECT_EQ(check(), 9981545732273789042ull);
  Rng a(123), b(123);
  EXPECT_EQ(uniform01(a), static_cast<double>(b() >> 11) * 0x1.0p-53);
  const double u1 = 1.0 - static_cast<double>(b() >> 11) * 0x1.0p-53;
  const double u2 = static_cast<double>(b() >> 11) * 0x1.0p-53;
  EXPECT_EQ(standard_normal(a), std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2));
}

TEST(NnRandom, MomentsOfUniformAndNormal) {
  Rng rng(5);
  const int n = 200000;
  double su = 0, su2 = 0, sn = 0, sn2 = 0, sn4 = 0;
  double umin = 1, umax = 0;
  for (int i = 0; i < n; ++i) {
    const double u = uniform01(rng), z = standard_normal(rng);
    su += u; su2 += u * u; sn += z; sn2 += z * z; sn4 += z * z * z * z;
    umin = std::min(umin, u); umax = std::max(umax, u);
  }
  EXPECT_GE(umin, 0.0);
  EXPECT_LT(umax, 1.0);
  // 5-sigma bands of the sample means.
  EXPECT_NEAR(su / n, 0.5, 5 * std::sqrt(1.0 / 12 / n));
  EXPECT_NEAR(su2 / n - 0.25, 1.0 / 12, 5e-3 / 4);
  EXPECT_NEAR(sn / n, 0.0, 5 / std::sqrt(double(n)));
  EXPECT_NEAR(sn2 / n, 1.0, 5 * std::sqrt(2.0 / n));
  EXPECT_NEAR(sn4 / n, 3.0, 5 * std::sqrt(96.0 / n));  // the tails are Gaussian too
}

TEST(NnInit, OrthogonalGivesGainSquaredIdentity) {
  for (auto [rows, cols] : {std::pair<Index, Index>{400, 300}, {300, 300}, {3, 100}, {1, 8}}) {
    SCOPED_TRACE(std::to_string(rows) + "x" + std::to_string(cols));
    for (double gain : {std::sqrt(2.0), 0.01, 1.0}) {
      Matrix W(rows, cols);
      Rng rng(42);
      orthogonal<float>(W, rng, gain);
      const Eigen::MatrixXd Wd = W.cast<double>();
      // Tall or square: orthonormal columns; wide: orthonormal rows.
      const Eigen::MatrixXd G = rows >= cols ? Eigen::MatrixXd(Wd.transpose() * Wd)
                                             : Eigen::MatrixXd(Wd * Wd.transpose());
      const Eigen::MatrixXd I = gain * gain * Eigen::MatrixXd::Identity(G.rows(), G.cols());
      EXPECT_LT((G - I).cwiseAbs().maxCoeff(), 2e-6 * gain * gain) << "gain " << gain;
    }
  }
}

TEST(NnInit, OrthogonalIsNotTheTrivialSolution) {
  // An identity matrix would pass the test above; a Haar-random Q has no dominant diagonal and
  // differs between seeds.
  Matrix A(50, 50), B(50, 50);
  Rng r1(1), r2(2);
  orthogonal<float>(A, r1);
  orthogonal<float>(B, r2);
  EXPECT_LT(A.diagonal().cwiseAbs().mean(), 0.3);
  EXPECT_GT((A - B).cwiseAbs().maxCoeff(), 0.1);
}

TEST(NnInit, SameSeedSameWeightsDifferentSeedDifferentWeights) {
  const MlpDef def{12, {400, 300, 200, 100}, 3, Activation::kReLU, Activation::kTanh};
  Mlp a(def), b(def), c(def);
  Rng ra(2024), rb(2024), rc(2025);
  init_orthogonal(a, ra);
  init_orthogonal(b, rb);
  init_orthogonal(c, rc);
  EXPECT_EQ(a.params(), b.params());  // bit-identical
  EXPECT_GT((a.params() - c.params()).cwiseAbs().maxCoeff(), 0.01f);
  for (auto init : {&init_xavier<float>, &init_pytorch_default<float>}) {
    Mlp x(def), y(def), z(def);
    Rng rx(7), ry(7), rz(8);
    init(x, rx);
    init(y, ry);
    init(z, rz);
    EXPECT_EQ(x.params(), y.params());
    EXPECT_NE(x.params(), z.params());
  }
}

TEST(NnInit, InitOrthogonalUsesHiddenAndOutputGains) {
  Mlp net(MlpDef{12, {64, 64}, 3});
  Rng rng(3);
  init_orthogonal(net, rng, kGainReLU, kGainPolicyOutput);
  for (Index l = 0; l < net.num_layers(); ++l) {
    const Eigen::MatrixXd W = net.layer(l).W().cast<double>();
    const double g = l + 1 == net.num_layers() ? kGainPolicyOutput : kGainReLU;
    const Eigen::MatrixXd G = W.rows() >= W.cols() ? Eigen::MatrixXd(W.transpose() * W)
                                                   : Eigen::MatrixXd(W * W.transpose());
    EXPECT_TRUE(G.isApprox(g * g * Eigen::MatrixXd::Identity(G.rows(), G.cols()), 1e-5)) << l;
    EXPECT_TRUE((net.layer(l).b().array() == 0.0f).all());
  }
}

TEST(NnInit, XavierAndPytorchDefaultBounds) {
  Mlp net(MlpDef{300, {400}, 200});
  Rng rng(9);
  init_xavier(net, rng);
  for (Index l = 0; l < 2; ++l) {
    const auto W = net.layer(l).W();
    const double limit = std::sqrt(6.0 / double(W.rows() + W.cols()));
    EXPECT_LE(W.cwiseAbs().maxCoeff(), limit);
    EXPECT_GT(W.cwiseAbs().maxCoeff(), 0.99 * limit);
    const double var = W.cast<double>().squaredNorm() / double(W.size());
    EXPECT_NEAR(var, limit * limit / 3, 0.02 * limit * limit / 3);  // U(-c, c) has variance c²/3
  }
  init_pytorch_default(net, rng);
  const double bound = 1.0 / std::sqrt(300.0);
  EXPECT_LE(net.layer(0).W().cwiseAbs().maxCoeff(), bound);
  EXPECT_GT(net.layer(0).W().cwiseAbs().maxCoeff(), 0.99 * bound);
  EXPECT_LE(net.layer(0).b().cwiseAbs().maxCoeff(), bound);
  EXPECT_GT(net.layer(0).b().cwiseAbs().maxCoeff(), 0.5 * bound);  // biases are drawn, not zero
}

}  // namespace
}  // namespace docksim::nn
