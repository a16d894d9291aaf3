#include "docksim/agents/episode_json.h"

#include <cmath>
#include <string>

namespace docksim::agents {

namespace {

nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

nlohmann::json episode_json(const EpisodeRecord& r) {
  nlohmann::json j = {{"run", r.run},
                      {"episode", r.index},
                      {"success", r.success},
                      {"reason", to_string(r.reason)},
                      {"steps", r.steps},
                      {"time_s", r.time},
                      {"return", r.ret},
                      {"thrust_impulse_Ns", r.thrust_impulse},
                      {"thrust_energy_J", r.thrust_energy},
                      {"final_distance_m", r.final_distance},
                      {"start_nose_m", {r.start_nose.x(), r.start_nose.y(), r.start_nose.z()}},
                      {"final_nose_m", {r.final_nose.x(), r.final_nose.y(), r.final_nose.z()}},
                      {"inside_capture", r.inside_capture},
                      {"arrival_speed_mps", num(r.arrival_speed)},
                      {"contacts", r.contact.onsets},
                      {"contact_time_s", r.contact.time_s},
                      {"max_impulse_Ns", r.contact.max_impulse},
                      {"first_contact_speed_mps", num(r.contact.first_speed)},
                      {"coefficients", {{"added_mass", r.coefficients.added_mass}, {"damping", r.coefficients.damping}}}};
  for (int z = 0; z < kContactZones; ++z)
    j[std::string("contacts_") + to_string(static_cast<ContactZone>(z))] = r.contact.by_zone[static_cast<std::size_t>(z)];
  return j;
}

void add_summary_json(nlohmann::json& j, const RunSummary& s) {
  j["episodes"] = s.episodes;
  j["docked"] = s.docked;
  j["success_rate"] = s.success_rate;
  j["mean_steps_to_goal"] = num(s.mean_steps_to_goal);
  j["mean_time_to_goal_s"] = num(s.mean_time_to_goal);
  j["mean_return"] = s.mean_return;
  j["std_return"] = s.std_return;
  j["total_contacts"] = s.total_contacts;
  j["mean_contacts"] = s.mean_contacts;
  j["mean_contact_time_s"] = s.mean_contact_time;
  j["max_impulse_Ns"] = s.max_impulse;
  j["mean_max_impulse_Ns"] = s.mean_max_impulse;
  j["mean_first_contact_speed_mps"] = num(s.mean_first_contact_speed);
  for (int z = 0; z < kContactZones; ++z)
    j[std::string("mean_contacts_") + to_string(static_cast<ContactZone>(z))] = s.mean_by_zone[static_cast<std::size_t>(z)];
  j["mean_arrival_speed_mps"] = num(s.mean_arrival_speed);
  j["mean_thrust_impulse_Ns"] = s.mean_thrust_impulse;
  j["mean_thrust_energy_J"] = s.mean_thrust_energy;
}

const nlohmann::json* records_of(const nlohmann::json& j) {
  if (!j.is_object()) return nullptr;
  for (const char* k : {kRecordsKey, "per_episode"})
    if (j.contains(k) && j[k].is_array()) return &j[k];
  return nullptr;
}

const nlohmann::json* field_of(const nlohmann::json& j, const std::string& key) {
  if (!j.is_object()) return nullptr;
  if (j.contains(key)) return &j[key];
  const std::string old = key == "thrust_impulse_Ns"        ? "energy_Ns"
                          : key == "mean_thrust_impulse_Ns" ? "mean_energy_Ns"
                                                            : "";
  if (!old.empty() && j.contains(old)) return &j[old];
  return nullptr;
}

}  // namespace docksim::agents
