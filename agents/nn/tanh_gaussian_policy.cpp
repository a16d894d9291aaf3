#include "docksim/agents/nn/tanh_gaussian_policy.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "docksim/agents/nn/gaussian_policy.h"

namespace docksim::nn {

template <typename T>
T softplus(T x) {
  return std::max(x, T(0)) + std::log1p(std::exp(-std::abs(x)));
}

template <typename T>
T log1m_tanh_sq(T u) {
  return T(2) * (static_cast<T>(std::numbers::ln2) - u - softplus<T>(T(-2) * u));
}

template <typename T>
T tanh_gaussian_log_prob_1d(T u, T mean, T log_std) {
  const T z = (u - mean) * std::exp(-log_std);
  return T(-0.5) * z * z - log_std - static_cast<T>(kLogSqrt2Pi) - log1m_tanh_sq<T>(u);
}

template <typename T>
BasicTanhGaussianPolicy<T>::BasicTanhGaussianPolicy(const MlpDef& trunk) : trunk_(trunk) {
  DOCKSIM_NN_CHECK(trunk.output_size % 2 == 0, "TanhGaussianPolicy: trunk output must be 2*A");
  DOCKSIM_NN_CHECK(trunk.output_activation == Activation::kIdentity,
                   "TanhGaussianPolicy: trunk needs an identity output");
}

template <typename T>
MlpDef BasicTanhGaussianPolicy<T>::trunk_def(Index obs_size, std::vector<Index> hidden_sizes,
                                             Index action_size) {
  return MlpDef{obs_size, std::move(hidden_sizes), 2 * action_size, Activation::kReLU,
                Activation::kIdentity};
}

template <typename T>
std::vector<TensorView<T>> BasicTanhGaussianPolicy<T>::tensors(const std::string& prefix) {
  return trunk_.tensors(prefix + "trunk.");
}

template <typename T>
void BasicTanhGaussianPolicy<T>::reserve(Index batch) {
  if (batch <= capacity_) return;
  const Index A = action_size();
  for (Mat<T>* m : {&eps_, &log_std_, &u_, &a_, &da_}) m->resize(A, batch);
  logp_.resize(batch);
  dlogp_.resize(batch);
  capacity_ = batch;
}

template <typename T>
ConstStridedMatMap<T> BasicTanhGaussianPolicy<T>::mean() const {
  return {trunk_.output().data(), action_size(), batch_, Eigen::OuterStride<>(2 * action_size())};
}

template <typename T>
void BasicTanhGaussianPolicy<T>::forward(MatIn<T> obs, MatIn<T> eps) {
  DOCKSIM_NN_CHECK(eps.rows() == action_size() && eps.cols() == obs.cols(),
                   "TanhGaussianPolicy::forward: eps must be [A, B]");
  reserve(obs.cols());
  batch_ = obs.cols();
  MatMap<T>(eps_.data(), action_size(), batch_) = eps;
  trunk_.forward(obs);
  finish_forward();
}

template <typename T>
void BasicTanhGaussianPolicy<T>::forward_sample(MatIn<T> obs, Rng& rng) {
  reserve(obs.cols());
  batch_ = obs.cols();
  MatMap<T> e(eps_.data(), action_size(), batch_);
  fill_standard_normal<T>(e, rng);
  trunk_.forward(obs);
  finish_forward();
}

template <typename T>
void BasicTanhGaussianPolicy<T>::forward_deterministic(MatIn<T> obs) {
  reserve(obs.cols());
  batch_ = obs.cols();
  MatMap<T>(eps_.data(), action_size(), batch_).setZero();
  trunk_.forward(obs);
  finish_forward();
}

template <typename T>
void BasicTanhGaussianPolicy<T>::finish_forward() {
  const Index A = action_size();
  const auto out = trunk_.output();
  const T lo = static_cast<T>(kLogStdMin), hi = static_cast<T>(kLogStdMax);
  const T c = static_cast<T>(kLogSqrt2Pi);
  for (Index j = 0; j < batch_; ++j) {
    T lp = 0;
    for (Index i = 0; i < A; ++i) {
      const T ls = std::clamp(out(A + i, j), lo, hi);
      const T e = eps_(i, j);
      const T u = out(i, j) + std::exp(ls) * e;
      log_std_(i, j) = ls;
      u_(i, j) = u;
      a_(i, j) = std::tanh(u);
      lp += T(-0.5) * e * e - ls - c - log1m_tanh_sq<T>(u);
    }
    logp_(j) = lp;
  }
}

template <typename T>
void BasicTanhGaussianPolicy<T>::backward(MatIn<T> da, RowIn<T> dlogp) {
  const Index A = action_size();
  DOCKSIM_NN_CHECK(batch_ > 0 && da.rows() == A && da.cols() == batch_ && dlogp.cols() == batch_,
                   "TanhGaussianPolicy::backward: gradients must match the last forward");
  const auto out = trunk_.output();
  auto g = trunk_.output_grad();  // [2A, B]
  const T lo = static_cast<T>(kLogStdMin), hi = static_cast<T>(kLogStdMax);
  for (Index j = 0; j < batch_; ++j) {
    for (Index i = 0; i < A; ++i) {
      const T u = u_(i, j);
      const T g_u = da(i, j) * std::exp(log1m_tanh_sq<T>(u)) + dlogp(j) * T(2) * a_(i, j);
      const T g_log_std = g_u * std::exp(log_std_(i, j)) * eps_(i, j) - dlogp(j);
      const T raw = out(A + i, j);
      g(i, j) = g_u;
      g(A + i, j) = (raw >= lo && raw <= hi) ? g_log_std : T(0);
    }
  }
  trunk_.backward_from_output_grad(false, true);
}

#define DOCKSIM_NN_INSTANTIATE(T)                      \
  template T softplus<T>(T);                           \
  template T log1m_tanh_sq<T>(T);                      \
  template T tanh_gaussian_log_prob_1d<T>(T, T, T);    \
  template class BasicTanhGaussianPolicy<T>;
DOCKSIM_NN_INSTANTIATE(float)
DOCKSIM_NN_INSTANTIATE(double)
#undef DOCKSIM_NN_INSTANTIATE

}  // namespace docksim::nn
