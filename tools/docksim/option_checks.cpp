#include "option_checks.h"

#include <cmath>
#include <cstdlib>
#include <string>

namespace docksim::cli {

namespace {

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

const CLI::Validator kNonNegative(
    [](std::string& s) -> std::string {
      const std::string t = trimmed(s);
      if (!t.empty() && t.front() == '-') return "must not be negative (got " + t + ")";
      return "";
    },
    "", "non-negative");

const CLI::Validator kFinite(
    [](std::string& s) -> std::string {
      const std::string t = trimmed(s);
      char* end = nullptr;
      const double v = std::strtod(t.c_str(), &end);
      if (!t.empty() && end != t.c_str() && !std::isfinite(v)) return "must be a finite number (got " + t + ")";
      return "";  // anything else is the parser's business
    },
    "", "finite");

}  // namespace

void check_numeric_options(CLI::App& app) {
  for (CLI::Option* opt : app.get_options()) {
    const std::string type = opt->get_type_name();
    if (type.rfind("UINT", 0) == 0) opt->check(kNonNegative);
    if (type.rfind("FLOAT", 0) == 0 || type.rfind("INT", 0) == 0 || type.rfind("UINT", 0) == 0) opt->check(kFinite);
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) check_numeric_options(*sub);
}

}  // namespace docksim::cli
