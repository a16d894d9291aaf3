#include "docksim/agents/nn/activations.h"

namespace docksim::nn {

const char* to_string(Activation a) {
  switch (a) {
    case Activation::kIdentity: return "identity";
    case Activation::kReLU: return "relu";
    case Activation::kTanh: return "tanh";
  }
  return "?";
}

std::optional<Activation> parse_activation(std::string_view name) {
  if (name == "identity") return Activation::kIdentity;
  if (name == "relu") return Activation::kReLU;
  if (name == "tanh") return Activation::kTanh;
  return std::nullopt;
}

template <typename T>
void activation_forward(Activation a, MatOut<T> Z) {
  switch (a) {
    case Activation::kIdentity: return;
    case Activation::kReLU: Z = Z.cwiseMax(T(0)); return;
    case Activation::kTanh: Z = Z.array().tanh().matrix(); return;
  }
}

template <typename T>
void activation_backward(Activation a, MatIn<T> A, MatOut<T> dA) {
  DOCKSIM_NN_CHECK(A.rows() == dA.rows() && A.cols() == dA.cols(), "activation_backward shapes");
  switch (a) {
    case Activation::kIdentity: return;
    case Activation::kReLU:
      dA = (A.array() > T(0)).select(dA.array(), T(0)).matrix();
      return;
    case Activation::kTanh:
      dA.array() *= (T(1) - A.array().square());
      return;
  }
}

template void activation_forward<float>(Activation, MatOut<float>);
template void activation_forward<double>(Activation, MatOut<double>);
template void activation_backward<float>(Activation, MatIn<float>, MatOut<float>);
template void activation_backward<double>(Activation, MatIn<double>, MatOut<double>);

}  // namespace docksim::nn
