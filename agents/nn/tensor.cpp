#include "docksim/agents/nn/tensor.h"

#include <string>

namespace docksim::nn {

void check_failed(const char* condition, const char* file, int line, const std::string& detail) {
  std::string msg = std::string(file) + ":" + std::to_string(line) + ": check failed: " + condition;
  if (!detail.empty()) msg += " (" + detail + ")";
  throw std::invalid_argument(msg);
}

}  // namespace docksim::nn
