// docksim CLI — the controller named on a command line: "baseline", a policy file (.npz from
// `docksim train`) or a training run directory holding policy.npz. Used by `run` and `eval`.
#pragma once

#include <memory>
#include <string>

#include "docksim/agents/controller.h"
#include "docksim/env.h"

namespace docksim::cli {

// True when `name` names the classical baseline rather than a policy.
inline bool is_baseline(const std::string& name) { return name == "baseline"; }

// The controller for `name`, checked against env's spaces (LoadError naming the file otherwise).
// `algorithm` (optional) receives "baseline" or the policy file's algorithm.
std::unique_ptr<agents::Controller> make_controller(const std::string& name, const DockingEnv& env,
                                                    std::string* algorithm = nullptr);

}  // namespace docksim::cli
