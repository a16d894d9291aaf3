// docksim sweep — results.md of a sweep's aggregate (sweep_aggregate.h): per task, every method
// with its seeds and IQMs (as docs/results.md); over the tasks, rliable's median, IQM, mean and
// optimality gap, the probability of improvement of each pair, the performance profile at a few
// thresholds and the sample-efficiency curve's end; links to the figures.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace docksim::sweep {

std::string results_markdown(const nlohmann::json& aggregate, const nlohmann::json& figures);

}  // namespace docksim::sweep
