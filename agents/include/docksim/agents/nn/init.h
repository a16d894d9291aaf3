// docksim nn — weight initialisers, seeded (nn/random.h). Biases are set to zero unless said.
//   xavier_uniform:   W ~ U(-g·sqrt(6/(in+out)), +g·sqrt(6/(in+out)))       (Glorot & Bengio 2010)
//   orthogonal:       W = g·Q, Q from the Householder QR of a standard-normal matrix, with the
//                     signs of diag(R) folded in so Q is Haar-distributed (Saxe et al. 2014;
//                     the algorithm of torch.nn.init.orthogonal_). Columns are orthonormal when
//                     out >= in (WᵀW = g²I), rows when out < in (WWᵀ = g²I).
//   pytorch_default:  W, b ~ U(-1/sqrt(in), 1/sqrt(in)): torch.nn.Linear's own init, which
//                     SB3's TD3 and SAC keep.
// CleanRL/SB3 PPO: orthogonal with gain sqrt(2) on hidden layers, 0.01 on the policy output,
// 1.0 on the value output (init_orthogonal's arguments).
//
// Determinism: the normal and uniform numbers are identical everywhere for a seed; the QR is
// computed in double and is bit-identical for the same build, while -march=native may change
// the last bits of orthogonal weights across CPUs (DESIGN.md).
#pragma once

#include <numbers>

#include "docksim/agents/nn/mlp.h"
#include "docksim/agents/nn/random.h"

namespace docksim::nn {

inline constexpr double kGainReLU = std::numbers::sqrt2;  // hidden layers (SB3/CleanRL)
inline constexpr double kGainPolicyOutput = 0.01;         // PPO action-mean output
inline constexpr double kGainValueOutput = 1.0;           // critic / value output

template <typename T>
void xavier_uniform(MatOut<T> W, Rng& rng, double gain = 1.0);
template <typename T>
void orthogonal(MatOut<T> W, Rng& rng, double gain = 1.0);

// Every layer, in order, from the same stream; biases zero.
template <typename T>
void init_orthogonal(BasicMlp<T>& net, Rng& rng, double hidden_gain = kGainReLU,
                     double output_gain = 1.0);
template <typename T>
void init_xavier(BasicMlp<T>& net, Rng& rng);
// Weights then bias of each layer, in order.
template <typename T>
void init_pytorch_default(BasicMlp<T>& net, Rng& rng);

}  // namespace docksim::nn
