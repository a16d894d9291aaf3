#include "docksim/agents/nn/polyak.h"

#include "docksim/agents/nn/split.h"

namespace docksim::nn {

template <typename T>
void polyak_update(const Vec<T>& source, Vec<T>& target, double tau) {
  DOCKSIM_NN_CHECK(source.size() == target.size(), "polyak_update: sizes differ");
  DOCKSIM_NN_CHECK(tau >= 0.0 && tau <= 1.0, "polyak_update: tau must be in [0, 1]");
  const T t = static_cast<T>(tau);
  in_halves(target.size(), 3.0 * double(target.size()), [&](Index start, Index n) {  // elementwise
    target.segment(start, n) = (T(1) - t) * target.segment(start, n) + t * source.segment(start, n);
  });
}

template <typename T>
void polyak_update(const BasicMlp<T>& source, BasicMlp<T>& target, double tau) {
  DOCKSIM_NN_CHECK(source.def() == target.def(), "polyak_update: networks differ in shape");
  polyak_update<T>(source.params(), target.params(), tau);
}

template void polyak_update<float>(const Vec<float>&, Vec<float>&, double);
template void polyak_update<double>(const Vec<double>&, Vec<double>&, double);
template void polyak_update<float>(const BasicMlp<float>&, BasicMlp<float>&, double);
template void polyak_update<double>(const BasicMlp<double>&, BasicMlp<double>&, double);

}  // namespace docksim::nn
