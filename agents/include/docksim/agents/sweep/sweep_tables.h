// docksim sweep — results.md of a sweep's aggregate (sweep_aggregate.h): per task, every method
// with its seeds and IQMs (as docs/results.md); over the tasks, rliable's median, IQM, mean and
// optimality gap, the probability of improvement of each pair, the performance profile at a few
// thresholds and the sample-efficiency curve's end; links to the figures.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace docksim::sweep {

std::string results_markdown(const nlohmann::json& aggregate, const nlohmann::json& figures);
// Its rliable part (rliable_numbers' keys of j): the median / IQM / mean / optimality-gap table,
// the probability of improvement of each pair and the performance profile at a few thresholds.
std::string rliable_markdown(const nlohmann::json& j, const std::vector<std::string>& methods);

}  // namespace docksim::sweep
