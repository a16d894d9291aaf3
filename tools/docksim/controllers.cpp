#include "controllers.h"

#include <filesystem>

#include "docksim/agents/baseline/los_pid.h"
#include "docksim/error.h"
#include "docksim/agents/policy_controller.h"

namespace docksim::cli {

std::unique_ptr<agents::Controller> make_controller(const std::string& name, const DockingEnv& env,
                                                    std::string* algorithm) {
  if (is_baseline(name)) {
    if (algorithm) *algorithm = "baseline";
    return std::make_unique<agents::BaselineController>(env);
  }
  const std::filesystem::path p(name);
  std::string file;
  if (std::filesystem::is_directory(p) && std::filesystem::is_regular_file(p / "policy.npz"))
    file = (p / "policy.npz").string();
  else if (std::filesystem::exists(p) || p.extension() == ".npz")
    file = name;
  else
    throw LoadError({name, 0, 0}, "--controller",
                    "unknown controller (expected 'baseline', a policy file or a training run directory)");
  auto c = agents::load_policy_controller(file, env);
  if (algorithm) *algorithm = c->file().algorithm;
  return c;
}

}  // namespace docksim::cli
