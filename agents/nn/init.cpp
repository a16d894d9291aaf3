#include "docksim/agents/nn/init.h"

#include <Eigen/QR>
#include <cmath>

namespace docksim::nn {

template <typename T>
void xavier_uniform(MatOut<T> W, Rng& rng, double gain) {
  const double limit = gain * std::sqrt(6.0 / static_cast<double>(W.rows() + W.cols()));
  fill_uniform<T>(W, rng, -limit, limit);
}

template <typename T>
void orthogonal(MatOut<T> W, Rng& rng, double gain) {
  // torch.nn.init.orthogonal_: draw [rows, cols]; QR of the tall orientation.
  const Index rows = W.rows(), cols = W.cols();
  Mat<double> flat(rows, cols);
  fill_standard_normal<double>(flat, rng);
  const bool wide = rows < cols;
  const Mat<double> A = wide ? Mat<double>(flat.transpose()) : flat;  // [m, n], m >= n
  const Index m = A.rows(), n = A.cols();
  Eigen::HouseholderQR<Mat<double>> qr(A);
  Mat<double> Q = qr.householderQ() * Mat<double>::Identity(m, n);  // thin Q [m, n]
  for (Index j = 0; j < n; ++j)
    if (qr.matrixQR()(j, j) < 0.0) Q.col(j) = -Q.col(j);  // sign(diag R), 0 counts as +
  if (wide)
    W = (gain * Q.transpose()).template cast<T>();
  else
    W = (gain * Q).template cast<T>();
}

template <typename T>
void init_orthogonal(BasicMlp<T>& net, Rng& rng, double hidden_gain, double output_gain) {
  for (Index l = 0; l < net.num_layers(); ++l) {
    auto& L = net.layer(l);
    auto W = L.W();
    orthogonal<T>(W, rng, l + 1 == net.num_layers() ? output_gain : hidden_gain);
    L.b().setZero();
  }
}

template <typename T>
void init_xavier(BasicMlp<T>& net, Rng& rng) {
  for (Index l = 0; l < net.num_layers(); ++l) {
    auto& L = net.layer(l);
    auto W = L.W();
    xavier_uniform<T>(W, rng);
    L.b().setZero();
  }
}

template <typename T>
void init_pytorch_default(BasicMlp<T>& net, Rng& rng) {
  for (Index l = 0; l < net.num_layers(); ++l) {
    auto& L = net.layer(l);
    const double bound = 1.0 / std::sqrt(static_cast<double>(L.in_features()));
    auto W = L.W();
    auto b = L.b();
    fill_uniform<T>(W, rng, -bound, bound);
    for (Index i = 0; i < b.size(); ++i) b(i) = static_cast<T>(uniform(rng, -bound, bound));
  }
}

#define DOCKSIM_NN_INSTANTIATE(T)                                   \
  template void xavier_uniform<T>(MatOut<T>, Rng&, double);         \
  template void orthogonal<T>(MatOut<T>, Rng&, double);             \
  template void init_orthogonal<T>(BasicMlp<T>&, Rng&, double, double); \
  template void init_xavier<T>(BasicMlp<T>&, Rng&);                 \
  template void init_pytorch_default<T>(BasicMlp<T>&, Rng&);
DOCKSIM_NN_INSTANTIATE(float)
DOCKSIM_NN_INSTANTIATE(double)
#undef DOCKSIM_NN_INSTANTIATE

}  // namespace docksim::nn
