// docksim nn — matrix types, the batch layout, parameter views and the always-on check.
//
// Layout: a batch is a column-major matrix with ONE SAMPLE PER COLUMN, shape [features, batch].
// A layer computes Y = W X + b 1ᵀ with W [out, in], so every product is a plain Eigen GEMM on
// contiguous column blocks. Per-sample scalars (Q values, log-probabilities, advantages) are row
// vectors [1, batch].
//
// Every class is a template on the scalar type: float is what the agents train with (aliases
// Mlp, Adam, ... in each header); double exists so the tests can check gradients against finite
// differences to 1e-6 with the very same code.
#pragma once

#include <Eigen/Core>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

namespace docksim::nn {

using Index = Eigen::Index;

template <typename T> using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;  // column-major
template <typename T> using Vec = Eigen::Matrix<T, Eigen::Dynamic, 1>;
template <typename T> using RowVec = Eigen::Matrix<T, 1, Eigen::Dynamic>;
using Matrix = Mat<float>;      // the agents' batch type [features, batch]
using Vector = Vec<float>;
using RowVector = RowVec<float>;

template <typename T> using MatMap = Eigen::Map<Mat<T>>;
template <typename T> using ConstMatMap = Eigen::Map<const Mat<T>>;
template <typename T> using VecMap = Eigen::Map<Vec<T>>;
template <typename T> using ConstVecMap = Eigen::Map<const Vec<T>>;
template <typename T> using RowMap = Eigen::Map<RowVec<T>>;
template <typename T> using ConstRowMap = Eigen::Map<const RowVec<T>>;
// A block of rows of a batch (e.g. the action part of a critic's input gradient).
template <typename T>
using ConstStridedMatMap = Eigen::Map<const Mat<T>, Eigen::Unaligned, Eigen::OuterStride<>>;

// Argument types: bind to Mat, Map and contiguous column/row blocks without a copy.
template <typename T> using MatIn = Eigen::Ref<const Mat<T>>;
template <typename T> using MatOut = Eigen::Ref<Mat<T>>;
template <typename T> using VecIn = Eigen::Ref<const Vec<T>>;
template <typename T> using VecOut = Eigen::Ref<Vec<T>>;
template <typename T> using RowIn = Eigen::Ref<const RowVec<T>>;
template <typename T> using RowOut = Eigen::Ref<RowVec<T>>;

// A named, shaped window onto parameters owned by a module: rows x cols values, column-major,
// starting at data. Names are dotted ("actor.layers.0.weight").
template <typename T>
struct TensorView {
  std::string name;
  Index rows = 0;
  Index cols = 0;
  T* data = nullptr;
};

// Several modules' views as one list, in the given order (what an agent's checkpoint walks).
template <typename T>
std::vector<TensorView<T>> joined(std::initializer_list<std::vector<TensorView<T>>> parts) {
  std::vector<TensorView<T>> all;
  for (const auto& part : parts) all.insert(all.end(), part.begin(), part.end());
  return all;
}

// What an optimiser updates: size values and their gradient, both owned by a module. The
// pointers stay valid as long as the module lives and is not moved or resized.
template <typename T>
struct ParamBlock {
  T* value = nullptr;
  T* grad = nullptr;
  Index size = 0;
};

// Programmer errors (wrong shapes, backward before forward): always checked, throws
// std::invalid_argument naming the condition and the place.
[[noreturn]] void check_failed(const char* condition, const char* file, int line,
                               const std::string& detail);
#define DOCKSIM_NN_CHECK(cond, detail)                                    \
  do {                                                                    \
    if (!(cond)) ::docksim::nn::check_failed(#cond, __FILE__, __LINE__, (detail)); \
  } while (0)

}  // namespace docksim::nn
