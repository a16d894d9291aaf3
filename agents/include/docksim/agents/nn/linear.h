// docksim nn — fully connected layer over a batch (samples are columns).
//   forward:   Y = W X + b 1ᵀ                 X [in, B], W [out, in], b [out], Y [out, B]
//   backward:  dW = dY Xᵀ,  db = dY 1,  dX = Wᵀ dY      (dY = dL/dY [out, B])
// The layer owns no storage: W (column-major) and then b live at `params`, dW and db at the
// same offsets in `grads` — slices of the flat parameter and gradient vectors of an Mlp, so an
// optimiser sees one contiguous vector per network. Gradients are OVERWRITTEN, not accumulated.
#pragma once

#include "docksim/agents/nn/tensor.h"

namespace docksim::nn {

template <typename T>
class BasicLinear {
 public:
  BasicLinear() = default;
  // params and grads must each hold num_params(in, out) values.
  BasicLinear(Index in, Index out, T* params, T* grads)
      : in_(in), out_(out), params_(params), grads_(grads) {}

  static Index num_params(Index in, Index out) { return out * in + out; }

  Index in_features() const { return in_; }
  Index out_features() const { return out_; }

  MatMap<T> W() { return {params_, out_, in_}; }
  VecMap<T> b() { return {params_ + out_ * in_, out_}; }
  MatMap<T> dW() { return {grads_, out_, in_}; }
  VecMap<T> db() { return {grads_ + out_ * in_, out_}; }
  ConstMatMap<T> W() const { return {params_, out_, in_}; }
  ConstVecMap<T> b() const { return {params_ + out_ * in_, out_}; }
  ConstMatMap<T> dW() const { return {grads_, out_, in_}; }
  ConstVecMap<T> db() const { return {grads_ + out_ * in_, out_}; }

  // Y = W X + b 1ᵀ. Y must already have shape [out, B].
  void forward(MatIn<T> X, MatOut<T> Y) const;
  // dW = dY Xᵀ and db = dY 1, with X the input of the forward pass.
  void backward_params(MatIn<T> X, MatIn<T> dY);
  // dX = Wᵀ dY. dX must already have shape [in, B].
  void backward_input(MatIn<T> dY, MatOut<T> dX) const;

 private:
  Index in_ = 0;
  Index out_ = 0;
  T* params_ = nullptr;
  T* grads_ = nullptr;
};

using Linear = BasicLinear<float>;

}  // namespace docksim::nn
