#include "docksim/error.h"

#include <cstdio>
#include <cstdlib>

#include "docksim/types.h"

namespace docksim {

namespace {
std::string format_load_error(const SourceLocation& w, const std::string& key, const std::string& problem) {
  std::string out = w.file.empty() ? std::string("<input>") : w.file;
  if (w.line > 0) {
    out += ":" + std::to_string(w.line);
    if (w.col > 0) out += ":" + std::to_string(w.col);
  }
  out += ": ";
  if (!key.empty()) out += key + ": ";
  out += problem;
  return out;
}
}  // namespace

LoadError::LoadError(const SourceLocation& where, const std::string& key_path, const std::string& problem)
    : std::runtime_error(format_load_error(where, key_path, problem)),
      where_(where), key_path_(key_path), problem_(problem) {}

void invariant_failed(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "docksim: internal invariant failed: %s (%s:%d)\n", condition, file, line);
  std::abort();
}

const char* to_string(Mode mode) { return mode == Mode::kPlanar ? "planar" : "6dof"; }

}  // namespace docksim
