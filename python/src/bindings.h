// docksim Python extension — the pieces of the module docksim._docksim (module.cpp puts them
// together). Each bind_* adds the classes of one file.
#pragma once

#include <pybind11/pybind11.h>

#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "docksim/env.h"
#include "docksim/scenario.h"

namespace docksim::python {

namespace py = pybind11;

// Scenario overrides as Python passes them: (dotted key, YAML text of the value) pairs.
using OverridePairs = std::vector<std::pair<std::string, std::string>>;
std::vector<ScenarioOverride> to_overrides(const OverridePairs& pairs);

// One call at a time per environment: a second thread gets a RuntimeError instead of a data
// race (the GIL is released while an environment steps).
class Busy {
 public:
  explicit Busy(std::mutex& mu) : lock_(mu, std::try_to_lock) {
    if (!lock_) throw std::runtime_error("docksim: this environment is in use by another thread (give each thread its own)");
  }

 private:
  std::unique_lock<std::mutex> lock_;
};

void bind_env(py::module_& m);     // env_binding.cpp: Env
void bind_vec(py::module_& m);     // vec_binding.cpp: VecEnv
void bind_agents(py::module_& m);  // agents_binding.cpp: Policy, Baseline

// The C++ environment inside a docksim._docksim.Env (for the agents' bindings).
const DockingEnv& docking_env(py::handle core);

}  // namespace docksim::python
