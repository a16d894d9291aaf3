#include "docksim/agents/nn/losses.h"

#include <algorithm>
#include <cmath>

namespace docksim::nn {

template <typename T>
double mse_loss(RowIn<T> pred, RowIn<T> target, RowOut<T> dpred, double scale) {
  const Index B = pred.cols();
  DOCKSIM_NN_CHECK(B > 0 && target.cols() == B && dpred.cols() == B, "mse_loss: sizes");
  double sum = 0.0;
  const T k = static_cast<T>(2.0 * scale / static_cast<double>(B));
  for (Index j = 0; j < B; ++j) {
    const T e = pred(j) - target(j);
    sum += static_cast<double>(e) * static_cast<double>(e);
    dpred(j) = k * e;
  }
  return scale * sum / static_cast<double>(B);
}

template <typename T>
double critic_loss(BasicQCritic<T>& critic, MatIn<T> obs, MatIn<T> actions, RowIn<T> y,
                   double scale) {
  const auto q = critic.forward(obs, actions);
  auto dq = critic.q_grad();
  const double loss = mse_loss<T>(q, y, dq, scale);
  critic.backward(false, true);
  return loss;
}

template <typename T>
double td3_actor_loss(BasicMlp<T>& actor, BasicQCritic<T>& critic, MatIn<T> obs) {
  const auto a = actor.forward(obs);
  const auto q = critic.forward(obs, a);
  const Index B = q.cols();
  double sum = 0.0;
  for (Index j = 0; j < B; ++j) sum += static_cast<double>(q(j));
  critic.q_grad().setConstant(static_cast<T>(-1.0 / static_cast<double>(B)));
  // The easy-to-miss step: the critic passes dL/da on without touching its own gradients.
  const auto da = critic.backward(true, false);
  actor.backward(da, false, true);
  return -sum / static_cast<double>(B);
}

template <typename T>
double sac_actor_loss(BasicTanhGaussianPolicy<T>& policy, BasicQCritic<T>& q1,
                      BasicQCritic<T>& q2, MatIn<T> obs, MatIn<T> eps, double alpha) {
  policy.forward(obs, eps);
  return sac_actor_loss_after_forward(policy, q1, q2, obs, alpha);
}

template <typename T>
double sac_actor_loss_after_forward(BasicTanhGaussianPolicy<T>& policy, BasicQCritic<T>& q1,
                                    BasicQCritic<T>& q2, MatIn<T> obs, double alpha) {
  const auto a = policy.action();
  const auto logp = policy.log_prob();
  const auto Q1 = q1.forward(obs, a);
  const auto Q2 = q2.forward(obs, a);
  const Index B = a.cols();
  const T neg_inv_b = static_cast<T>(-1.0 / static_cast<double>(B));
  auto g1 = q1.q_grad();
  auto g2 = q2.q_grad();
  double sum = 0.0;
  for (Index j = 0; j < B; ++j) {
    const bool first = Q1(j) <= Q2(j);
    sum += alpha * static_cast<double>(logp(j)) - static_cast<double>(first ? Q1(j) : Q2(j));
    g1(j) = first ? neg_inv_b : T(0);
    g2(j) = first ? T(0) : neg_inv_b;
  }
  const auto da1 = q1.backward(true, false);
  const auto da2 = q2.backward(true, false);
  auto da = policy.action_grad_buffer();
  da = da1 + da2;
  auto dlogp = policy.log_prob_grad_buffer();
  dlogp.setConstant(static_cast<T>(alpha / static_cast<double>(B)));
  policy.backward(da, dlogp);
  return sum / static_cast<double>(B);
}

template <typename T>
double sac_temperature_loss(double log_alpha, RowIn<T> logp, double target_entropy,
                            double& dlog_alpha) {
  const Index B = logp.cols();
  DOCKSIM_NN_CHECK(B > 0, "sac_temperature_loss: empty batch");
  double mean = 0.0;
  for (Index j = 0; j < B; ++j) mean += static_cast<double>(logp(j)) + target_entropy;
  mean /= static_cast<double>(B);
  dlog_alpha = -mean;
  return -log_alpha * mean;
}

template <typename T>
double ppo_clip_loss(RowIn<T> logp, RowIn<T> logp_old, RowIn<T> adv, double clip_eps,
                     RowOut<T> dlogp, PpoClipStats* stats) {
  const Index B = logp.cols();
  DOCKSIM_NN_CHECK(B > 0 && logp_old.cols() == B && adv.cols() == B && dlogp.cols() == B,
                   "ppo_clip_loss: sizes");
  const double lo = 1.0 - clip_eps, hi = 1.0 + clip_eps;
  double sum = 0.0, clipped = 0.0, kl = 0.0;
  for (Index j = 0; j < B; ++j) {
    const double log_r = static_cast<double>(logp(j)) - static_cast<double>(logp_old(j));
    const double r = std::exp(log_r);
    const double A = adv(j);
    const double unclipped = r * A;
    const double clipped_term = std::clamp(r, lo, hi) * A;
    sum += std::min(unclipped, clipped_term);
    const bool in_clip_region = (A > 0.0 && r > hi) || (A < 0.0 && r < lo);
    dlogp(j) = in_clip_region ? T(0) : static_cast<T>(-unclipped / static_cast<double>(B));
    clipped += std::abs(r - 1.0) > clip_eps ? 1.0 : 0.0;
    kl += (r - 1.0) - log_r;
  }
  if (stats) {
    stats->clip_fraction = clipped / static_cast<double>(B);
    stats->approx_kl = kl / static_cast<double>(B);
  }
  return -sum / static_cast<double>(B);
}

template <typename T>
double value_loss(RowIn<T> v, RowIn<T> returns, RowIn<T> v_old, double clip_range, RowOut<T> dv,
                  double scale) {
  const Index B = v.cols();
  const bool clip = clip_range > 0.0;
  DOCKSIM_NN_CHECK(B > 0 && returns.cols() == B && dv.cols() == B && (!clip || v_old.cols() == B),
                   "value_loss: sizes");
  const double k = 2.0 * scale / static_cast<double>(B);
  double sum = 0.0;
  for (Index j = 0; j < B; ++j) {
    const double e = static_cast<double>(v(j)) - static_cast<double>(returns(j));
    if (!clip) {
      sum += e * e;
      dv(j) = static_cast<T>(k * e);
      continue;
    }
    const double d = static_cast<double>(v(j)) - static_cast<double>(v_old(j));
    const double vc = static_cast<double>(v_old(j)) + std::clamp(d, -clip_range, clip_range);
    const double ec = vc - static_cast<double>(returns(j));
    if (e * e >= ec * ec) {
      sum += e * e;
      dv(j) = static_cast<T>(k * e);
    } else {
      sum += ec * ec;
      dv(j) = std::abs(d) < clip_range ? static_cast<T>(k * ec) : T(0);
    }
  }
  return scale * sum / static_cast<double>(B);
}

template <typename T>
PpoPolicyLoss ppo_policy_loss(BasicDiagGaussianPolicy<T>& policy, MatIn<T> obs, MatIn<T> actions,
                              RowIn<T> logp_old, RowIn<T> adv, double clip_eps, double ent_coef) {
  policy.forward(obs);
  const auto logp = policy.log_prob(actions);
  auto dlogp = policy.log_prob_grad_buffer();
  PpoPolicyLoss out;
  out.surrogate = ppo_clip_loss<T>(logp, logp_old, adv, clip_eps, dlogp, &out.stats);
  out.entropy = static_cast<double>(policy.entropy());
  out.total = out.surrogate - ent_coef * out.entropy;
  policy.backward(dlogp, static_cast<T>(-ent_coef));
  return out;
}

template <typename T>
double value_net_loss(BasicMlp<T>& value_net, MatIn<T> obs, RowIn<T> returns, RowIn<T> v_old,
                      double clip_range, double scale) {
  DOCKSIM_NN_CHECK(value_net.output_size() == 1, "value_net_loss: the network needs one output");
  const auto out = value_net.forward(obs);
  ConstRowMap<T> v(out.data(), out.cols());
  RowMap<T> dv(value_net.output_grad().data(), out.cols());
  const double loss = value_loss<T>(v, returns, v_old, clip_range, dv, scale);
  value_net.backward_from_output_grad(false, true);
  return loss;
}

#define DOCKSIM_NN_INSTANTIATE(T)                                                                \
  template double mse_loss<T>(RowIn<T>, RowIn<T>, RowOut<T>, double);                            \
  template double critic_loss<T>(BasicQCritic<T>&, MatIn<T>, MatIn<T>, RowIn<T>, double);        \
  template double td3_actor_loss<T>(BasicMlp<T>&, BasicQCritic<T>&, MatIn<T>);                   \
  template double sac_actor_loss<T>(BasicTanhGaussianPolicy<T>&, BasicQCritic<T>&,               \
                                    BasicQCritic<T>&, MatIn<T>, MatIn<T>, double);               \
  template double sac_actor_loss_after_forward<T>(BasicTanhGaussianPolicy<T>&, BasicQCritic<T>&, \
                                                  BasicQCritic<T>&, MatIn<T>, double);           \
  template double sac_temperature_loss<T>(double, RowIn<T>, double, double&);                    \
  template double ppo_clip_loss<T>(RowIn<T>, RowIn<T>, RowIn<T>, double, RowOut<T>,              \
                                   PpoClipStats*);                                               \
  template double value_loss<T>(RowIn<T>, RowIn<T>, RowIn<T>, double, RowOut<T>, double);        \
  template PpoPolicyLoss ppo_policy_loss<T>(BasicDiagGaussianPolicy<T>&, MatIn<T>, MatIn<T>,     \
                                            RowIn<T>, RowIn<T>, double, double);                 \
  template double value_net_loss<T>(BasicMlp<T>&, MatIn<T>, RowIn<T>, RowIn<T>, double, double);
DOCKSIM_NN_INSTANTIATE(float)
DOCKSIM_NN_INSTANTIATE(double)
#undef DOCKSIM_NN_INSTANTIATE

}  // namespace docksim::nn
