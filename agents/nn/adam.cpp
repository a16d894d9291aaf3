#include "docksim/agents/nn/adam.h"

#include <cmath>

#include "docksim/agents/nn/split.h"

namespace docksim::nn {

template <typename T>
BasicAdam<T>::BasicAdam(const AdamDef& def, std::vector<ParamBlock<T>> blocks)
    : def_(def), blocks_(std::move(blocks)) {
  for (const auto& b : blocks_) {
    DOCKSIM_NN_CHECK(b.value != nullptr && b.grad != nullptr && b.size >= 0, "Adam: bad block");
    m_.push_back(Vec<T>::Zero(b.size));
    v_.push_back(Vec<T>::Zero(b.size));
  }
}

template <typename T>
void BasicAdam<T>::step() {
  ++t_;
  const double bc1 = 1.0 - std::pow(def_.beta1, static_cast<double>(t_));
  const double bc2 = 1.0 - std::pow(def_.beta2, static_cast<double>(t_));
  const T b1 = static_cast<T>(def_.beta1), b2 = static_cast<T>(def_.beta2);
  const T step_size = static_cast<T>(def_.lr / bc1);
  const T inv_sqrt_bc2 = static_cast<T>(1.0 / std::sqrt(bc2));
  const T eps = static_cast<T>(def_.eps);
  for (size_t i = 0; i < blocks_.size(); ++i) {
    const Index n = blocks_[i].size;
    in_halves(n, 4.0 * double(n), [&](Index start, Index size) {  // elementwise: any split, the same values
      auto p = VecMap<T>(blocks_[i].value, n).segment(start, size).array();
      auto g = ConstVecMap<T>(blocks_[i].grad, n).segment(start, size).array();
      auto m = m_[i].segment(start, size).array();
      auto v = v_[i].segment(start, size).array();
      m = b1 * m + (T(1) - b1) * g;
      v = b2 * v + (T(1) - b2) * g.square();
      p -= step_size * m / (v.sqrt() * inv_sqrt_bc2 + eps);
    });
  }
}

template <typename T>
std::vector<TensorView<T>> BasicAdam<T>::state_tensors(const std::string& prefix) {
  std::vector<TensorView<T>> out;
  for (size_t i = 0; i < blocks_.size(); ++i) {
    out.push_back({prefix + "m." + std::to_string(i), m_[i].size(), 1, m_[i].data()});
    out.push_back({prefix + "v." + std::to_string(i), v_[i].size(), 1, v_[i].data()});
  }
  return out;
}

template class BasicAdam<float>;
template class BasicAdam<double>;

}  // namespace docksim::nn
