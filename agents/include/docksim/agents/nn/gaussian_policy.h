// docksim nn — diagonal Gaussian policy with a state-independent log σ (PPO, as SB3/CleanRL):
//   π(a|s) = N(a; μ(s), diag(σ²)),   μ = MLP(s) (identity output),   σ = exp(log_std)
//   log π(a|s) = Σ_i [ -z_i²/2 - log σ_i - log √(2π) ],   z_i = (a_i - μ_i) / σ_i
//   H = Σ_i [ 1/2 + log √(2π) + log σ_i ]            (the same for every state)
// Gradients:
//   ∂log π/∂μ_i = z_i / σ_i,   ∂log π/∂log σ_i = z_i² - 1,   ∂H/∂log σ_i = 1.
#pragma once

#include <string>
#include <vector>

#include "docksim/agents/nn/mlp.h"
#include "docksim/agents/nn/random.h"
#include "docksim/agents/nn/tensor.h"

namespace docksim::nn {

inline constexpr double kLogSqrt2Pi = 0.91893853320467274178;  // log √(2π)

// logp [1, B] of actions [A, B] under N(mean [A, B], diag(exp(log_std [A])²)).
template <typename T>
void diag_gaussian_log_prob(MatIn<T> mean, VecIn<T> log_std, MatIn<T> actions, RowOut<T> logp);
// Entropy of one sample's distribution.
template <typename T>
T diag_gaussian_entropy(VecIn<T> log_std);
// From dL/dlogp [1, B]: dmean [A, B] = dL/dμ and dlog_std [A] = dL/dlog σ (summed over the batch).
template <typename T>
void diag_gaussian_log_prob_backward(MatIn<T> mean, VecIn<T> log_std, MatIn<T> actions,
                                     RowIn<T> dlogp, MatOut<T> dmean, VecOut<T> dlog_std);

template <typename T>
class BasicDiagGaussianPolicy {
 public:
  // mean_net must have the identity output activation (checked). log σ starts at
  // log_std_init in every action dimension (SB3 default 0).
  explicit BasicDiagGaussianPolicy(const MlpDef& mean_net, double log_std_init = 0.0);

  Index obs_size() const { return mean_net_.input_size(); }
  Index action_size() const { return mean_net_.output_size(); }
  BasicMlp<T>& mean_net() { return mean_net_; }
  Vec<T>& log_std() { return log_std_; }
  const Vec<T>& log_std() const { return log_std_; }
  Vec<T>& log_std_grad() { return log_std_grad_; }
  // {mean network, log σ}: what the optimiser and the gradient clipping see.
  std::vector<ParamBlock<T>> param_blocks();
  // "<prefix>mean.layers.<i>.{weight,bias}" and "<prefix>log_std" [A, 1].
  std::vector<TensorView<T>> tensors(const std::string& prefix = "");

  // μ(s) [A, B] for obs [obs_size, B].
  ConstMatMap<T> forward(MatIn<T> obs);
  ConstMatMap<T> mean() const { return mean_net_.output(); }
  // log π(a|s) [1, B] for the states of the last forward; remembers the actions for backward.
  ConstRowMap<T> log_prob(MatIn<T> actions);
  T entropy() const { return diag_gaussian_entropy<T>(log_std_); }
  // actions [A, B] = μ + σ ⊙ ε with ε ~ N(0, I) drawn column by column from rng.
  void sample(Rng& rng, MatOut<T> actions) const;
  // From dL/dlogp [1, B] of the last log_prob call and dL/dH (H the per-sample entropy, e.g.
  // -ent_coef for a loss term -ent_coef·mean(H)): sets mean_net().grads() and log_std_grad().
  void backward(RowIn<T> dlogp, T dentropy);
  // Scratch [1, B] the caller may fill before backward(log_prob_grad_buffer(), ...).
  RowMap<T> log_prob_grad_buffer() { return {dlogp_.data(), batch_}; }

 private:
  BasicMlp<T> mean_net_;
  Vec<T> log_std_;
  Vec<T> log_std_grad_;
  Mat<T> actions_;  // [A, capacity]
  RowVec<T> logp_;  // [1, capacity]
  RowVec<T> dlogp_;  // [1, capacity]
  Index batch_ = 0;
};

using DiagGaussianPolicy = BasicDiagGaussianPolicy<float>;

}  // namespace docksim::nn
