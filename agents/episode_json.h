// docksim agents — the JSON of episode records and run summaries, one naming for every output
// (`docksim run`'s summary.json, `docksim eval`'s eval*.json): units in the key names.
#pragma once

#include <nlohmann/json.hpp>

#include "rollout.h"

namespace docksim::agents {

// {episode, success, reason, steps, time_s, return, energy_Ns, final_distance_m, start_nose_m, final_nose_m,
//  inside_capture, arrival_speed_mps, contacts, contact_time_s, max_impulse_Ns,
//  first_contact_speed_mps, contacts_outside, contacts_mouth, contacts_cone, contacts_bore,
//  contacts_map}; NaN becomes null.
nlohmann::json episode_json(const EpisodeRecord& r);

// {episodes, docked, success_rate, mean_steps_to_goal, mean_time_to_goal_s, mean_return,
//  std_return, total_contacts, mean_contacts, mean_contact_time_s, max_impulse_Ns,
//  mean_max_impulse_Ns, mean_first_contact_speed_mps, mean_contacts_<zone>,
//  mean_arrival_speed_mps, mean_energy_Ns} added to j.
void add_summary_json(nlohmann::json& j, const RunSummary& s);

}  // namespace docksim::agents
