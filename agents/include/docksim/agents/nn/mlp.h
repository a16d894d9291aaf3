// docksim nn — multi-layer perceptron over a batch (samples are columns).
//   a_0 = X,   a_{l+1} = f_l(W_l a_l + b_l 1ᵀ),   Y = a_L
// with f_l the hidden activation for every layer but the last, which uses the output activation.
// Backward from dL/dY, with δ_l = dL/d(W_l a_l + b_l):
//   δ_{L-1} = dL/dY ⊙ f'_{L-1},   dW_l = δ_l a_lᵀ,   db_l = δ_l 1,
//   δ_{l-1} = (W_lᵀ δ_l) ⊙ f'_{l-1},   dL/dX = W_0ᵀ δ_0.
// Losses are means over the batch, so dL/dY already carries the 1/B; backward SETS the
// gradients (it never accumulates).
//
// Storage: all weights and biases live in one flat vector params() (layer by layer, W_l
// column-major then b_l); grads() has the same layout. The forward pass keeps every a_l for
// the backward pass. Workspaces are sized for the largest batch seen so far (or reserve()d):
// after that, forward and backward allocate nothing (the only heap use left is inside Eigen's
// GEMM for blocks over 128 KiB; see nn/allocator.h).
#pragma once

#include <string>
#include <vector>

#include "docksim/agents/nn/activations.h"
#include "docksim/agents/nn/linear.h"
#include "docksim/agents/nn/tensor.h"

namespace docksim::nn {

struct MlpDef {
  Index input_size = 0;              // features of one input sample
  std::vector<Index> hidden_sizes;   // units of each hidden layer, e.g. {400, 300, 200, 100}
  Index output_size = 0;             // features of one output sample
  Activation hidden_activation = Activation::kReLU;
  Activation output_activation = Activation::kIdentity;  // kTanh for a TD3 actor
  bool operator==(const MlpDef&) const = default;
};

template <typename T>
class BasicMlp {
 public:
  // Parameters start at zero: initialise with nn/init.h.
  explicit BasicMlp(const MlpDef& def);
  // Copies parameters and gradients, not workspaces. Assigning a network of the same shape
  // writes into the existing storage, so ParamBlocks taken from the target stay valid.
  BasicMlp(const BasicMlp& other);
  BasicMlp& operator=(const BasicMlp& other);
  BasicMlp(BasicMlp&&) noexcept = default;
  BasicMlp& operator=(BasicMlp&&) noexcept = default;

  const MlpDef& def() const { return def_; }
  Index input_size() const { return def_.input_size; }
  Index output_size() const { return def_.output_size; }
  Index num_layers() const { return static_cast<Index>(layers_.size()); }
  Index num_params() const { return params_.size(); }
  BasicLinear<T>& layer(Index i) { return layers_[static_cast<size_t>(i)]; }
  const BasicLinear<T>& layer(Index i) const { return layers_[static_cast<size_t>(i)]; }
  Activation activation(Index i) const;  // of layer i

  Vec<T>& params() { return params_; }
  const Vec<T>& params() const { return params_; }
  Vec<T>& grads() { return grads_; }
  const Vec<T>& grads() const { return grads_; }
  ParamBlock<T> param_block() { return {params_.data(), grads_.data(), params_.size()}; }
  // "<prefix>layers.<i>.weight" [out, in] and "<prefix>layers.<i>.bias" [out, 1].
  std::vector<TensorView<T>> tensors(const std::string& prefix = "");

  // Sizes the workspaces for batches up to `batch` samples.
  void reserve(Index batch);
  // Y = MLP(X) for X [input_size, B]; the result stays valid until the next forward.
  ConstMatMap<T> forward(MatIn<T> X);
  ConstMatMap<T> output() const;
  Index batch() const { return batch_; }

  // Backward from dY = dL/dY [output_size, B] of the last forward. Sets grads() when
  // want_param_grads, and returns dL/dX [input_size, B] when want_input_grad (else empty).
  ConstMatMap<T> backward(MatIn<T> dY, bool want_input_grad = false, bool want_param_grads = true);
  // The same, with dL/dY written beforehand into output_grad() (saves a copy).
  MatMap<T> output_grad();
  ConstMatMap<T> backward_from_output_grad(bool want_input_grad = false,
                                           bool want_param_grads = true);
  ConstMatMap<T> input_grad() const;

 private:
  void build();

  MlpDef def_;
  std::vector<Index> sizes_;       // input, hidden..., output
  Vec<T> params_;
  Vec<T> grads_;
  std::vector<BasicLinear<T>> layers_;
  std::vector<Mat<T>> a_;          // a_[l]: input of layer l; a_[L]: output   [sizes_[l], capacity]
  std::vector<Mat<T>> delta_;      // delta_[l]: dL/d(pre-activation) of layer l [sizes_[l+1], cap]
  Mat<T> dx_;                      // dL/dX [input_size, capacity]
  Index capacity_ = 0;
  Index batch_ = 0;
};

using Mlp = BasicMlp<float>;

}  // namespace docksim::nn
