// docksim nn — parameters to and from plain data, for policy files and checkpoints.
// A module lists its tensors as TensorViews (name, shape, pointer into its parameters; e.g.
// Mlp::tensors("actor.")). save_tensors copies them out as NamedTensors (float32, column-major
// [rows, cols], the layout numpy reads with order='F'); load_tensors copies them back by name
// and refuses anything that does not match, naming the tensor and the dimension:
//   tensor 'actor.layers.1.weight': cols mismatch (got 400, expected 300)
//   tensor 'actor.layers.3.bias' missing (expected shape 3x1)
//   unexpected tensor 'actor.layers.4.weight' (shape 3x100)
// The flat form is every tensor's data concatenated in the views' order.
#pragma once

#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "docksim/agents/nn/tensor.h"

namespace docksim::nn {

struct NamedTensor {
  std::string name;
  Index rows = 0;
  Index cols = 0;
  std::vector<float> data;  // rows * cols values, column-major
};

// What went wrong loading parameters. dimension is "rows", "cols", "size", "missing",
// "unexpected" or "duplicate"; got/expected are the sizes involved (0 when not applicable).
class ShapeError : public std::runtime_error {
 public:
  ShapeError(std::string tensor, std::string dimension, Index got, Index expected,
             const std::string& message);
  const std::string& tensor() const { return tensor_; }
  const std::string& dimension() const { return dimension_; }
  Index got() const { return got_; }
  Index expected() const { return expected_; }

 private:
  std::string tensor_;
  std::string dimension_;
  Index got_;
  Index expected_;
};

template <typename T>
std::vector<NamedTensor> save_tensors(const std::vector<TensorView<T>>& views);
// Every view must be matched by exactly one tensor of the same name and shape, and there must
// be no other tensors; throws ShapeError before writing anything otherwise.
template <typename T>
void load_tensors(const std::vector<NamedTensor>& tensors, const std::vector<TensorView<T>>& views);

template <typename T>
std::vector<float> to_flat(const std::vector<TensorView<T>>& views);
// flat.size() must be the views' total size (ShapeError "size" otherwise).
template <typename T>
void from_flat(std::span<const float> flat, const std::vector<TensorView<T>>& views);

}  // namespace docksim::nn
