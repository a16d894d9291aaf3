// Linear, activations and Mlp: forward values, layout, workspaces, and every backward pass
// against central finite differences (grad_check.h), in double (tight) and float (loose).
#include <gtest/gtest.h>

#include "grad_check.h"
#include "nn_test_util.h"
#include "docksim/agents/nn/init.h"
#include "docksim/agents/nn/linear.h"
#include "docksim/agents/nn/mlp.h"

namespace docksim::nn {
namespace {

using testing::check_gradient;
using testing::random_mat;
using testing::relative_to_max;
using testing::grad_ok;
using testing::Tol;
using testing::weighted_sum;


template <typename T>
class NnLayers : public ::testing::Test {};
using Scalars = ::testing::Types<double, float>;
TYPED_TEST_SUITE(NnLayers, Scalars);

TEST(NnLayout, ForwardMatchesHandComputedNetwork) {
  // 2 -> 2 (ReLU) -> 1 (tanh); samples are columns, W_l is [out, in] column-major in params().
  BasicMlp<double> net(MlpDef{2, {2}, 1, Activation::kReLU, Activation::kTanh});
  ASSERT_EQ(net.num_params(), 2 * 2 + 2 + 1 * 2 + 1);
  net.layer(0).W() << 1.0, -2.0, 0.5, 3.0;  // rows: [1 -2], [0.5 3]
  net.layer(0).b() << 0.1, -0.2;
  net.layer(1).W() << 0.7, -0.4;
  net.layer(1).b() << 0.05;
  EXPECT_EQ(net.params()(1), 0.5);  // column-major: W(1,0) is the second stored value
  Mat<double> X(2, 2);
  X << 1.0, -1.0,
       0.5, 2.0;                    // sample 0 = (1, 0.5), sample 1 = (-1, 2)
  const auto Y = net.forward(X);
  ASSERT_EQ(Y.rows(), 1);
  ASSERT_EQ(Y.cols(), 2);
  const double h00 = std::max(0.0, 1.0 * 1.0 - 2.0 * 0.5 + 0.1), h01 = std::max(0.0, 0.5 * 1.0 + 3.0 * 0.5 - 0.2);
  const double h10 = std::max(0.0, -1.0 - 4.0 + 0.1), h11 = std::max(0.0, -0.5 + 6.0 - 0.2);
  EXPECT_NEAR(Y(0, 0), std::tanh(0.7 * h00 - 0.4 * h01 + 0.05), 1e-15);
  EXPECT_NEAR(Y(0, 1), std::tanh(0.7 * h10 - 0.4 * h11 + 0.05), 1e-15);
}

TYPED_TEST(NnLayers, LinearBackwardMatchesFiniteDifferences) {
  using T = TypeParam;
  const Index in = 5, out = 4, B = 3;
  Vec<T> p = random_mat<T>(BasicLinear<T>::num_params(in, out), 1, 1);
  Vec<T> g = Vec<T>::Zero(p.size());
  BasicLinear<T> lin(in, out, p.data(), g.data());
  Mat<T> X = random_mat<T>(in, B, 2), C = random_mat<T>(out, B, 3), Y(out, B), dX(in, B);
  auto loss = [&] { lin.forward(X, Y); return weighted_sum(C, Y); };  // dL/dY = C
  loss();
  lin.backward_params(X, C);
  lin.backward_input(C, dX);
  EXPECT_TRUE(grad_ok(check_gradient<T>(loss, p.data(), g.data(), p.size()), Tol<T>::tol));
  EXPECT_TRUE(grad_ok(check_gradient<T>(loss, X.data(), dX.data(), X.size()), Tol<T>::tol));
}

TYPED_TEST(NnLayers, ActivationsBackwardMatchFiniteDifferences) {
  using T = TypeParam;
  // Inputs kept at |z| >= 0.1 so no ReLU kink lies within h of any of them.
  Mat<T> Z = random_mat<T>(6, 4, 4, 0.1, 2.0);
  const Mat<T> sign = random_mat<T>(6, 4, 5);
  for (Index i = 0; i < Z.size(); ++i) if (sign(i) < 0) Z(i) = -Z(i);
  const Mat<T> C = random_mat<T>(6, 4, 6);
  for (Activation act : {Activation::kReLU, Activation::kTanh, Activation::kIdentity}) {
    SCOPED_TRACE(to_string(act));
    auto loss = [&] { Mat<T> A = Z; activation_forward<T>(act, A); return weighted_sum(C, A); };
    Mat<T> A = Z;
    activation_forward<T>(act, A);
    Mat<T> dZ = C;
    activation_backward<T>(act, A, dZ);
    EXPECT_TRUE(grad_ok(check_gradient<T>(loss, Z.data(), dZ.data(), Z.size()), Tol<T>::tol));
  }
}

TEST(NnLayers, ReluHasZeroGradientForNegativeInputsAndTanhIsBounded) {
  Mat<double> Z(1, 4);
  Z << -1.0, 0.0, 2.0, -0.0;
  Mat<double> A = Z;
  activation_forward<double>(Activation::kReLU, A);
  EXPECT_EQ(A(0, 0), 0.0);
  EXPECT_EQ(A(0, 2), 2.0);
  Mat<double> d = Mat<double>::Ones(1, 4);
  activation_backward<double>(Activation::kReLU, A, d);
  EXPECT_EQ(d(0, 0), 0.0);
  EXPECT_EQ(d(0, 1), 0.0);  // f'(0) = 0, as PyTorch
  EXPECT_EQ(d(0, 2), 1.0);
  Mat<float> big = Mat<float>::Constant(1, 2, 50.0f);
  big(0, 1) = -50.0f;
  activation_forward<float>(Activation::kTanh, big);
  EXPECT_EQ(big(0, 0), 1.0f);
  EXPECT_EQ(big(0, 1), -1.0f);
}

// Mlp w.r.t. all parameters and the input. double uses ReLU hidden layers (the production
// activation; kinks are measure-zero at h = 1e-6); float uses tanh so h = 1e-3 crosses none.
TYPED_TEST(NnLayers, MlpBackwardMatchesFiniteDifferences) {
  using T = TypeParam;
  const Activation hidden = std::is_same_v<T, double> ? Activation::kReLU : Activation::kTanh;
  for (Activation out_act : {Activation::kIdentity, Activation::kTanh}) {
    SCOPED_TRACE(to_string(out_act));
    BasicMlp<T> net(MlpDef{5, {7, 6}, 3, hidden, out_act});
    Rng rng(7);
    init_orthogonal(net, rng, kGainReLU, 1.0);
    fill_uniform<T>(net.layer(0).b(), rng, -0.3, 0.3);  // non-zero biases so db is exercised
    fill_uniform<T>(net.layer(2).b(), rng, -0.3, 0.3);
    Mat<T> X = random_mat<T>(5, 4, 8), C = random_mat<T>(3, 4, 9);
    auto loss = [&] { return weighted_sum(C, net.forward(X)); };
    loss();
    const Mat<T> dX = net.backward(C, true, true);
    const Vec<T> grads = net.grads();
    EXPECT_TRUE(grad_ok(check_gradient<T>(loss, net.params().data(), grads.data(), net.num_params()),
                        Tol<T>::tol));
    EXPECT_TRUE(grad_ok(check_gradient<T>(loss, X.data(), dX.data(), X.size()), Tol<T>::tol));
  }
}

TEST(NnLayers, MlpFloatMatchesDouble) {
  // The float instantiation against the (finite-difference-checked) double one, same weights.
  const MlpDef def{12, {64, 48, 32}, 3, Activation::kReLU, Activation::kTanh};
  Mlp f(def);
  BasicMlp<double> d(def);
  Rng rng(21);
  init_orthogonal(f, rng);
  d.params() = f.params().cast<double>();
  const Matrix X = random_mat<float>(12, 40, 22, -3, 3), C = random_mat<float>(3, 40, 23);
  f.forward(X);
  d.forward(X.cast<double>());
  EXPECT_LT(relative_to_max(f.output(), d.output()), 1e-5);
  const Matrix dXf = f.backward(C, true, true);
  const Mat<double> dXd = d.backward(C.cast<double>(), true, true);
  EXPECT_LT(relative_to_max(f.grads(), d.grads()), 1e-5);
  EXPECT_LT(relative_to_max(dXf, dXd), 1e-5);
}

TEST(NnGradCheck, DetectsAWrongGradient) {
  // The checker itself: a 1% error in one component, or a gradient that skips the tanh
  // derivative, must fail.
  BasicMlp<double> net(MlpDef{3, {4}, 2, Activation::kTanh, Activation::kTanh});
  Rng rng(11);
  init_xavier(net, rng);
  const Mat<double> X = random_mat<double>(3, 5, 12), C = random_mat<double>(2, 5, 13);
  auto loss = [&] { return weighted_sum(C, net.forward(X)); };
  loss();
  net.backward(C);
  Vec<double> g = net.grads();
  EXPECT_TRUE(grad_ok(check_gradient<double>(loss, net.params().data(), g.data(), g.size()), 1e-6));
  g(3) *= 1.01;
  EXPECT_FALSE(grad_ok(check_gradient<double>(loss, net.params().data(), g.data(), g.size()), 1e-6));
  BasicMlp<double> wrong(MlpDef{3, {4}, 2, Activation::kIdentity, Activation::kIdentity});
  wrong.params() = net.params();
  wrong.forward(X);
  wrong.backward(C);
  EXPECT_FALSE(grad_ok(check_gradient<double>(loss, net.params().data(), wrong.grads().data(),
                                              g.size()), 2e-2));
}

TEST(NnLayers, BackwardWithoutParamGradsLeavesThemAndStillGivesInputGrad) {
  BasicMlp<double> net(MlpDef{3, {4}, 2});
  Rng rng(14);
  init_xavier(net, rng);
  const Mat<double> X = random_mat<double>(3, 5, 15), C = random_mat<double>(2, 5, 16);
  net.forward(X);
  const Mat<double> dX_full = net.backward(C, true, true);
  net.grads().setConstant(42.0);
  net.forward(X);
  const Mat<double> dX_only = net.backward(C, true, false);
  EXPECT_TRUE((net.grads().array() == 42.0).all());
  EXPECT_TRUE(dX_only.isApprox(dX_full, 1e-15));
  EXPECT_GT(dX_full.norm(), 0.0);
}

TEST(NnLayers, WorkspacesAreReusedForEqualAndSmallerBatches) {
  Mlp net(MlpDef{4, {8, 8}, 2});
  const Matrix X = random_mat<float>(4, 32, 17);
  const float* out32 = net.forward(X).data();
  const float* out32b = net.forward(X).data();
  const float* out5 = net.forward(X.leftCols(5)).data();
  EXPECT_EQ(out32, out32b);
  EXPECT_EQ(out32, out5);
  EXPECT_EQ(net.batch(), 5);
  EXPECT_EQ(net.output().cols(), 5);
}

TEST(NnLayers, ShapeErrorsAreCaught) {
  Mlp net(MlpDef{4, {8}, 2});
  EXPECT_THROW(net.backward(Matrix::Zero(2, 3)), std::invalid_argument);  // before forward
  EXPECT_THROW(net.forward(Matrix::Zero(5, 3)), std::invalid_argument);
  net.forward(Matrix::Zero(4, 3));
  EXPECT_THROW(net.backward(Matrix::Zero(2, 4)), std::invalid_argument);
  EXPECT_THROW(net.backward(Matrix::Zero(3, 3)), std::invalid_argument);
  EXPECT_THROW(Mlp(MlpDef{0, {8}, 2}), std::invalid_argument);
}

TEST(NnLayers, CopiesAreIndependentAndAssignmentKeepsStorage) {
  Mlp a(MlpDef{3, {5}, 2});
  Rng rng(18);
  init_xavier(a, rng);
  Mlp b = a;
  EXPECT_EQ(b.params(), a.params());
  EXPECT_NE(b.params().data(), a.params().data());
  b.params()(0) += 1.0f;
  EXPECT_NE(b.params()(0), a.params()(0));
  const float* storage = b.params().data();
  b = a;  // same shape: the target's storage (held by its optimiser) must not move
  EXPECT_EQ(b.params().data(), storage);
  EXPECT_EQ(b.params(), a.params());
  const Matrix X = random_mat<float>(3, 4, 19);
  EXPECT_TRUE(Matrix(b.forward(X)).isApprox(Matrix(a.forward(X))));  // layers bound to own storage
  Mlp moved = std::move(b);
  EXPECT_TRUE(Matrix(moved.forward(X)).isApprox(Matrix(a.forward(X))));
}

}  // namespace
}  // namespace docksim::nn
