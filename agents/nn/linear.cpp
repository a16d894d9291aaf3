#include "docksim/agents/nn/linear.h"

#include "docksim/agents/nn/split.h"

namespace docksim::nn {

template <typename T>
void BasicLinear<T>::forward(MatIn<T> X, MatOut<T> Y) const {
  DOCKSIM_NN_CHECK(X.rows() == in_, "Linear::forward: input rows must equal in_features");
  DOCKSIM_NN_CHECK(Y.rows() == out_ && Y.cols() == X.cols(), "Linear::forward: output shape");
  const Index B = X.cols();
  in_halves(B, double(out_) * double(in_) * double(B), [&](Index start, Index size) {  // batch columns
    auto y = Y.middleCols(start, size);
    y.noalias() = W() * X.middleCols(start, size);
    y.colwise() += b();
  });
}

template <typename T>
void BasicLinear<T>::backward_params(MatIn<T> X, MatIn<T> dY) {
  DOCKSIM_NN_CHECK(X.rows() == in_ && dY.rows() == out_ && X.cols() == dY.cols(),
                   "Linear::backward_params shapes");
  dW().noalias() = dY * X.transpose();
  db().noalias() = dY.rowwise().sum();
}

template <typename T>
void BasicLinear<T>::backward_input(MatIn<T> dY, MatOut<T> dX) const {
  DOCKSIM_NN_CHECK(dY.rows() == out_ && dX.rows() == in_ && dX.cols() == dY.cols(),
                   "Linear::backward_input shapes");
  const Index B = dY.cols();
  in_halves(B, double(out_) * double(in_) * double(B), [&](Index start, Index size) {  // batch columns
    dX.middleCols(start, size).noalias() = W().transpose() * dY.middleCols(start, size);
  });
}

template class BasicLinear<float>;
template class BasicLinear<double>;

}  // namespace docksim::nn
