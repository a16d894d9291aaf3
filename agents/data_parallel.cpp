#include "docksim/agents/data_parallel.h"

namespace docksim::agents {

std::uint64_t fingerprint(std::span<const std::uint8_t> bytes, std::uint64_t h) {
  for (std::uint8_t b : bytes) {
    h ^= b;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace docksim::agents
