#include "docksim/agents/nn/grad_clip.h"

#include <cmath>

namespace docksim::nn {

template <typename T>
double global_grad_norm(const std::vector<ParamBlock<T>>& blocks) {
  double sum = 0.0;
  for (const auto& b : blocks)
    sum += ConstVecMap<T>(b.grad, b.size).template cast<double>().squaredNorm();
  return std::sqrt(sum);
}

template <typename T>
double clip_grad_norm(const std::vector<ParamBlock<T>>& blocks, double max_norm) {
  DOCKSIM_NN_CHECK(max_norm > 0.0, "clip_grad_norm: max_norm must be positive");
  const double norm = global_grad_norm(blocks);
  if (norm > max_norm) {
    const T scale = static_cast<T>(max_norm / norm);
    for (const auto& b : blocks) VecMap<T>(b.grad, b.size) *= scale;
  }
  return norm;
}

template double global_grad_norm<float>(const std::vector<ParamBlock<float>>&);
template double global_grad_norm<double>(const std::vector<ParamBlock<double>>&);
template double clip_grad_norm<float>(const std::vector<ParamBlock<float>>&, double);
template double clip_grad_norm<double>(const std::vector<ParamBlock<double>>&, double);

}  // namespace docksim::nn
