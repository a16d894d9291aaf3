#include "docksim/agents/nn/critic.h"

namespace docksim::nn {

template <typename T>
BasicQCritic<T>::BasicQCritic(Index obs_size, Index action_size, std::vector<Index> hidden_sizes,
                              Activation hidden_activation)
    : obs_size_(obs_size),
      action_size_(action_size),
      net_(MlpDef{obs_size + action_size, std::move(hidden_sizes), 1, hidden_activation,
                  Activation::kIdentity}) {}

template <typename T>
ConstRowMap<T> BasicQCritic<T>::forward(MatIn<T> obs, MatIn<T> actions) {
  DOCKSIM_NN_CHECK(obs.rows() == obs_size_ && actions.rows() == action_size_ &&
                       obs.cols() == actions.cols(),
                   "QCritic::forward: obs [obs_size, B] and actions [action_size, B]");
  const Index B = obs.cols();
  if (input_.cols() < B) input_.resize(obs_size_ + action_size_, B);
  MatMap<T> x(input_.data(), obs_size_ + action_size_, B);
  x.topRows(obs_size_) = obs;
  x.bottomRows(action_size_) = actions;
  net_.forward(x);
  return q();
}

template <typename T>
ConstStridedMatMap<T> BasicQCritic<T>::backward(bool want_action_grad, bool want_param_grads) {
  const auto dx = net_.backward_from_output_grad(want_action_grad, want_param_grads);
  if (!want_action_grad) return {dx.data(), 0, 0, Eigen::OuterStride<>(1)};
  return {dx.data() + obs_size_, action_size_, dx.cols(),
          Eigen::OuterStride<>(obs_size_ + action_size_)};
}

template <typename T>
ConstStridedMatMap<T> BasicQCritic<T>::backward(RowIn<T> dq, bool want_action_grad,
                                                bool want_param_grads) {
  DOCKSIM_NN_CHECK(dq.cols() == net_.batch(), "QCritic::backward: dq must be [1, B]");
  auto g = q_grad();
  if (dq.data() != g.data()) g = dq;
  return backward(want_action_grad, want_param_grads);
}

template class BasicQCritic<float>;
template class BasicQCritic<double>;

}  // namespace docksim::nn
