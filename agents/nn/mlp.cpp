#include "docksim/agents/nn/mlp.h"

#include "docksim/agents/nn/split.h"

namespace docksim::nn {

template <typename T>
BasicMlp<T>::BasicMlp(const MlpDef& def) : def_(def) {
  build();
}

template <typename T>
BasicMlp<T>::BasicMlp(const BasicMlp& other) : def_(other.def_) {
  build();
  params_ = other.params_;
  grads_ = other.grads_;
}

template <typename T>
BasicMlp<T>& BasicMlp<T>::operator=(const BasicMlp& other) {
  if (this == &other) return *this;
  if (!(def_ == other.def_)) {
    def_ = other.def_;
    build();
  }
  params_ = other.params_;  // same size: copies into the existing storage
  grads_ = other.grads_;
  return *this;
}

template <typename T>
void BasicMlp<T>::build() {
  DOCKSIM_NN_CHECK(def_.input_size > 0 && def_.output_size > 0, "MlpDef sizes must be positive");
  sizes_.clear();
  sizes_.push_back(def_.input_size);
  for (Index h : def_.hidden_sizes) {
    DOCKSIM_NN_CHECK(h > 0, "MlpDef hidden sizes must be positive");
    sizes_.push_back(h);
  }
  sizes_.push_back(def_.output_size);

  Index n = 0;
  for (size_t l = 0; l + 1 < sizes_.size(); ++l) n += BasicLinear<T>::num_params(sizes_[l], sizes_[l + 1]);
  params_ = Vec<T>::Zero(n);
  grads_ = Vec<T>::Zero(n);
  layers_.clear();
  Index offset = 0;
  for (size_t l = 0; l + 1 < sizes_.size(); ++l) {
    layers_.emplace_back(sizes_[l], sizes_[l + 1], params_.data() + offset, grads_.data() + offset);
    offset += BasicLinear<T>::num_params(sizes_[l], sizes_[l + 1]);
  }
  a_.assign(sizes_.size(), Mat<T>());
  delta_.assign(layers_.size(), Mat<T>());
  dx_.resize(0, 0);
  capacity_ = 0;
  batch_ = 0;
}

template <typename T>
Activation BasicMlp<T>::activation(Index i) const {
  return i + 1 == num_layers() ? def_.output_activation : def_.hidden_activation;
}

template <typename T>
std::vector<TensorView<T>> BasicMlp<T>::tensors(const std::string& prefix) {
  std::vector<TensorView<T>> out;
  for (Index l = 0; l < num_layers(); ++l) {
    auto& L = layers_[static_cast<size_t>(l)];
    const std::string base = prefix + "layers." + std::to_string(l) + ".";
    out.push_back({base + "weight", L.out_features(), L.in_features(), L.W().data()});
    out.push_back({base + "bias", L.out_features(), 1, L.b().data()});
  }
  return out;
}

template <typename T>
void BasicMlp<T>::reserve(Index batch) {
  if (batch <= capacity_) return;
  for (size_t l = 0; l < a_.size(); ++l) a_[l].resize(sizes_[l], batch);
  for (size_t l = 0; l < delta_.size(); ++l) delta_[l].resize(sizes_[l + 1], batch);
  dx_.resize(def_.input_size, batch);
  capacity_ = batch;
}

template <typename T>
ConstMatMap<T> BasicMlp<T>::forward(MatIn<T> X) {
  DOCKSIM_NN_CHECK(X.rows() == def_.input_size,
                   "Mlp::forward: input has " + std::to_string(X.rows()) + " rows, expected " +
                       std::to_string(def_.input_size));
  const Index B = X.cols();
  reserve(B);
  batch_ = B;
  MatMap<T>(a_[0].data(), sizes_[0], B) = X;
  for (Index l = 0; l < num_layers(); ++l) {
    const auto i = static_cast<size_t>(l);
    ConstMatMap<T> x(a_[i].data(), sizes_[i], B);
    MatMap<T> y(a_[i + 1].data(), sizes_[i + 1], B);
    layers_[i].forward(x, y);
    activation_forward<T>(activation(l), y);
  }
  return output();
}

template <typename T>
ConstMatMap<T> BasicMlp<T>::output() const {
  return {a_.back().data(), def_.output_size, batch_};
}

template <typename T>
MatMap<T> BasicMlp<T>::output_grad() {
  return {delta_.back().data(), def_.output_size, batch_};
}

template <typename T>
ConstMatMap<T> BasicMlp<T>::input_grad() const {
  return {dx_.data(), def_.input_size, batch_};
}

template <typename T>
ConstMatMap<T> BasicMlp<T>::backward(MatIn<T> dY, bool want_input_grad, bool want_param_grads) {
  DOCKSIM_NN_CHECK(batch_ > 0, "Mlp::backward before forward");
  DOCKSIM_NN_CHECK(dY.rows() == def_.output_size && dY.cols() == batch_,
                   "Mlp::backward: dL/dY must have the shape of the last forward's output");
  MatMap<T> g = output_grad();
  if (dY.data() != g.data()) g = dY;
  return backward_from_output_grad(want_input_grad, want_param_grads);
}

template <typename T>
ConstMatMap<T> BasicMlp<T>::backward_from_output_grad(bool want_input_grad, bool want_param_grads) {
  DOCKSIM_NN_CHECK(batch_ > 0, "Mlp::backward before forward");
  DOCKSIM_NN_CHECK(want_input_grad || want_param_grads, "Mlp::backward with nothing to compute");
  const Index B = batch_;
  const Index L = num_layers();
  activation_backward<T>(activation(L - 1), output(), output_grad());
  for (Index l = L - 1; l >= 0; --l) {
    const auto i = static_cast<size_t>(l);
    ConstMatMap<T> x(a_[i].data(), sizes_[i], B);
    ConstMatMap<T> d(delta_[i].data(), sizes_[i + 1], B);
    const auto pass_down = [&] {  // dL/dx of this layer's input
      if (l > 0) {
        MatMap<T> d_prev(delta_[i - 1].data(), sizes_[i], B);
        layers_[i].backward_input(d, d_prev);
        activation_backward<T>(activation(l - 1), x, d_prev);
      } else if (want_input_grad) {
        MatMap<T> dx(dx_.data(), sizes_[0], B);
        layers_[0].backward_input(d, dx);
      }
    };
    // dW, db and dL/dx need only d and x: with a second thread (split.h) they run side by side,
    // each whole — the same products, the same bits.
    TwoWay* runner = split_runner();
    const double work = double(sizes_[i]) * double(sizes_[i + 1]) * double(B);
    if (want_param_grads && (l > 0 || want_input_grad) && runner && split_point(B, work) > 0) {
      run_halves(*runner, [&](int h) { h == 0 ? layers_[i].backward_params(x, d) : pass_down(); });
    } else {
      if (want_param_grads) layers_[i].backward_params(x, d);
      pass_down();
    }
  }
  if (!want_input_grad) return {dx_.data(), 0, 0};
  return input_grad();
}

template class BasicMlp<float>;
template class BasicMlp<double>;

}  // namespace docksim::nn
