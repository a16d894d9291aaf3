// docksim agents — the RL algorithms docksim trains, listed once: the trainer's factory
// (make_agent, trainer.cpp), `docksim train --algo`, policy files' header.algorithm and sweep
// files' `algorithms` check their names here.
#pragma once

#include <string>
#include <vector>

namespace docksim::agents {

// {"td3", "sac", "ppo"}: the names a run config, a policy file or a sweep file may give.
const std::vector<std::string>& algorithm_names();
bool is_algorithm(const std::string& name);
// "td3, sac or ppo", for messages.
std::string algorithm_choices();

}  // namespace docksim::agents
