// docksim nn — state-action value network Q(s, a) = MLP([s; a]) with one identity output
// (TD3 and SAC critics, as SB3's ContinuousCritic). The input is packed [obs; action] per column.
// Backward gives the critic's parameter gradient and/or dL/da, the path through which the
// TD3 and SAC actor losses reach the actor.
#pragma once

#include <string>
#include <vector>

#include "docksim/agents/nn/mlp.h"
#include "docksim/agents/nn/tensor.h"

namespace docksim::nn {

template <typename T>
class BasicQCritic {
 public:
  BasicQCritic(Index obs_size, Index action_size, std::vector<Index> hidden_sizes,
               Activation hidden_activation = Activation::kReLU);

  Index obs_size() const { return obs_size_; }
  Index action_size() const { return action_size_; }
  BasicMlp<T>& net() { return net_; }
  const BasicMlp<T>& net() const { return net_; }
  ParamBlock<T> param_block() { return net_.param_block(); }
  // "<prefix>layers.<i>.{weight,bias}".
  std::vector<TensorView<T>> tensors(const std::string& prefix = "") { return net_.tensors(prefix); }

  // Q [1, B] for obs [obs_size, B] and actions [action_size, B].
  ConstRowMap<T> forward(MatIn<T> obs, MatIn<T> actions);
  ConstRowMap<T> q() const { return {net_.output().data(), net_.batch()}; }
  Index batch() const { return net_.batch(); }

  // Buffer for dL/dQ [1, B] of the last forward.
  RowMap<T> q_grad() { return {net_.output_grad().data(), net_.batch()}; }
  // Backward from q_grad() (or from dq). Sets net().grads() when want_param_grads; returns
  // dL/da [action_size, B] when want_action_grad (else an empty view).
  ConstStridedMatMap<T> backward(bool want_action_grad, bool want_param_grads = true);
  ConstStridedMatMap<T> backward(RowIn<T> dq, bool want_action_grad, bool want_param_grads = true);

 private:
  Index obs_size_;
  Index action_size_;
  BasicMlp<T> net_;
  Mat<T> input_;  // [obs_size + action_size, capacity]
};

using QCritic = BasicQCritic<float>;

}  // namespace docksim::nn
