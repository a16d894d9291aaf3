// docksim report — the summary.json fields whose names are changing (issue 18: `reason` → `end`,
// `energy_Ns` → an impulse and an energy), read in one place so a rename touches only this file.
// Each accepts the new name and the old one.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace docksim::cli {

// How a per-episode record ended ("success", "timeout", ...); "" if it does not say.
inline std::string episode_end(const nlohmann::json& e) {
  for (const char* key : {"end", "reason"})
    if (e.is_object() && e.contains(key) && e[key].is_string()) return e[key].get<std::string>();
  return "";
}

// Σ|thrust|·dt [N s] of one episode (key) or of the run's mean (mean_key); nullopt if absent.
inline std::optional<double> thrust_impulse_Ns(const nlohmann::json& j, bool mean) {
  const char* keys[2][2] = {{"thrust_impulse_Ns", "energy_Ns"}, {"mean_thrust_impulse_Ns", "mean_energy_Ns"}};
  for (const char* key : keys[mean ? 1 : 0])
    if (j.is_object() && j.contains(key) && j[key].is_number()) return j[key].get<double>();
  return std::nullopt;
}

}  // namespace docksim::cli
