// docksim nn — Adam (Kingma & Ba 2015) with bias correction, as torch.optim.Adam:
//   m ← β1 m + (1-β1) g,   v ← β2 v + (1-β2) g²,   t ← t + 1
//   θ ← θ - lr · (m / (1-β1ᵗ)) / (sqrt(v / (1-β2ᵗ)) + ε)
// over a set of parameter blocks (typically one per network: Mlp::param_block()). No weight
// decay, no AMSGrad. The moments m, v and the step count t are the state a checkpoint saves.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "docksim/agents/nn/tensor.h"

namespace docksim::nn {

struct AdamDef {
  double lr = 1e-3;      // step size (torch default; SB3 TD3 1e-3, SAC/PPO 3e-4)
  double beta1 = 0.9;    // first-moment decay
  double beta2 = 0.999;  // second-moment decay
  double eps = 1e-8;     // added to sqrt(v̂)
};

template <typename T>
class BasicAdam {
 public:
  // The blocks must outlive the optimiser and keep their storage (see ParamBlock).
  BasicAdam(const AdamDef& def, std::vector<ParamBlock<T>> blocks);

  // One update from the gradients currently in the blocks.
  void step();

  const AdamDef& def() const { return def_; }
  void set_lr(double lr) { def_.lr = lr; }
  std::int64_t step_count() const { return t_; }
  void set_step_count(std::int64_t t) { t_ = t; }
  const std::vector<ParamBlock<T>>& blocks() const { return blocks_; }
  // "<prefix>m.<i>" and "<prefix>v.<i>" [size_i, 1]: the moments, for checkpoints.
  std::vector<TensorView<T>> state_tensors(const std::string& prefix = "");

 private:
  AdamDef def_;
  std::vector<ParamBlock<T>> blocks_;
  std::vector<Vec<T>> m_;
  std::vector<Vec<T>> v_;
  std::int64_t t_ = 0;
};

using Adam = BasicAdam<float>;

}  // namespace docksim::nn
