// docksim agents — a Controller that runs a trained policy file (policy_file.h): what
// `docksim run SCENARIO --controller POLICY.npz` and `docksim eval` use.
#pragma once

#include <memory>
#include <string>

#include "docksim/agents/controller.h"
#include "docksim/agents/policy_file.h"

namespace docksim::agents {

class PolicyController final : public Controller {
 public:
  explicit PolicyController(PolicyFile file, std::string label = "policy") : net_(std::move(file)), label_(std::move(label)) {}
  std::string name() const override { return label_; }
  void reset() override {}
  std::vector<double> act(std::span<const float> obs) override { return net_.act(obs); }
  const PolicyFile& file() const { return net_.file(); }

 private:
  PolicyNet net_;
  std::string label_;
};

// Loads a policy file and checks it fits env's spaces (LoadError otherwise); prints the
// warnings of check_policy_fits to stderr ("warning: ..."), then its notes ("note: ...").
std::unique_ptr<PolicyController> load_policy_controller(const std::string& path, const DockingEnv& env);

}  // namespace docksim::agents
