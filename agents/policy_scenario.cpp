#include "docksim/agents/policy_scenario.h"

#include <algorithm>
#include <filesystem>
#include <vector>

#include <fmt/format.h>

#include "docksim/error.h"
#include "docksim/agents/sha256.h"

namespace docksim::agents {

namespace fs = std::filesystem;

std::string find_policy_scenario(const PolicyFile& p, const std::string& policy_path) {
  if (p.scenario_file.empty() && p.scenario_relative_to_policy.empty())
    throw LoadError({policy_path, 0, 0}, "scenario", "the policy records no scenario file: give --scenario");
  const fs::path home = fs::absolute(policy_path).parent_path().lexically_normal();
  std::vector<fs::path> candidates;
  auto add = [&](const fs::path& c) {
    const fs::path n = c.lexically_normal();
    if (std::find(candidates.begin(), candidates.end(), n) == candidates.end()) candidates.push_back(n);
  };
  if (!p.scenario_relative_to_policy.empty()) add(home / p.scenario_relative_to_policy);
  if (!p.scenario_file.empty()) {
    const fs::path f(p.scenario_file);
    if (f.is_absolute()) {
      add(f);
    } else {
      add(fs::absolute(f));
      for (fs::path d = home; !d.empty(); d = d.parent_path()) {
        add(d / f);
        if (d == d.parent_path()) break;
      }
    }
  }
  std::error_code ec;
  std::vector<std::pair<fs::path, std::string>> changed;  // existing candidates with other content
  for (const auto& c : candidates) {
    if (!fs::is_regular_file(c, ec)) continue;
    const std::string sha = sha256_file(c.string());
    if (p.scenario_sha256.empty() || sha == p.scenario_sha256) return c.string();
    changed.emplace_back(c, sha);
  }
  const std::string recorded = p.scenario_file.empty() ? p.scenario_relative_to_policy : p.scenario_file;
  if (!changed.empty())
    throw LoadError({policy_path, 0, 0}, "scenario",
                    fmt::format("the scenario file {} has changed since the policy was trained (sha256 {} recorded, {} "
                                "now): restore it, or give --scenario {} to evaluate on it as it is",
                                changed[0].first.string(), p.scenario_sha256.substr(0, 12),
                                changed[0].second.substr(0, 12), changed[0].first.string()));
  throw LoadError({policy_path, 0, 0}, "scenario",
                  fmt::format("the policy's scenario file '{}' is not found (from the policy's directory, the working "
                              "directory or the policy's parent directories): give --scenario",
                              recorded));
}

}  // namespace docksim::agents
