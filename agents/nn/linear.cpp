#include "docksim/agents/nn/linear.h"

#include "docksim/agents/nn/split.h"

namespace docksim::nn {

namespace {
// The first (i = 0) or second half of [0, n) cut at h.
struct Half {
  Index start, size;
  Half(int i, Index h, Index n) : start(i == 0 ? 0 : h), size(i == 0 ? h : n - h) {}
};
}  // namespace

template <typename T>
void BasicLinear<T>::forward(MatIn<T> X, MatOut<T> Y) const {
  DOCKSIM_NN_CHECK(X.rows() == in_, "Linear::forward: input rows must equal in_features");
  DOCKSIM_NN_CHECK(Y.rows() == out_ && Y.cols() == X.cols(), "Linear::forward: output shape");
  const Index B = X.cols();
  TwoWay* runner = split_runner();
  if (const Index h = runner ? split_point(B, double(out_) * double(in_) * double(B)) : 0) {
    run_halves(*runner, [&](int i) {  // the batch's columns in two halves
      const Half c(i, h, B);
      auto y = Y.middleCols(c.start, c.size);
      y.noalias() = W() * X.middleCols(c.start, c.size);
      y.colwise() += b();
    });
    return;
  }
  Y.noalias() = W() * X;
  Y.colwise() += b();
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
  TwoWay* runner = split_runner();
  if (const Index h = runner ? split_point(B, double(out_) * double(in_) * double(B)) : 0) {
    run_halves(*runner, [&](int i) {  // the batch's columns in two halves
      const Half c(i, h, B);
      dX.middleCols(c.start, c.size).noalias() = W().transpose() * dY.middleCols(c.start, c.size);
    });
    return;
  }
  dX.noalias() = W().transpose() * dY;
}

template class BasicLinear<float>;
template class BasicLinear<double>;

}  // namespace docksim::nn
