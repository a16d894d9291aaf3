// docksim nn — element-wise activations, applied in place on a batch [features, batch].
//   identity: f(z) = z            f'(z) = 1
//   ReLU:     f(z) = max(z, 0)    f'(z) = [z > 0]   (0 at the kink, as PyTorch)
//   tanh:     f(z) = tanh(z)      f'(z) = 1 - tanh(z)²
// The derivative is computed from the OUTPUT a = f(z) (ReLU: a > 0, tanh: 1 - a²), so a layer
// only has to keep its post-activation output for the backward pass.
#pragma once

#include <optional>
#include <string_view>

#include "docksim/agents/nn/tensor.h"

namespace docksim::nn {

enum class Activation { kIdentity, kReLU, kTanh };

// "identity", "relu", "tanh".
const char* to_string(Activation a);
std::optional<Activation> parse_activation(std::string_view name);

// Z <- f(Z).
template <typename T>
void activation_forward(Activation a, MatOut<T> Z);

// dA <- dA ⊙ f'(z), given the output A = f(Z) of the forward pass: turns dL/dA into dL/dZ.
template <typename T>
void activation_backward(Activation a, MatIn<T> A, MatOut<T> dA);

}  // namespace docksim::nn
