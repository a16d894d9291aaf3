#include "docksim/agents/nn/gaussian_policy.h"

#include <cmath>

namespace docksim::nn {

template <typename T>
void diag_gaussian_log_prob(MatIn<T> mean, VecIn<T> log_std, MatIn<T> actions, RowOut<T> logp) {
  DOCKSIM_NN_CHECK(mean.rows() == log_std.size() && actions.rows() == mean.rows() &&
                       actions.cols() == mean.cols() && logp.cols() == mean.cols(),
                   "diag_gaussian_log_prob shapes");
  const T c = static_cast<T>(kLogSqrt2Pi) * static_cast<T>(mean.rows()) + log_std.sum();
  for (Index j = 0; j < mean.cols(); ++j) {
    T sq = 0;
    for (Index i = 0; i < mean.rows(); ++i) {
      const T z = (actions(i, j) - mean(i, j)) * std::exp(-log_std(i));
      sq += z * z;
    }
    logp(j) = T(-0.5) * sq - c;
  }
}

template <typename T>
T diag_gaussian_entropy(VecIn<T> log_std) {
  return static_cast<T>(0.5 + kLogSqrt2Pi) * static_cast<T>(log_std.size()) + log_std.sum();
}

template <typename T>
void diag_gaussian_log_prob_backward(MatIn<T> mean, VecIn<T> log_std, MatIn<T> actions,
                                     RowIn<T> dlogp, MatOut<T> dmean, VecOut<T> dlog_std) {
  DOCKSIM_NN_CHECK(dmean.rows() == mean.rows() && dmean.cols() == mean.cols() &&
                       dlog_std.size() == log_std.size() && dlogp.cols() == mean.cols(),
                   "diag_gaussian_log_prob_backward shapes");
  dlog_std.setZero();
  for (Index j = 0; j < mean.cols(); ++j) {
    for (Index i = 0; i < mean.rows(); ++i) {
      const T inv_std = std::exp(-log_std(i));
      const T z = (actions(i, j) - mean(i, j)) * inv_std;
      dmean(i, j) = dlogp(j) * z * inv_std;
      dlog_std(i) += dlogp(j) * (z * z - T(1));
    }
  }
}

template <typename T>
BasicDiagGaussianPolicy<T>::BasicDiagGaussianPolicy(const MlpDef& mean_net, double log_std_init)
    : mean_net_(mean_net),
      log_std_(Vec<T>::Constant(mean_net.output_size, static_cast<T>(log_std_init))),
      log_std_grad_(Vec<T>::Zero(mean_net.output_size)) {
  DOCKSIM_NN_CHECK(mean_net.output_activation == Activation::kIdentity,
                   "DiagGaussianPolicy: the mean network needs an identity output");
}

template <typename T>
std::vector<ParamBlock<T>> BasicDiagGaussianPolicy<T>::param_blocks() {
  return {mean_net_.param_block(), {log_std_.data(), log_std_grad_.data(), log_std_.size()}};
}

template <typename T>
std::vector<TensorView<T>> BasicDiagGaussianPolicy<T>::tensors(const std::string& prefix) {
  auto out = mean_net_.tensors(prefix + "mean.");
  out.push_back({prefix + "log_std", log_std_.size(), 1, log_std_.data()});
  return out;
}

template <typename T>
ConstMatMap<T> BasicDiagGaussianPolicy<T>::forward(MatIn<T> obs) {
  batch_ = obs.cols();
  if (actions_.cols() < batch_) {
    actions_.resize(action_size(), batch_);
    logp_.resize(batch_);
    dlogp_.resize(batch_);
  }
  return mean_net_.forward(obs);
}

template <typename T>
ConstRowMap<T> BasicDiagGaussianPolicy<T>::log_prob(MatIn<T> actions) {
  DOCKSIM_NN_CHECK(batch_ > 0 && actions.rows() == action_size() && actions.cols() == batch_,
                   "DiagGaussianPolicy::log_prob: actions must match the last forward");
  MatMap<T> a(actions_.data(), action_size(), batch_);
  a = actions;
  RowMap<T> lp(logp_.data(), batch_);
  diag_gaussian_log_prob<T>(mean(), log_std_, a, lp);
  return {logp_.data(), batch_};
}

template <typename T>
void BasicDiagGaussianPolicy<T>::sample(Rng& rng, MatOut<T> actions) const {
  DOCKSIM_NN_CHECK(actions.rows() == action_size() && actions.cols() == batch_,
                   "DiagGaussianPolicy::sample: actions must match the last forward");
  fill_standard_normal<T>(actions, rng);
  const auto mu = mean();
  for (Index j = 0; j < batch_; ++j)
    for (Index i = 0; i < action_size(); ++i)
      actions(i, j) = mu(i, j) + std::exp(log_std_(i)) * actions(i, j);
}

template <typename T>
void BasicDiagGaussianPolicy<T>::backward(RowIn<T> dlogp, T dentropy) {
  DOCKSIM_NN_CHECK(dlogp.cols() == batch_, "DiagGaussianPolicy::backward: dlogp size");
  ConstMatMap<T> a(actions_.data(), action_size(), batch_);
  auto dmean = mean_net_.output_grad();
  diag_gaussian_log_prob_backward<T>(mean(), log_std_, a, dlogp, dmean, log_std_grad_);
  log_std_grad_.array() += dentropy;
  mean_net_.backward_from_output_grad(false, true);
}

#define DOCKSIM_NN_INSTANTIATE(T)                                                          \
  template void diag_gaussian_log_prob<T>(MatIn<T>, VecIn<T>, MatIn<T>, RowOut<T>);        \
  template T diag_gaussian_entropy<T>(VecIn<T>);                                           \
  template void diag_gaussian_log_prob_backward<T>(MatIn<T>, VecIn<T>, MatIn<T>, RowIn<T>, \
                                                   MatOut<T>, VecOut<T>);                  \
  template class BasicDiagGaussianPolicy<T>;
DOCKSIM_NN_INSTANTIATE(float)
DOCKSIM_NN_INSTANTIATE(double)
#undef DOCKSIM_NN_INSTANTIATE

}  // namespace docksim::nn
