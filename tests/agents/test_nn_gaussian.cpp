// Diagonal Gaussian policies: PPO's (state-independent log σ) and SAC's tanh-squashed one.
// Log-probabilities against direct float64 formulas, the tanh correction's stability and
// normalisation, and every gradient against finite differences (grad_check.h).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "grad_check.h"
#include "nn_test_util.h"
#include "docksim/agents/nn/gaussian_policy.h"
#include "docksim/agents/nn/init.h"
#include "docksim/agents/nn/tanh_gaussian_policy.h"

namespace docksim::nn {
namespace {

using testing::check_gradient;
using testing::random_mat;
using testing::relative_to_max;
using testing::grad_ok;
using testing::Tol;
using testing::weighted_sum;


// log N(x; μ, σ) in double, written out.
double log_normal(double x, double mu, double sigma) {
  return -0.5 * std::pow((x - mu) / sigma, 2) - std::log(sigma) - 0.5 * std::log(2 * std::numbers::pi);
}

template <typename T>
class NnGaussian : public ::testing::Test {};
using Scalars = ::testing::Types<double, float>;
TYPED_TEST_SUITE(NnGaussian, Scalars);

TEST(NnDiagGaussian, LogProbAndEntropyMatchDirectFormulas) {
  const Mat<double> mean = random_mat<double>(3, 4, 1), act = random_mat<double>(3, 4, 2, -2, 2);
  Vec<double> log_std(3);
  log_std << -0.5, 0.0, 0.7;
  RowVec<double> lp(4);
  diag_gaussian_log_prob<double>(mean, log_std, act, lp);
  for (Index j = 0; j < 4; ++j) {
    double expect = 0;
    for (Index i = 0; i < 3; ++i) expect += log_normal(act(i, j), mean(i, j), std::exp(log_std(i)));
    EXPECT_NEAR(lp(j), expect, 1e-13);
  }
  const double H = 3 * 0.5 * (1 + std::log(2 * std::numbers::pi)) + log_std.sum();
  EXPECT_NEAR(diag_gaussian_entropy<double>(log_std), H, 1e-14);
}

TYPED_TEST(NnGaussian, DiagLogProbBackwardMatchesFiniteDifferences) {
  using T = TypeParam;
  Mat<T> mean = random_mat<T>(3, 5, 3);
  const Mat<T> act = random_mat<T>(3, 5, 4, -2, 2);
  const RowVec<T> c = random_mat<T>(1, 5, 5);  // L = Σ_j c_j log π_j
  Vec<T> log_std(3);
  log_std << T(-0.3), T(0.2), T(0.5);
  auto loss = [&] {
    RowVec<T> lp(5);
    diag_gaussian_log_prob<T>(mean, log_std, act, lp);
    return weighted_sum(c, lp);
  };
  Mat<T> dmean(3, 5);
  Vec<T> dls(3);
  diag_gaussian_log_prob_backward<T>(mean, log_std, act, c, dmean, dls);
  EXPECT_TRUE(grad_ok(check_gradient<T>(loss, mean.data(), dmean.data(), mean.size()), Tol<T>::tol));
  EXPECT_TRUE(grad_ok(check_gradient<T>(loss, log_std.data(), dls.data(), 3), Tol<T>::tol));
}

TEST(NnDiagGaussian, PolicyBackwardThroughMeanNetAndLogStd) {
  // L = Σ_j c_j log π(a_j|s_j) + k·H, w.r.t. every mean-network parameter and log σ.
  BasicDiagGaussianPolicy<double> pi(MlpDef{4, {6, 5}, 2}, -0.4);
  Rng rng(6);
  init_orthogonal(pi.mean_net(), rng, kGainReLU, 1.0);
  pi.log_std() << -0.4, 0.3;
  const Mat<double> obs = random_mat<double>(4, 6, 7), act = random_mat<double>(2, 6, 8, -2, 2);
  const RowVec<double> c = random_mat<double>(1, 6, 9);
  const double k = -0.37;
  auto loss = [&] {
    pi.forward(obs);
    return weighted_sum(c, pi.log_prob(act)) + k * pi.entropy();
  };
  loss();
  pi.backward(c, k);
  const Vec<double> g_net = pi.mean_net().grads(), g_ls = pi.log_std_grad();
  EXPECT_TRUE(grad_ok(check_gradient<double>(loss, pi.mean_net().params().data(), g_net.data(),
                                             g_net.size()), Tol<double>::tol));
  EXPECT_TRUE(grad_ok(check_gradient<double>(loss, pi.log_std().data(), g_ls.data(), 2),
                      Tol<double>::tol));
  // The entropy term alone: ∂H/∂log σ_i = 1.
  pi.forward(obs);
  pi.log_prob(act);
  pi.backward(RowVec<double>::Zero(6), 1.0);
  EXPECT_TRUE(pi.log_std_grad().isApprox(Vec<double>::Ones(2)));
  EXPECT_TRUE(pi.mean_net().grads().isZero());
}

TEST(NnDiagGaussian, SamplesHaveTheMeanAndStd) {
  DiagGaussianPolicy pi(MlpDef{1, {}, 2}, 0.0);
  pi.mean_net().layer(0).b() << 0.5f, -1.0f;  // μ = b for a zero weight
  pi.log_std() << std::log(0.2f), std::log(1.5f);
  const Index n = 40000;
  pi.forward(Matrix::Zero(1, n));
  Matrix a(2, n);
  Rng rng(10);
  pi.sample(rng, a);
  const Eigen::Vector2d m = a.cast<double>().rowwise().mean();
  const Eigen::Vector2d s = ((a.cast<double>().colwise() - m).array().square().rowwise().sum() / n).sqrt();
  EXPECT_NEAR(m(0), 0.5, 5 * 0.2 / std::sqrt(double(n)));
  EXPECT_NEAR(m(1), -1.0, 5 * 1.5 / std::sqrt(double(n)));
  EXPECT_NEAR(s(0), 0.2, 0.2 * 5 / std::sqrt(2.0 * n));
  EXPECT_NEAR(s(1), 1.5, 1.5 * 5 / std::sqrt(2.0 * n));
}

TEST(NnTanhCorrection, StableFormMatchesDirectFormulaAndStaysFinite) {
  for (double u = -6.0; u <= 6.0; u += 0.37) {
    const double direct = std::log(1.0 - std::tanh(u) * std::tanh(u));
    EXPECT_NEAR(log1m_tanh_sq(u), direct, 1e-10 * std::max(1.0, std::abs(direct))) << u;
    EXPECT_NEAR(log1m_tanh_sq(static_cast<float>(u)), direct, 2e-6 * std::max(1.0, std::abs(direct))) << u;
  }
  // Where tanh(u) rounds to ±1 the direct form is -inf; the stable one is 2 log 2 - 2|u| + o(1).
  for (double u : {20.0, -50.0, 400.0}) {
    EXPECT_TRUE(std::isinf(std::log(1.0 - std::tanh(u) * std::tanh(u))));
    EXPECT_NEAR(log1m_tanh_sq(u), 2 * std::numbers::ln2 - 2 * std::abs(u), 1e-12 * std::abs(u));
    EXPECT_TRUE(std::isfinite(log1m_tanh_sq(static_cast<float>(u))));
  }
  EXPECT_NEAR(softplus(-800.0), 0.0, 1e-300);
  EXPECT_EQ(softplus(800.0), 800.0);
}

TEST(NnTanhCorrection, SquashedDensityIntegratesToOne) {
  // ∫_{-1}^{1} p(a) da with p(a) = exp(log π) at u = atanh(a): only the correct Jacobian
  // -log(1 - tanh²u) makes this 1 (without it the integral is E[1 - tanh²u] < 1).
  for (auto [mu, log_std] : {std::pair{0.3, std::log(0.5)}, {-1.2, std::log(0.8)}, {1.0, std::log(1.0)}}) {
    const int n = 400000;
    double sum = 0, sum_wrong = 0;
    for (int k = 0; k < n; ++k) {
      const double a = -1.0 + (k + 0.5) * (2.0 / n);  // midpoint rule
      const double u = std::atanh(a);
      sum += std::exp(tanh_gaussian_log_prob_1d(u, mu, log_std));
      sum_wrong += std::exp(log_normal(u, mu, std::exp(log_std)));
    }
    EXPECT_NEAR(sum * 2.0 / n, 1.0, 1e-4) << "mu " << mu;
    EXPECT_LT(sum_wrong * 2.0 / n, 0.9) << "mu " << mu;
  }
}

TEST(NnTanhGaussian, LogProbMatchesDirectFloat64Formula) {
  TanhGaussianPolicy pi(TanhGaussianPolicy::trunk_def(5, {16}, 3));
  Rng rng(11);
  init_orthogonal(pi.trunk(), rng, kGainReLU, 1.0);
  const Matrix obs = random_mat<float>(5, 8, 12, -2, 2);
  pi.forward_sample(obs, rng);
  const auto out = pi.trunk().output();
  for (Index j = 0; j < 8; ++j) {
    double expect = 0;
    for (Index i = 0; i < 3; ++i) {
      const double mu = out(i, j), ls = std::clamp(double(out(3 + i, j)), -20.0, 2.0);
      const double u = mu + std::exp(ls) * double(pi.noise()(i, j));
      EXPECT_EQ(pi.mean()(i, j), out(i, j));  // rows 0..A-1 of the trunk output
      EXPECT_NEAR(pi.action()(i, j), std::tanh(u), 1e-6);
      expect += log_normal(u, mu, std::exp(ls)) - std::log(1 - std::tanh(u) * std::tanh(u));
    }
    EXPECT_NEAR(pi.log_prob()(j), expect, 2e-5 * std::max(1.0, std::abs(expect))) << j;
  }
  pi.forward_deterministic(obs);
  for (Index j = 0; j < 8; ++j)
    for (Index i = 0; i < 3; ++i) EXPECT_EQ(pi.action()(i, j), std::tanh(out(i, j)));
}

// L = Σ C ⊙ a + Σ_j c_j log π_j through the reparameterised sample, w.r.t. the trunk.
template <typename T>
void check_tanh_gaussian_backward(BasicTanhGaussianPolicy<T>& pi, const Mat<T>& obs,
                                  const Mat<T>& eps) {
  const Index A = pi.action_size(), B = obs.cols();
  const Mat<T> C = random_mat<T>(A, B, 13);
  const RowVec<T> c = random_mat<T>(1, B, 14);
  auto loss = [&] {
    pi.forward(obs, eps);
    return weighted_sum(C, pi.action()) + weighted_sum(c, pi.log_prob());
  };
  loss();
  pi.backward(C, c);
  const Vec<T> g = pi.trunk().grads();
  EXPECT_TRUE(grad_ok(check_gradient<T>(loss, pi.trunk().params().data(), g.data(), g.size()),
                      Tol<T>::tol));
}

TYPED_TEST(NnGaussian, TanhGaussianBackwardMatchesFiniteDifferences) {
  using T = TypeParam;
  const Activation hidden = std::is_same_v<T, double> ? Activation::kReLU : Activation::kTanh;
  BasicTanhGaussianPolicy<T> pi(MlpDef{4, {8, 6}, 4, hidden, Activation::kIdentity});
  Rng rng(15);
  init_orthogonal(pi.trunk(), rng, kGainReLU, 1.0);
  const Mat<T> obs = random_mat<T>(4, 6, 16, -2, 2);
  Mat<T> eps(2, 6);
  fill_standard_normal<T>(eps, rng);
  check_tanh_gaussian_backward(pi, obs, eps);
}

TEST(NnTanhGaussian, BackwardFloatMatchesDouble) {
  const MlpDef def = TanhGaussianPolicy::trunk_def(9, {64, 64}, 3);
  TanhGaussianPolicy f(def);
  BasicTanhGaussianPolicy<double> d(def);
  Rng rng(24);
  init_orthogonal(f.trunk(), rng);
  d.trunk().params() = f.trunk().params().cast<double>();
  const Matrix obs = random_mat<float>(9, 32, 25, -2, 2), C = random_mat<float>(3, 32, 26);
  const RowVector c = random_mat<float>(1, 32, 27);
  Matrix eps(3, 32);
  fill_standard_normal<float>(eps, rng);
  f.forward(obs, eps);
  d.forward(obs.cast<double>(), eps.cast<double>());
  EXPECT_LT(relative_to_max(f.log_prob(), d.log_prob()), 1e-5);
  f.backward(C, c);
  d.backward(C.cast<double>(), c.cast<double>());
  EXPECT_LT(relative_to_max(f.trunk().grads(), d.trunk().grads()), 1e-5);
}

TEST(NnTanhGaussian, ClampedLogStdGetsNoGradientAndFiniteDifferencesAgree) {
  BasicTanhGaussianPolicy<double> pi(MlpDef{3, {5}, 4});
  Rng rng(17);
  init_orthogonal(pi.trunk(), rng, kGainReLU, 0.1);
  auto& last = pi.trunk().layer(1);
  last.b()(2) = 5.0;    // raw log σ of action 0 far above 2: clamped for every sample
  last.b()(3) = -25.0;  // action 1 below -20
  const Mat<double> obs = random_mat<double>(3, 5, 18);
  Mat<double> eps(2, 5);
  fill_standard_normal<double>(eps, rng);
  check_tanh_gaussian_backward(pi, obs, eps);  // FD sees a flat loss there too
  pi.forward(obs, eps);
  EXPECT_TRUE((pi.log_std().row(0).array() == 2.0).all());
  EXPECT_TRUE((pi.log_std().row(1).array() == -20.0).all());
  pi.backward(random_mat<double>(2, 5, 19), random_mat<double>(1, 5, 20));
  EXPECT_TRUE(last.dW().bottomRows(2).isZero(0.0));
  EXPECT_EQ(last.db()(2), 0.0);
  EXPECT_EQ(last.db()(3), 0.0);
  EXPECT_NE(last.db()(0), 0.0);  // the mean rows still learn
}

}  // namespace
}  // namespace docksim::nn
