// docksim nn — tanh-squashed diagonal Gaussian policy with state-dependent σ (SAC, as SB3):
//   [μ; ℓ] = MLP(s)  (trunk with 2A identity outputs: rows 0..A-1 mean, A..2A-1 raw log σ)
//   log σ = clamp(ℓ, -20, 2),   u = μ + σ ⊙ ε  (ε ~ N(0, I), the reparameterisation),   a = tanh(u)
//   log π(a|s) = Σ_i [ -ε_i²/2 - log σ_i - log √(2π) - log(1 - tanh²(u_i)) ]
// with the tanh correction in the stable form log(1 - tanh²u) = 2 (log 2 - u - softplus(-2u)),
// finite for every u (the naive form gives log 0 = -inf once tanh(u) rounds to ±1).
// One linear layer with 2A outputs is exactly SB3's two heads (mu, log_std) side by side.
//
// Backward along the reparameterised path (ε fixed), from g_a = dL/da and g_l = dL/dlog π:
//   ∂a_i/∂u_i = 1 - tanh²u_i,   ∂log π/∂u_i = 2 tanh u_i,   ∂u_i/∂μ_i = 1,   ∂u_i/∂log σ_i = σ_i ε_i,
//   ∂log π/∂log σ_i |_u = -1, so
//   dL/dμ_i     = g_u := g_a,i (1 - tanh²u_i) + g_l · 2 tanh u_i
//   dL/dlog σ_i = g_u σ_i ε_i - g_l
//   dL/dℓ_i     = dL/dlog σ_i if -20 <= ℓ_i <= 2, else 0.
// At the clamp the gradient behaves as torch.clamp's: it passes where the bound is attained
// (ℓ = -20 or 2 exactly) and is zero strictly outside, so a raw log σ pushed past a bound gets
// no gradient back from log σ (SB3 has the same dead zone).
#pragma once

#include <string>
#include <vector>

#include "docksim/agents/nn/mlp.h"
#include "docksim/agents/nn/random.h"
#include "docksim/agents/nn/tensor.h"

namespace docksim::nn {

// softplus(x) = log(1 + eˣ), without overflow: max(x, 0) + log1p(e^-|x|).
template <typename T>
T softplus(T x);
// log(1 - tanh²(u)) = 2 (log 2 - u - softplus(-2u)).
template <typename T>
T log1m_tanh_sq(T u);
// 1-D density of a = tanh(u), u ~ N(mean, exp(log_std)²), written as a function of u:
// log N(u; mean, σ) - log(1 - tanh²u). (No clamping.)
template <typename T>
T tanh_gaussian_log_prob_1d(T u, T mean, T log_std);

template <typename T>
class BasicTanhGaussianPolicy {
 public:
  static constexpr double kLogStdMin = -20.0;  // SB3 LOG_STD_MIN
  static constexpr double kLogStdMax = 2.0;    // SB3 LOG_STD_MAX

  // trunk: output_size = 2·A and identity output activation (checked).
  explicit BasicTanhGaussianPolicy(const MlpDef& trunk);
  // The trunk definition for obs_size inputs, the given ReLU hidden layers and A actions.
  static MlpDef trunk_def(Index obs_size, std::vector<Index> hidden_sizes, Index action_size);

  Index obs_size() const { return trunk_.input_size(); }
  Index action_size() const { return trunk_.output_size() / 2; }
  BasicMlp<T>& trunk() { return trunk_; }
  const BasicMlp<T>& trunk() const { return trunk_; }
  ParamBlock<T> param_block() { return trunk_.param_block(); }
  // "<prefix>trunk.layers.<i>.{weight,bias}".
  std::vector<TensorView<T>> tensors(const std::string& prefix = "");

  // Reparameterised forward for obs [obs_size, B] and noise eps [A, B].
  void forward(MatIn<T> obs, MatIn<T> eps);
  // The same with ε drawn from rng (column by column).
  void forward_sample(MatIn<T> obs, Rng& rng);
  // ε = 0: a = tanh(μ), the deterministic (evaluation) action.
  void forward_deterministic(MatIn<T> obs);

  // Results of the last forward: a [A, B], log π [1, B], μ, clamped log σ, u, ε [A, B].
  ConstMatMap<T> action() const { return {a_.data(), action_size(), batch_}; }
  ConstRowMap<T> log_prob() const { return {logp_.data(), batch_}; }
  ConstStridedMatMap<T> mean() const;
  ConstMatMap<T> log_std() const { return {log_std_.data(), action_size(), batch_}; }
  ConstMatMap<T> pre_tanh() const { return {u_.data(), action_size(), batch_}; }
  ConstMatMap<T> noise() const { return {eps_.data(), action_size(), batch_}; }
  Index batch() const { return batch_; }

  // Backward from g_a = dL/da [A, B] and g_l = dL/dlog π [1, B]: sets trunk().grads().
  void backward(MatIn<T> da, RowIn<T> dlogp);
  // Scratch the caller may fill before backward(action_grad_buffer(), log_prob_grad_buffer()).
  MatMap<T> action_grad_buffer() { return {da_.data(), action_size(), batch_}; }
  RowMap<T> log_prob_grad_buffer() { return {dlogp_.data(), batch_}; }

 private:
  void reserve(Index batch);
  void finish_forward();  // from the trunk output and eps_: log σ, u, a, log π

  BasicMlp<T> trunk_;
  Mat<T> eps_, log_std_, u_, a_, da_;  // [A, capacity]
  RowVec<T> logp_, dlogp_;             // [1, capacity]
  Index capacity_ = 0;
  Index batch_ = 0;
};

using TanhGaussianPolicy = BasicTanhGaussianPolicy<float>;

}  // namespace docksim::nn
