// docksim agents — the scenario a policy file was trained on, found from any working directory.
//
// A policy records its scenario three ways (policy_file.h): the path given to `docksim train`,
// the same file's path from the policy file's directory, and the SHA-256 of its content. The
// candidates, in order: the path from the policy's directory; the recorded path if absolute,
// else from the working directory, then from the policy's directory and each of its parents
// (older policies record "scenarios/x.yaml" relative to a checkout holding them). The first
// candidate with the recorded content is the scenario. The hash covers the scenario file only,
// not the vehicle or mesh files it names.
#pragma once

#include <string>

#include "docksim/agents/policy_file.h"

namespace docksim::agents {

// Throws LoadError naming the policy file and "scenario": no candidate exists ("give
// --scenario"), or every one that exists has other content (the file was changed since
// training: the message names it and both hashes).
std::string find_policy_scenario(const PolicyFile& p, const std::string& policy_path);

}  // namespace docksim::agents
