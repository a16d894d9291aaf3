// TD3 and SAC losses: each composite's value against the loss written out here from forward
// passes only, and its gradient against central finite differences of that loss.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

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
constexpr Index kObs = 4, kAct = 2, kB = 8;

BasicQCritic<double> make_critic(std::uint64_t seed) {
  BasicQCritic<double> q(kObs, kAct, {8, 6});
  Rng rng(seed);
  init_orthogonal(q.net(), rng, kGainReLU, 1.0);
  fill_uniform<double>(q.net().layer(0).b(), rng, -0.2, 0.2);
  return q;
}

// Checks d(loss)/d(params of net) against net's current gradient.
template <typename Net>
::testing::AssertionResult grads_match_fd(Net& net, const std::function<double()>& loss) {
  const Vec<double> g = net.grads();
  return grad_ok(check_gradient<double>(loss, net.params().data(), g.data(), g.size()), kTol);
}

TEST(NnTd3Losses, CriticMseLoss) {
  auto q = make_critic(1);
  const Mat<double> s = random_mat<double>(kObs, kB, 2), a = random_mat<double>(kAct, kB, 3);
  const RowVec<double> y = random_mat<double>(1, kB, 4, -2, 2);
  auto loss = [&] { return (q.forward(s, a) - y).squaredNorm() / kB; };
  const double L = critic_loss<double>(q, s, a, y);
  EXPECT_NEAR(L, loss(), 1e-14);
  EXPECT_TRUE(grads_match_fd(q.net(), loss));
  // The scale (SB3's SAC uses 0.5) multiplies value and gradient.
  const Vec<double> g1 = q.net().grads();
  EXPECT_NEAR(critic_loss<double>(q, s, a, y, 0.5), 0.5 * L, 1e-14);
  EXPECT_TRUE(q.net().grads().isApprox(0.5 * g1));
}

TEST(NnTd3Losses, ActorLossFlowsThroughTheCriticIntoTheActor) {
  BasicMlp<double> actor(MlpDef{kObs, {7, 5}, kAct, Activation::kReLU, Activation::kTanh});
  Rng rng(5);
  init_orthogonal(actor, rng, kGainReLU, 1.0);
  auto q = make_critic(6);
  const Mat<double> s = random_mat<double>(kObs, kB, 7, -2, 2);
  auto loss = [&] { return -q.forward(s, actor.forward(s)).mean(); };
  q.net().grads().setConstant(7.0);  // sentinel: the actor loss must not touch the critic
  const double L = td3_actor_loss<double>(actor, q, s);
  EXPECT_NEAR(L, loss(), 1e-14);
  EXPECT_TRUE(grads_match_fd(actor, loss));
  EXPECT_TRUE((q.net().grads().array() == 7.0).all());
}

TEST(NnTd3Losses, ActorLossFloatMatchesDouble) {
  const MlpDef adef{12, {64, 48}, 3, Activation::kReLU, Activation::kTanh};
  Mlp af(adef);
  BasicMlp<double> ad(adef);
  QCritic qf(12, 3, {64, 48});
  BasicQCritic<double> qd(12, 3, {64, 48});
  Rng rng(8);
  init_orthogonal(af, rng);
  init_orthogonal(qf.net(), rng);
  ad.params() = af.params().cast<double>();
  qd.net().params() = qf.net().params().cast<double>();
  const Matrix s = random_mat<float>(12, 32, 9, -2, 2);
  EXPECT_NEAR(td3_actor_loss<float>(af, qf, s), td3_actor_loss<double>(ad, qd, s.cast<double>()), 1e-5);
  EXPECT_LT(relative_to_max(af.grads(), ad.grads()), 1e-5);
}

// SAC: log π written out from the trunk outputs: log N(u; μ, σ) - log(1 - tanh²u), the
// correction as log(sech²u) = -2 log cosh u, which double evaluates without the cancellation
// of 1 - tanh²u (|u| reaches ~9 here) and which differs in form from the library's
// 2 (log 2 - u - softplus(-2u)).
double direct_log_prob(const BasicTanhGaussianPolicy<double>& pi, Index j) {
  const auto out = pi.trunk().output();
  const Index A = pi.action_size();
  double lp = 0;
  for (Index i = 0; i < A; ++i) {
    const double mu = out(i, j), ls = std::clamp(out(A + i, j), -20.0, 2.0);
    const double e = pi.noise()(i, j), u = mu + std::exp(ls) * e;
    lp += -0.5 * e * e - ls - 0.5 * std::log(2 * std::numbers::pi) + 2 * std::log(std::cosh(u));
  }
  return lp;
}

struct SacSetup {
  BasicTanhGaussianPolicy<double> pi{BasicTanhGaussianPolicy<double>::trunk_def(kObs, {8, 6}, kAct)};
  BasicQCritic<double> q1 = make_critic(11), q2 = make_critic(12);
  Mat<double> s = random_mat<double>(kObs, kB, 13, -2, 2);
  Mat<double> eps = Mat<double>(kAct, kB);
  SacSetup() {
    Rng rng(14);
    init_orthogonal(pi.trunk(), rng, kGainReLU, 1.0);
    fill_standard_normal<double>(eps, rng);
  }
};

TEST(NnSacLosses, CriticLossWithSoftTarget) {
  SacSetup S;
  BasicQCritic<double> q1_target = make_critic(15), q2_target = make_critic(16);
  const Mat<double> a = random_mat<double>(kAct, kB, 17), s_next = random_mat<double>(kObs, kB, 18);
  const RowVec<double> r = random_mat<double>(1, kB, 19);
  RowVec<double> done = RowVec<double>::Zero(kB);
  done(2) = 1.0;
  const double gamma = 0.99, alpha = 0.2;
  // y = r + γ (1 - d) (min Q'(s', a') - α log π(a'|s')), a' ~ π(·|s'): a constant for the critics.
  S.pi.forward(s_next, S.eps);
  const Mat<double> a_next = S.pi.action();
  const RowVec<double> lp_next = S.pi.log_prob();
  const RowVec<double> q_next = q1_target.forward(s_next, a_next).cwiseMin(q2_target.forward(s_next, a_next));
  const RowVec<double> y = r.array() + gamma * (1.0 - done.array()) * (q_next.array() - alpha * lp_next.array());
  auto loss = [&] {
    return 0.5 * ((S.q1.forward(S.s, a) - y).squaredNorm() + (S.q2.forward(S.s, a) - y).squaredNorm()) / kB;
  };
  const double L = critic_loss<double>(S.q1, S.s, a, y, 0.5) + critic_loss<double>(S.q2, S.s, a, y, 0.5);
  EXPECT_NEAR(L, loss(), 1e-14);
  EXPECT_TRUE(grads_match_fd(S.q1.net(), loss));
  EXPECT_TRUE(grads_match_fd(S.q2.net(), loss));
}

TEST(NnSacLosses, ActorLossReparameterisedThroughTheMinimumCritic) {
  SacSetup S;
  const double alpha = 0.7;  // large enough that the log π path matters as much as Q's
  auto loss = [&] {
    S.pi.forward(S.s, S.eps);
    const RowVec<double> Q1 = S.q1.forward(S.s, S.pi.action()), Q2 = S.q2.forward(S.s, S.pi.action());
    double sum = 0;
    for (Index j = 0; j < kB; ++j) sum += alpha * direct_log_prob(S.pi, j) - std::min(Q1(j), Q2(j));
    return sum / kB;
  };
  // Both branches of the minimum must occur, or the routing is not tested.
  loss();
  const RowVec<double> Q1 = S.q1.q(), Q2 = S.q2.q();
  const Index q1_smaller = (Q1.array() < Q2.array()).count();
  ASSERT_GT(q1_smaller, 0);
  ASSERT_LT(q1_smaller, kB);
  S.q1.net().grads().setConstant(3.0);
  S.q2.net().grads().setConstant(3.0);
  const double L = sac_actor_loss<double>(S.pi, S.q1, S.q2, S.s, S.eps, alpha);
  EXPECT_NEAR(L, loss(), 1e-12);
  EXPECT_TRUE(grads_match_fd(S.pi.trunk(), loss));
  EXPECT_TRUE((S.q1.net().grads().array() == 3.0).all());
  EXPECT_TRUE((S.q2.net().grads().array() == 3.0).all());
}

// SAC's update runs the policy on s once, for the temperature step, and the actor step reuses
// that pass: the loss and every gradient must be the ones of a fresh pass, bit for bit.
TEST(NnSacLosses, ActorLossAfterTheForwardPassEqualsAFreshPass) {
  SacSetup fresh, reused;
  const double L1 = sac_actor_loss<double>(fresh.pi, fresh.q1, fresh.q2, fresh.s, fresh.eps, 0.3);
  reused.pi.forward(reused.s, reused.eps);
  const double L2 = sac_actor_loss_after_forward<double>(reused.pi, reused.q1, reused.q2, reused.s, 0.3);
  EXPECT_EQ(L1, L2);
  EXPECT_TRUE((fresh.pi.trunk().grads().array() == reused.pi.trunk().grads().array()).all());
  EXPECT_TRUE((fresh.pi.log_prob().array() == reused.pi.log_prob().array()).all());
  EXPECT_NE(fresh.pi.trunk().grads().norm(), 0.0);
}

TEST(NnSacLosses, ActorLossIncludingAClampedLogStdHead) {
  SacSetup S;
  S.pi.trunk().layer(2).b()(kAct) = 4.0;  // raw log σ of action 0 clamped at 2 for all samples
  auto loss = [&] {
    S.pi.forward(S.s, S.eps);
    const RowVec<double> Q1 = S.q1.forward(S.s, S.pi.action()), Q2 = S.q2.forward(S.s, S.pi.action());
    double sum = 0;
    for (Index j = 0; j < kB; ++j) sum += 0.2 * direct_log_prob(S.pi, j) - std::min(Q1(j), Q2(j));
    return sum / kB;
  };
  sac_actor_loss<double>(S.pi, S.q1, S.q2, S.s, S.eps, 0.2);
  EXPECT_TRUE(grads_match_fd(S.pi.trunk(), loss));
  EXPECT_EQ(S.pi.trunk().layer(2).db()(kAct), 0.0);
}

TEST(NnSacLosses, ActorLossFloatMatchesDouble) {
  const MlpDef def = TanhGaussianPolicy::trunk_def(12, {64, 64}, 3);
  TanhGaussianPolicy pf(def);
  BasicTanhGaussianPolicy<double> pd(def);
  QCritic q1f(12, 3, {64, 64}), q2f(12, 3, {64, 64});
  BasicQCritic<double> q1d(12, 3, {64, 64}), q2d(12, 3, {64, 64});
  Rng rng(20);
  init_orthogonal(pf.trunk(), rng);
  init_orthogonal(q1f.net(), rng);
  init_orthogonal(q2f.net(), rng);
  pd.trunk().params() = pf.trunk().params().cast<double>();
  q1d.net().params() = q1f.net().params().cast<double>();
  q2d.net().params() = q2f.net().params().cast<double>();
  const Matrix s = random_mat<float>(12, 32, 21, -2, 2);
  Matrix eps(3, 32);
  fill_standard_normal<float>(eps, rng);
  const double Lf = sac_actor_loss<float>(pf, q1f, q2f, s, eps, 0.1);
  const double Ld = sac_actor_loss<double>(pd, q1d, q2d, s.cast<double>(), eps.cast<double>(), 0.1);
  EXPECT_NEAR(Lf, Ld, 1e-5 * std::max(1.0, std::abs(Ld)));
  EXPECT_LT(relative_to_max(pf.trunk().grads(), pd.trunk().grads()), 1e-5);
}

TEST(NnSacLosses, TemperatureLoss) {
  const RowVec<double> logp = random_mat<double>(1, kB, 22, -3, 1);
  const double target = -2.0;  // -dim(A)
  Vec<double> log_alpha(1);
  log_alpha << 0.3;
  double dla = 0;
  auto loss = [&] { return -(log_alpha(0) * (logp.array() + target)).mean(); };
  const double L = sac_temperature_loss<double>(log_alpha(0), logp, target, dla);
  EXPECT_NEAR(L, loss(), 1e-15);
  EXPECT_TRUE(grad_ok(check_gradient<double>(loss, log_alpha.data(), &dla, 1), kTol));
  // Entropy below target (log π + target > 0 on average) → gradient descent raises α.
  const RowVec<double> confident = RowVec<double>::Constant(kB, 3.0);
  sac_temperature_loss<double>(0.0, confident, target, dla);
  EXPECT_LT(dla, 0.0);
  const RowVec<double> spread = RowVec<double>::Constant(kB, -5.0);
  sac_temperature_loss<double>(0.0, spread, target, dla);
  EXPECT_GT(dla, 0.0);
}

}  // namespace
}  // namespace docksim::nn
