// docksim._docksim — the C++ side of the Python package docksim (python/docksim/): the docking
// environment, the vector environment, policies and the baseline. Load errors in scenario and
// policy files raise docksim.LoadError (a ValueError) with the usual
// "file:line:col: key: problem" message.
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "docksim/error.h"

namespace docksim::python {

std::vector<ScenarioOverride> to_overrides(const OverridePairs& pairs) {
  std::vector<ScenarioOverride> out;
  for (const auto& [key, value] : pairs) out.push_back({key, value});
  return out;
}

}  // namespace docksim::python

PYBIND11_MODULE(_docksim, m) {
  namespace dp = docksim::python;
  m.doc() = "docksim's C++ engine (use the docksim package)";
  pybind11::register_exception<docksim::LoadError>(m, "LoadError", PyExc_ValueError);
  m.attr("SOURCE_DIR") = DOCKSIM_SOURCE_DIR;
  m.attr("CLI_PATH") = DOCKSIM_CLI_PATH;
  m.attr("VERSION") = DOCKSIM_VERSION;
  dp::bind_env(m);
  dp::bind_vec(m);
  dp::bind_agents(m);
}
