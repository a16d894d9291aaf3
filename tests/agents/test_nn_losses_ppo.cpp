// PPO losses: the clipped surrogate inside and outside the clip region, the value loss with
// and without clipping, and the whole policy loss through the Gaussian policy, each against
// the loss written out here and its central finite differences.
#include <gtest/gtest.h>

#include <cmath>

#include "grad_check.h"
#include "docksim/agents/nn/init.h"
#include "docksim/agents/nn/losses.h"
#include "nn_test_util.h"

namespace docksim::nn {
namespace {

using testing::check_gradient;
using testing::grad_ok;
using testing::random_mat;
using testing::relative_to_max;
using testing::Tol;

constexpr double kTol = Tol<double>::tol;
constexpr double kClip = 0.2;

double surrogate(const RowVec<double>& logp, const RowVec<double>& old, const RowVec<double>& adv) {
  double s = 0;
  for (Index j = 0; j < logp.cols(); ++j) {
    const double r = std::exp(logp(j) - old(j));
    s += std::min(r * adv(j), std::clamp(r, 1 - kClip, 1 + kClip) * adv(j));
  }
  return -s / static_cast<double>(logp.cols());
}

TEST(NnPpoLosses, ClippedSurrogateInsideAndOutsideTheClipRegion) {
  // (ratio, advantage) pairs covering every case, all at least 0.05 away from 1 ± ε.
  const double cases[][3] = {  // r, A, 1 = in the clip region (zero gradient)
      {1.05, 1.3, 0}, {0.93, -0.7, 0},   // inside [1-ε, 1+ε]
      {1.5, 2.0, 1},  {0.6, -1.1, 1},    // clipped: A > 0, r > 1+ε; A < 0, r < 1-ε
      {1.6, -0.8, 0}, {0.5, 0.9, 0},     // outside the range but the unclipped term is smaller
      {1.0, 0.4, 0},  {1.3, 0.0, 0}};    // r = 1; A = 0
  const Index B = 8;
  RowVec<double> logp = random_mat<double>(1, B, 1, -3, 0), old(B), adv(B), dlogp(B);
  for (Index j = 0; j < B; ++j) {
    old(j) = logp(j) - std::log(cases[j][0]);
    adv(j) = cases[j][1];
  }
  auto loss = [&] { return surrogate(logp, old, adv); };
  PpoClipStats stats;
  const double L = ppo_clip_loss<double>(logp, old, adv, kClip, dlogp, &stats);
  EXPECT_NEAR(L, loss(), 1e-15);
  EXPECT_TRUE(grad_ok(check_gradient<double>(loss, logp.data(), dlogp.data(), B), kTol));
  for (Index j = 0; j < B; ++j) {
    if (cases[j][2] == 1 || cases[j][1] == 0.0)
      EXPECT_EQ(dlogp(j), 0.0) << j;
    else
      EXPECT_NEAR(dlogp(j), -cases[j][0] * cases[j][1] / B, 1e-15) << j;  // -r A / B
  }
  EXPECT_DOUBLE_EQ(stats.clip_fraction, 5.0 / 8.0);  // |r - 1| > 0.2: 1.5, 0.6, 1.6, 0.5, 1.3
  double kl = 0;
  for (const auto& c : cases) kl += (c[0] - 1) - std::log(c[0]);
  EXPECT_NEAR(stats.approx_kl, kl / B, 1e-15);
}

TEST(NnPpoLosses, ValueLossUnclippedAndClipped) {
  const double c = 0.5;
  // v, R, v_old: inside the clip range; clipped larger & |v - v_old| > c (zero gradient);
  // unclipped larger & |v - v_old| > c.
  const double cases[][3] = {{1.0, 2.0, 0.8}, {2.0, 0.0, 0.9}, {3.0, 0.5, 4.0}, {0.0, 1.0, 1.0}};
  const Index B = 4;
  RowVec<double> v(B), R(B), v_old(B), dv(B);
  for (Index j = 0; j < B; ++j) v(j) = cases[j][0], R(j) = cases[j][1], v_old(j) = cases[j][2];
  auto unclipped = [&] { return (v - R).squaredNorm() / B; };
  auto clipped = [&] {
    double s = 0;
    for (Index j = 0; j < B; ++j) {
      const double vc = v_old(j) + std::clamp(v(j) - v_old(j), -c, c);
      s += std::max(std::pow(v(j) - R(j), 2), std::pow(vc - R(j), 2));
    }
    return s / B;
  };
  EXPECT_NEAR(value_loss<double>(v, R, RowVec<double>(), 0.0, dv), unclipped(), 1e-15);
  EXPECT_TRUE(grad_ok(check_gradient<double>(unclipped, v.data(), dv.data(), B), kTol));
  EXPECT_NEAR(value_loss<double>(v, R, v_old, c, dv), clipped(), 1e-15);
  EXPECT_TRUE(grad_ok(check_gradient<double>(clipped, v.data(), dv.data(), B), kTol));
  EXPECT_NE(dv(0), 0.0);
  EXPECT_NE(dv(1), 0.0);  // v - v_old = 1.1 > c, but (v - R)² = 4 > (v^c - R)² = 1.96
  EXPECT_EQ(dv(2), 0.0);  // (v^c - R)² = 9 > (v - R)² = 6.25, and v^c is constant
  EXPECT_NE(dv(3), 0.0);
  // scale multiplies value and gradient (CleanRL's 0.5, SB3's vf_coef).
  RowVec<double> dv2(B);
  EXPECT_NEAR(value_loss<double>(v, R, v_old, c, dv2, 0.5), 0.5 * clipped(), 1e-15);
  EXPECT_TRUE(dv2.isApprox(0.5 * dv));
}

TEST(NnPpoLosses, ValueNetworkLoss) {
  BasicMlp<double> vnet(MlpDef{5, {7, 6}, 1});
  Rng rng(2);
  init_orthogonal(vnet, rng, kGainReLU, kGainValueOutput);
  const Mat<double> s = random_mat<double>(5, 6, 3, -2, 2);
  const RowVec<double> R = random_mat<double>(1, 6, 4);
  // v_old = V(s) + offsets, some beyond the clip range, so both branches occur.
  RowVec<double> v_old = ConstRowMap<double>(vnet.forward(s).data(), 6);
  v_old += (RowVec<double>(6) << 0.1, -0.9, 0.7, -0.05, 1.2, -0.3).finished();
  const double c = 0.2;
  auto loss = [&] {
    const RowVec<double> v = ConstRowMap<double>(vnet.forward(s).data(), 6);
    double sum = 0;
    for (Index j = 0; j < 6; ++j) {
      const double vc = v_old(j) + std::clamp(v(j) - v_old(j), -c, c);
      sum += std::max(std::pow(v(j) - R(j), 2), std::pow(vc - R(j), 2));
    }
    return 0.5 * sum / 6;
  };
  EXPECT_NEAR(value_net_loss<double>(vnet, s, R, v_old, c, 0.5), loss(), 1e-14);
  const Vec<double> g = vnet.grads();
  EXPECT_TRUE(grad_ok(check_gradient<double>(loss, vnet.params().data(), g.data(), g.size()), kTol));
}

struct PpoSetup {
  BasicDiagGaussianPolicy<double> pi{MlpDef{4, {8, 6}, 2}, -0.5};
  Mat<double> s = random_mat<double>(4, 8, 5, -2, 2), a = random_mat<double>(2, 8, 6, -1.5, 1.5);
  RowVec<double> adv = random_mat<double>(1, 8, 7, -2, 2), old = RowVec<double>(8);
  PpoSetup() {
    Rng rng(8);
    init_orthogonal(pi.mean_net(), rng, kGainReLU, kGainPolicyOutput * 50);
    pi.log_std() << -0.5, 0.1;
    // Ratios at the current parameters: spread in and out of [0.8, 1.2], away from the edges.
    pi.forward(s);
    const RowVec<double> logp = pi.log_prob(a);
    const double r[8] = {0.5, 0.7, 0.9, 1.0, 1.1, 1.35, 1.6, 0.95};
    for (Index j = 0; j < 8; ++j) old(j) = logp(j) - std::log(r[j]);
  }
};

TEST(NnPpoLosses, PolicyLossThroughTheGaussianPolicy) {
  PpoSetup S;
  const double ent_coef = 0.05;
  auto loss = [&] {
    S.pi.forward(S.s);
    const RowVec<double> logp = S.pi.log_prob(S.a);
    return surrogate(logp, S.old, S.adv) - ent_coef * S.pi.entropy();
  };
  const PpoPolicyLoss L = ppo_policy_loss<double>(S.pi, S.s, S.a, S.old, S.adv, kClip, ent_coef);
  EXPECT_NEAR(L.total, loss(), 1e-14);
  EXPECT_NEAR(L.total, L.surrogate - ent_coef * L.entropy, 1e-15);
  EXPECT_GT(L.stats.clip_fraction, 0.0);
  EXPECT_LT(L.stats.clip_fraction, 1.0);
  const Vec<double> g_net = S.pi.mean_net().grads(), g_ls = S.pi.log_std_grad();
  EXPECT_TRUE(grad_ok(check_gradient<double>(loss, S.pi.mean_net().params().data(), g_net.data(),
                                             g_net.size()), kTol));
  EXPECT_TRUE(grad_ok(check_gradient<double>(loss, S.pi.log_std().data(), g_ls.data(), 2), kTol));
}

TEST(NnPpoLosses, PolicyLossFloatMatchesDouble) {
  PpoSetup S;
  BasicDiagGaussianPolicy<float> pf(S.pi.mean_net().def(), 0.0);
  pf.mean_net().params() = S.pi.mean_net().params().cast<float>();
  pf.log_std() = S.pi.log_std().cast<float>();
  const auto Ld = ppo_policy_loss<double>(S.pi, S.s, S.a, S.old, S.adv, kClip, 0.01);
  const auto Lf = ppo_policy_loss<float>(pf, S.s.cast<float>(), S.a.cast<float>(), S.old.cast<float>(),
                                         S.adv.cast<float>(), kClip, 0.01);
  EXPECT_NEAR(Lf.total, Ld.total, 1e-5);
  EXPECT_LT(relative_to_max(pf.mean_net().grads(), S.pi.mean_net().grads()), 1e-4);
  EXPECT_LT(relative_to_max(pf.log_std_grad(), S.pi.log_std_grad()), 1e-4);
}

}  // namespace
}  // namespace docksim::nn
