#include "input_error.h"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace docksim::sensing {

void throw_input_error(const std::optional<SourceLocation>& where, const std::string& key,
                       const std::string& problem) {
  if (where) throw LoadError(*where, key, problem);
  throw std::invalid_argument(key.empty() ? problem : key + ": " + problem);
}

std::string number_text(double x) {
  char buf[40];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  return buf;
}

}  // namespace docksim::sensing
