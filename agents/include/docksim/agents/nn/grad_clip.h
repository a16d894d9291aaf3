// docksim nn — global gradient-norm clipping (torch.nn.utils.clip_grad_norm_, SB3 PPO 0.5):
//   n = sqrt(Σ_blocks Σ_i g_i²)   (accumulated in double)
//   if n > max_norm:  g ← g · (max_norm / n)
// so afterwards the global norm is max_norm to float rounding. (PyTorch divides by n + 1e-6,
// leaving the norm a hair below max_norm; the difference is below float resolution for n ≫ 1e-6.)
#pragma once

#include <vector>

#include "docksim/agents/nn/tensor.h"

namespace docksim::nn {

// The global L2 norm of all gradients in the blocks.
template <typename T>
double global_grad_norm(const std::vector<ParamBlock<T>>& blocks);

// Scales the gradients so their global norm is at most max_norm (> 0). Returns the norm
// before clipping.
template <typename T>
double clip_grad_norm(const std::vector<ParamBlock<T>>& blocks, double max_norm);

}  // namespace docksim::nn
