#include "docksim/input_limits.h"

#include <cstdio>
#include <filesystem>

namespace docksim {

std::string file_size_problem(const std::string& path, std::uintmax_t limit, const std::string& what) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return "";
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size <= limit) return "";
  char mib[32];
  std::snprintf(mib, sizeof mib, "%.1f", static_cast<double>(size) / (1 << 20));
  return "too large for a " + what + " (got " + mib + " MiB, expected at most " + std::to_string(limit >> 20) +
         " MiB, the limit)";
}

void check_file_size(const std::string& path, std::uintmax_t limit, const std::string& what) {
  if (std::string why = file_size_problem(path, limit, what); !why.empty()) throw LoadError({path, 0, 0}, "", why);
}

}  // namespace docksim
