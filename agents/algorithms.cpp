#include "algorithms.h"

#include <algorithm>

namespace docksim::agents {

const std::vector<std::string>& algorithm_names() {
  static const std::vector<std::string> names = {"td3", "sac", "ppo"};
  return names;
}

bool is_algorithm(const std::string& name) {
  const auto& n = algorithm_names();
  return std::find(n.begin(), n.end(), name) != n.end();
}

std::string algorithm_choices() {
  const auto& n = algorithm_names();
  std::string s;
  for (std::size_t i = 0; i < n.size(); ++i) s += (i == 0 ? "" : i + 1 == n.size() ? " or " : ", ") + n[i];
  return s;
}

}  // namespace docksim::agents
