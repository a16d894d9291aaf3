#include "docksim/agents/nn/serialize.h"

#include <unordered_map>

namespace docksim::nn {
namespace {

std::string shape_str(Index rows, Index cols) {
  return std::to_string(rows) + "x" + std::to_string(cols);
}

[[noreturn]] void mismatch(const std::string& name, const char* dim, Index got, Index expected) {
  throw ShapeError(name, dim, got, expected,
                   "tensor '" + name + "': " + dim + " mismatch (got " + std::to_string(got) +
                       ", expected " + std::to_string(expected) + ")");
}

}  // namespace

ShapeError::ShapeError(std::string tensor, std::string dimension, Index got, Index expected,
                       const std::string& message)
    : std::runtime_error(message),
      tensor_(std::move(tensor)),
      dimension_(std::move(dimension)),
      got_(got),
      expected_(expected) {}

template <typename T>
std::vector<NamedTensor> save_tensors(const std::vector<TensorView<T>>& views) {
  std::vector<NamedTensor> out;
  out.reserve(views.size());
  for (const auto& v : views) {
    NamedTensor t{v.name, v.rows, v.cols, std::vector<float>(static_cast<size_t>(v.rows * v.cols))};
    for (Index i = 0; i < v.rows * v.cols; ++i) t.data[static_cast<size_t>(i)] = static_cast<float>(v.data[i]);
    out.push_back(std::move(t));
  }
  return out;
}

template <typename T>
void load_tensors(const std::vector<NamedTensor>& tensors, const std::vector<TensorView<T>>& views) {
  // Check everything first, so a failed load leaves the module as it was.
  std::unordered_map<std::string, const NamedTensor*> by_name;
  for (const auto& t : tensors) {
    if (!by_name.emplace(t.name, &t).second)
      throw ShapeError(t.name, "duplicate", 0, 0, "tensor '" + t.name + "' appears twice");
    if (static_cast<Index>(t.data.size()) != t.rows * t.cols)
      throw ShapeError(t.name, "size", static_cast<Index>(t.data.size()), t.rows * t.cols,
                       "tensor '" + t.name + "': has " + std::to_string(t.data.size()) +
                           " values, its shape " + shape_str(t.rows, t.cols) + " needs " +
                           std::to_string(t.rows * t.cols));
  }
  std::unordered_map<std::string, const TensorView<T>*> expected;
  for (const auto& v : views) {
    expected.emplace(v.name, &v);
    const auto it = by_name.find(v.name);
    if (it == by_name.end())
      throw ShapeError(v.name, "missing", 0, 0,
                       "tensor '" + v.name + "' missing (expected shape " +
                           shape_str(v.rows, v.cols) + ")");
    if (it->second->rows != v.rows) mismatch(v.name, "rows", it->second->rows, v.rows);
    if (it->second->cols != v.cols) mismatch(v.name, "cols", it->second->cols, v.cols);
  }
  for (const auto& t : tensors)
    if (!expected.count(t.name))
      throw ShapeError(t.name, "unexpected", 0, 0,
                       "unexpected tensor '" + t.name + "' (shape " + shape_str(t.rows, t.cols) + ")");
  for (const auto& v : views) {
    const NamedTensor& t = *by_name.at(v.name);
    for (Index i = 0; i < v.rows * v.cols; ++i) v.data[i] = static_cast<T>(t.data[static_cast<size_t>(i)]);
  }
}

template <typename T>
std::vector<float> to_flat(const std::vector<TensorView<T>>& views) {
  std::vector<float> flat;
  for (const auto& v : views)
    for (Index i = 0; i < v.rows * v.cols; ++i) flat.push_back(static_cast<float>(v.data[i]));
  return flat;
}

template <typename T>
void from_flat(std::span<const float> flat, const std::vector<TensorView<T>>& views) {
  Index total = 0;
  for (const auto& v : views) total += v.rows * v.cols;
  if (static_cast<Index>(flat.size()) != total)
    throw ShapeError("", "size", static_cast<Index>(flat.size()), total,
                     "flat parameters: size mismatch (got " + std::to_string(flat.size()) +
                         ", expected " + std::to_string(total) + ")");
  size_t k = 0;
  for (const auto& v : views)
    for (Index i = 0; i < v.rows * v.cols; ++i) v.data[i] = static_cast<T>(flat[k++]);
}

#define DOCKSIM_NN_INSTANTIATE(T)                                                           \
  template std::vector<NamedTensor> save_tensors<T>(const std::vector<TensorView<T>>&);     \
  template void load_tensors<T>(const std::vector<NamedTensor>&,                            \
                                const std::vector<TensorView<T>>&);                         \
  template std::vector<float> to_flat<T>(const std::vector<TensorView<T>>&);                \
  template void from_flat<T>(std::span<const float>, const std::vector<TensorView<T>>&);
DOCKSIM_NN_INSTANTIATE(float)
DOCKSIM_NN_INSTANTIATE(double)
#undef DOCKSIM_NN_INSTANTIATE

}  // namespace docksim::nn
