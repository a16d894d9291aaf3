#include "docksim/agents/policy_controller.h"

#include <cstdio>
#include <filesystem>

namespace docksim::agents {

std::unique_ptr<PolicyController> load_policy_controller(const std::string& path, const DockingEnv& env) {
  PolicyFile p = load_policy(path);
  std::vector<std::string> notes;
  for (const auto& w : check_policy_fits(p, env.observation_space(), env.action_space(), env.scenario().file, path, &notes))
    std::fprintf(stderr, "warning: %s\n", w.c_str());
  for (const auto& n : notes) std::fprintf(stderr, "note: %s\n", n.c_str());
  const std::string label = p.algorithm + ":" + std::filesystem::path(path).filename().string();
  return std::make_unique<PolicyController>(std::move(p), label);
}

}  // namespace docksim::agents
