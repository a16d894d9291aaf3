// docksim nn — Polyak (soft) target update, as SB3's polyak_update and CleanRL:
//   target ← (1 - τ) target + τ source        (τ = 0.005 for TD3 and SAC; τ = 1 copies)
#pragma once

#include "docksim/agents/nn/mlp.h"
#include "docksim/agents/nn/tensor.h"

namespace docksim::nn {

template <typename T>
void polyak_update(const Vec<T>& source, Vec<T>& target, double tau);

// Parameters of two networks of the same shape (checked).
template <typename T>
void polyak_update(const BasicMlp<T>& source, BasicMlp<T>& target, double tau);

}  // namespace docksim::nn
