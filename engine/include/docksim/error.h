// docksim — the one error type for bad input files.
// Every problem found while loading a scenario, vehicle, mesh, action or policy file becomes a
// LoadError whose message reads
//   file:line:col: key.path: what is wrong (got X, expected Y)
// The CLI prints the message and exits with status 2.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace docksim {

// Where in a file a problem was found. line and col are 1-based; 0 means "unknown".
struct SourceLocation {
  std::string file;
  int line = 0;
  int col = 0;
};

class LoadError : public std::runtime_error {
 public:
  // key_path: dotted path of the offending key ("thrusters[1].max_rpm"), may be empty.
  LoadError(const SourceLocation& where, const std::string& key_path, const std::string& problem);

  const SourceLocation& where() const { return where_; }
  const std::string& key_path() const { return key_path_; }
  const std::string& problem() const { return problem_; }

 private:
  SourceLocation where_;
  std::string key_path_;
  std::string problem_;
};

// The candidate closest to `word` (edit distance), or "" when none is close: for "did you mean".
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

// Always-on check for invariants that must hold (programmer errors, not user input).
[[noreturn]] void invariant_failed(const char* condition, const char* file, int line);
#define DOCKSIM_DEMAND(cond) \
  do { if (!(cond)) ::docksim::invariant_failed(#cond, __FILE__, __LINE__); } while (0)

}  // namespace docksim
