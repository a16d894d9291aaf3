// docksim agents — the JSON of episode records and run summaries: one schema for every output
// (`docksim run`'s summary.json, `docksim eval`'s eval*.json), units in the key names, every
// field documented in docs/outputs.md.
#pragma once

#include <nlohmann/json.hpp>

#include "docksim/agents/rollout.h"

namespace docksim::agents {

// {run, episode, success, reason, steps, time_s, return, thrust_impulse_Ns, thrust_energy_J,
//  final_distance_m, start_nose_m, final_nose_m, inside_capture, arrival_speed_mps, contacts,
//  contact_time_s, max_impulse_Ns, first_contact_speed_mps, contacts_outside, contacts_mouth,
//  contacts_cone, contacts_bore, contacts_map}; NaN becomes null.
nlohmann::json episode_json(const EpisodeRecord& r);

// {episodes, docked, success_rate, mean_steps_to_goal, mean_time_to_goal_s, mean_return,
//  std_return, total_contacts, mean_contacts, mean_contact_time_s, max_impulse_Ns,
//  mean_max_impulse_Ns, mean_first_contact_speed_mps, mean_contacts_<zone>,
//  mean_arrival_speed_mps, mean_thrust_impulse_Ns, mean_thrust_energy_J} added to j.
void add_summary_json(nlohmann::json& j, const RunSummary& s);

// The key of the per-episode records ("records"; files written before it was one schema:
// summary.json's "per_episode"). Readers: records_of(j) is the array, or nullptr.
inline constexpr const char* kRecordsKey = "records";
const nlohmann::json* records_of(const nlohmann::json& j);
// A record's or summary's value under `key`, or under the name docksim wrote before
// (energy_Ns, mean_energy_Ns for the thrust impulse); nullptr if neither is there.
const nlohmann::json* field_of(const nlohmann::json& j, const std::string& key);

}  // namespace docksim::agents
