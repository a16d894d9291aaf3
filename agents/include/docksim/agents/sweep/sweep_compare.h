// docksim compare — rliable's comparison of methods from different sweeps: each source is one
// method's score matrix (runs × tasks, a sweep aggregate's scores/<method>.csv), renamed by a
// label; tasks may be renamed so that the same task under two scenario files (paper-2d and
// paper-2d-shaped: the same starts and success test, another reward) compares. Over the tasks
// every source has: median, IQM, mean, optimality gap (95 % stratified-bootstrap CIs), the
// probability of improvement of every pair and the performance profiles (sweep_aggregate.h's
// rliable_numbers). Writes OUT/compare.json, OUT/compare.md and OUT/figures/ (tools/plot_sweep.py).
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "docksim/agents/sweep/sweep_aggregate.h"

namespace docksim::sweep {

struct CompareSource {
  std::string label;   // the method's name in the comparison
  std::string dir;     // a sweep's output directory (holding aggregate/)
  std::string method;  // one of its aggregate/scores/<method>.csv ("": the only one there)
};

struct CompareSpec {
  std::vector<CompareSource> sources;
  std::map<std::string, std::string> task_names;  // a source's task name -> the comparison's
  int bootstrap = 10000;
  std::int64_t seed = 0;
};

// Throws LoadError naming the file (a missing or malformed scores CSV, a label given twice, no
// task common to every source).
nlohmann::json compare_numbers(const CompareSpec& spec);
AggregateResult write_comparison(const CompareSpec& spec, const std::string& out, const AggregateOptions& options);

}  // namespace docksim::sweep
