// docksim nn — the losses of TD3, SAC and PPO with their analytic gradients. Each composite
// runs the forward passes, computes the loss (accumulated in double and returned), and runs the
// backward passes so that exactly the stated module's gradients are SET (nothing accumulates;
// modules that only pass a gradient through, like the critics in an actor loss, keep their
// parameter gradients as they were). The algorithms (td3.cpp, sac.cpp, ppo.cpp) call these and
// then clip and step their optimisers. Targets (y, returns, advantages) are constants.
#pragma once

#include "docksim/agents/nn/critic.h"
#include "docksim/agents/nn/gaussian_policy.h"
#include "docksim/agents/nn/mlp.h"
#include "docksim/agents/nn/tanh_gaussian_policy.h"
#include "docksim/agents/nn/tensor.h"

namespace docksim::nn {

// L = scale · (1/B) Σ_j (pred_j - target_j)²;   dpred_j = scale · 2 (pred_j - target_j) / B.
template <typename T>
double mse_loss(RowIn<T> pred, RowIn<T> target, RowOut<T> dpred, double scale = 1.0);

// ---- TD3 / SAC critic ---------------------------------------------------------------------
// L = scale · mean_j (Q(s_j, a_j) - y_j)². Sets the critic's gradients. One call per critic:
// TD3 (SB3, CleanRL) sums the two critics' MSEs (scale 1); SB3's SAC uses 0.5 · Σ (scale 0.5).
template <typename T>
double critic_loss(BasicQCritic<T>& critic, MatIn<T> obs, MatIn<T> actions, RowIn<T> y,
                   double scale = 1.0);

// ---- TD3 actor ----------------------------------------------------------------------------
// L = -mean_j Q(s_j, π(s_j)) (SB3/CleanRL use critic 1). dL/dQ_j = -1/B flows through the
// critic's input a = π(s) into the actor: dL/dθ = Σ_j (∂Q/∂a_j)(∂π/∂θ) · (-1/B).
// Sets the actor's gradients; the critic's are untouched.
template <typename T>
double td3_actor_loss(BasicMlp<T>& actor, BasicQCritic<T>& critic, MatIn<T> obs);

// ---- SAC actor ----------------------------------------------------------------------------
// L = mean_j [ α log π(a_j|s_j) - min(Q1, Q2)(s_j, a_j) ],  a_j = tanh(μ + σ ε_j) with the
// given noise eps [A, B] (reparameterised), α a constant. Per sample, dL/dQ goes to the critic
// holding the minimum (Q1 on a tie); dL/da = -(1/B) ∂Q_min/∂a and dL/dlog π = α/B enter
// TanhGaussianPolicy::backward. Sets the policy's gradients; the critics' are untouched.
// Afterwards policy.log_prob() holds log π for sac_temperature_loss.
template <typename T>
double sac_actor_loss(BasicTanhGaussianPolicy<T>& policy, BasicQCritic<T>& q1,
                      BasicQCritic<T>& q2, MatIn<T> obs, MatIn<T> eps, double alpha);
// The same, when the policy's last call was policy.forward(obs, eps) with the same obs and noise
// (SAC's update reuses the forward pass of its temperature step: bit-identical, one pass fewer).
template <typename T>
double sac_actor_loss_after_forward(BasicTanhGaussianPolicy<T>& policy, BasicQCritic<T>& q1,
                                    BasicQCritic<T>& q2, MatIn<T> obs, double alpha);

// ---- SAC temperature ----------------------------------------------------------------------
// L = -mean_j log α · (log π_j + target_entropy)  (SB3; target_entropy = -dim(A) by default).
// Returns L and sets dlog_alpha = dL/dlog α = -mean_j (log π_j + target_entropy).
template <typename T>
double sac_temperature_loss(double log_alpha, RowIn<T> logp, double target_entropy,
                            double& dlog_alpha);

// ---- PPO ----------------------------------------------------------------------------------
struct PpoClipStats {
  double clip_fraction = 0.0;  // mean [|r - 1| > ε]   (SB3 train/clip_fraction)
  double approx_kl = 0.0;      // mean (r - 1) - log r  (SB3 train/approx_kl)
};

// Clipped surrogate L = -mean_j min(r_j A_j, clip(r_j, 1-ε, 1+ε) A_j), r_j = exp(logp_j - old_j).
// dL/dlogp_j = -r_j A_j / B, except in the clip region (A_j > 0 and r_j > 1+ε, or A_j < 0 and
// r_j < 1-ε) where the clipped, constant term is the minimum and the gradient is 0.
template <typename T>
double ppo_clip_loss(RowIn<T> logp, RowIn<T> logp_old, RowIn<T> adv, double clip_eps,
                     RowOut<T> dlogp, PpoClipStats* stats = nullptr);

// Value loss. clip_range <= 0: L = mean_j (v_j - R_j)² (v_old unused, may be empty).
// clip_range c > 0 (CleanRL / OpenAI baselines): v^c = v_old + clip(v - v_old, -c, c),
// L = mean_j max((v_j - R_j)², (v^c_j - R_j)²); the gradient follows the larger term and is 0
// when that is the clipped one with |v - v_old| > c. (SB3's clip_range_vf instead uses v^c
// alone.) dv = dL/dv. Coefficients (CleanRL 0.5, SB3 vf_coef) are the caller's `scale`.
template <typename T>
double value_loss(RowIn<T> v, RowIn<T> returns, RowIn<T> v_old, double clip_range, RowOut<T> dv,
                  double scale = 1.0);

struct PpoPolicyLoss {
  double total = 0.0;         // surrogate - ent_coef · H
  double surrogate = 0.0;     // the clipped surrogate loss
  double entropy = 0.0;       // H of one sample's distribution
  PpoClipStats stats;
};

// L = ppo_clip_loss(log π(actions|obs), ...) - ent_coef · H. Forwards the policy on obs and
// sets its gradients (mean network and log σ).
template <typename T>
PpoPolicyLoss ppo_policy_loss(BasicDiagGaussianPolicy<T>& policy, MatIn<T> obs, MatIn<T> actions,
                              RowIn<T> logp_old, RowIn<T> adv, double clip_eps, double ent_coef);

// L = value_loss(V(obs), returns, v_old, clip_range, scale) for a value network with one
// output. Sets the network's gradients.
template <typename T>
double value_net_loss(BasicMlp<T>& value_net, MatIn<T> obs, RowIn<T> returns, RowIn<T> v_old,
                      double clip_range, double scale = 1.0);

}  // namespace docksim::nn
