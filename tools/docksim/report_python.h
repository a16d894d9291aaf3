// docksim report — running the plotting scripts (tools/*.py, matplotlib) that draw its charts.
#pragma once

#include <string>
#include <vector>

namespace docksim::cli {

// Runs `python3 TOOLS/<script> ARGS...` headless (MPLBACKEND=Agg) and returns its stdout; throws
// std::runtime_error naming the command and its exit status if it fails. python3 is
// $DOCKSIM_PYTHON or /usr/bin/python3; TOOLS is data_dir()/tools, or the script is
// $DOCKSIM_PLOT_SCRIPT when that is set and the script is plot_learning_curves.py (tests).
std::string run_plot_script(const std::string& script, const std::vector<std::string>& args);

}  // namespace docksim::cli
