// The registry of algorithms (algorithms.h): one entry per algorithm, here and nowhere else.
#include "docksim/agents/algorithms.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "docksim/agents/ppo.h"
#include "docksim/agents/sac.h"
#include "docksim/agents/td3.h"

namespace docksim::agents {

namespace {

// An entry from an algorithm's config struct C, its keys, its cross-key problems and its agent.
template <class C, class AgentT>
Algorithm entry(ConfigFields (*fields)(C&, const std::string&), std::string (*problem)(const C&, bool)) {
  Algorithm a;
  a.name = C::kAlgorithm;
  a.defaults = C{};
  a.assign = [](std::any& to, const std::any& from) { std::any_cast<C&>(to) = std::any_cast<const C&>(from); };
  a.fields = [fields](std::any& c) { return fields(std::any_cast<C&>(c), std::string(C::kAlgorithm) + "."); };
  a.problem = [problem](const std::any& c, bool runs) { return problem(std::any_cast<const C&>(c), runs); };
  a.make_agent = [](const std::any& c, nn::Index obs_size, nn::Index action_size, std::uint64_t seed) -> std::unique_ptr<Agent> {
    return std::make_unique<AgentT>(std::any_cast<const C&>(c), obs_size, action_size, seed);
  };
  a.learning_starts = [](const std::any&) -> std::int64_t { return 0; };
  return a;
}

std::vector<Algorithm> registered() {
  std::vector<Algorithm> all;
  // TD3 and SAC: uniform random actions for learning_starts steps first.
  Algorithm td3 = entry<Td3Config, Td3Agent>(td3_fields, td3_config_problem);
  td3.learning_starts = [](const std::any& c) { return std::any_cast<const Td3Config&>(c).learning_starts; };
  all.push_back(std::move(td3));
  Algorithm sac = entry<SacConfig, SacAgent>(sac_fields, sac_config_problem);
  sac.learning_starts = [](const std::any& c) { return std::any_cast<const SacConfig&>(c).learning_starts; };
  all.push_back(std::move(sac));
  // PPO: on-policy from the first step; data-parallel over MPI ranks (trainer.h).
  Algorithm ppo = entry<PpoConfig, PpoAgent>(ppo_fields, ppo_config_problem);
  ppo.split_for_ranks = [](std::any& c, int ranks) { return ppo_split_for_ranks(std::any_cast<PpoConfig&>(c), ranks); };
  all.push_back(std::move(ppo));
  return all;
}

}  // namespace

const std::vector<Algorithm>& algorithms() {
  static const std::vector<Algorithm> all = registered();
  return all;
}

const Algorithm& algorithm(const std::string& name) {
  for (const Algorithm& a : algorithms())
    if (a.name == name) return a;
  throw std::invalid_argument(fmt::format("unknown algorithm '{}' (expected {})", name, algorithm_choices()));
}

AlgorithmConfigs::AlgorithmConfigs() {
  for (const Algorithm& a : algorithms()) configs_.emplace(a.name, a.defaults);
}

AlgorithmConfigs& AlgorithmConfigs::operator=(const AlgorithmConfigs& other) {
  if (this == &other) return *this;
  for (const Algorithm& a : algorithms()) a.assign(configs_.at(a.name), other.configs_.at(a.name));
  return *this;
}

const std::vector<std::string>& algorithm_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Algorithm& a : algorithms()) n.push_back(a.name);
    return n;
  }();
  return names;
}

bool is_algorithm(const std::string& name) {
  const auto& n = algorithm_names();
  return std::find(n.begin(), n.end(), name) != n.end();
}

std::string algorithm_choices() {
  const auto& n = algorithm_names();
  std::string s;
  for (std::size_t i = 0; i < n.size(); ++i) s += (i == 0 ? "" : i + 1 == n.size() ? " or " : ", ") + n[i];
  return s;
}

}  // namespace docksim::agents
