// docksim agents — the registry of the RL algorithms docksim trains. Each entry holds all the
// trainer, the CLI, policy files and sweep files need of an algorithm: its name, its
// configuration (defaults, keys, cross-key limits), its agent's factory, when it starts
// learning and how it splits over data-parallel ranks. A new algorithm is its own files (its
// config struct with `static constexpr const char* kAlgorithm`, its `..._fields`, its Agent)
// plus one entry in algorithms.cpp (and its sources in agents/CMakeLists.txt).
#pragma once

#include <any>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "docksim/agents/config.h"
#include "docksim/agents/nn/tensor.h"

namespace docksim::agents {

class Agent;

struct Algorithm {
  std::string name;     // "td3": its keys are "td3.*"
  std::any defaults;    // its config struct, default-constructed
  // to = from, both holding its config struct: the struct is assigned in place, so what points
  // into `to` (its ConfigFields) stays valid (std::any's own assignment would make a new object).
  std::function<void(std::any& to, const std::any& from)> assign;
  // Its keys, "name.key", pointing into `config` (an any holding its config struct).
  std::function<ConfigFields(std::any& config)> fields;
  // What is wrong across its keys, "key: problem (got X, expected Y)", or "" — beyond each key's
  // own domain (value_problem). `runs`: this algorithm is the one that trains (its cross-key
  // limits apply, e.g. batch <= replay buffer); otherwise only what any set of its keys must meet.
  std::function<std::string(const std::any& config, bool runs)> problem;
  std::function<std::unique_ptr<Agent>(const std::any& config, nn::Index obs_size, nn::Index action_size,
                                       std::uint64_t seed)> make_agent;
  std::function<std::int64_t(const std::any& config)> learning_starts;  // the step learning starts at
  // Data-parallel training over `ranks` processes: the config becomes one rank's share; returns
  // the problem ("" if none). Empty for algorithms that do not train data-parallel.
  std::function<std::string(std::any& config, int ranks)> split_for_ranks;
};

// Every algorithm, in registration order (td3, sac, ppo): the order of their keys in a config.
const std::vector<Algorithm>& algorithms();
// The entry of `name`; std::invalid_argument "unknown algorithm 'x' (expected td3, sac or ppo)".
const Algorithm& algorithm(const std::string& name);
// Every registered algorithm's configuration, by name, each a std::any holding its config struct
// (a RunConfig's; default-constructed: the defaults). Assignment assigns each struct in place —
// ConfigFields taken from the assigned-to object keep pointing at its values, as they do into a
// plain struct member.
class AlgorithmConfigs {
 public:
  AlgorithmConfigs();
  AlgorithmConfigs(const AlgorithmConfigs&) = default;
  AlgorithmConfigs(AlgorithmConfigs&&) = default;
  AlgorithmConfigs& operator=(const AlgorithmConfigs& other);
  AlgorithmConfigs& operator=(AlgorithmConfigs&& other) { return *this = static_cast<const AlgorithmConfigs&>(other); }
  ~AlgorithmConfigs() = default;
  std::any& at(const std::string& name) { return configs_.at(name); }
  const std::any& at(const std::string& name) const { return configs_.at(name); }
  std::size_t size() const { return configs_.size(); }
 private:
  std::map<std::string, std::any> configs_;
};

// {"td3", "sac", "ppo"}: the names a run config, a policy file or a sweep file may give.
const std::vector<std::string>& algorithm_names();
bool is_algorithm(const std::string& name);
// "td3, sac or ppo", for messages.
std::string algorithm_choices();

}  // namespace docksim::agents
