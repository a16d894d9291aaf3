#include "docksim/agents/nn/split.h"

namespace docksim::nn {

namespace {
thread_local TwoWay* t_runner = nullptr;

// Below this many multiply-adds (about 5 us on one core) a hand-over to the other thread costs
// more than it saves; below 64 columns or rows a half could fall to Eigen's small-product path.
constexpr double kMinWork = 1 << 18;
constexpr Index kMinSize = 64;
constexpr Index kAlign = 16;
}  // namespace

TwoWay* split_runner() { return t_runner; }

SplitScope::SplitScope(TwoWay* runner) : previous_(t_runner) { t_runner = runner; }

SplitScope::~SplitScope() { t_runner = previous_; }

void run_halves(TwoWay& runner, const std::function<void(int)>& half) {
  runner.run([&](int i) {
    const SplitScope whole(nullptr);
    half(i);
  });
}

Index split_point(Index n, double work) {
  if (n < kMinSize || work < kMinWork) return 0;
  return (n / 2) / kAlign * kAlign;
}

}  // namespace docksim::nn
