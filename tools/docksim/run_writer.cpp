#include "run_writer.h"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "docksim/trajectory_io.h"
#include "docksim/agents/episode_json.h"

namespace docksim::cli {

RunWriter::RunWriter(std::string dir) : dir_(std::move(dir)) {
  std::filesystem::create_directories(std::filesystem::path(dir_) / "episodes");
}

void RunWriter::begin_episode(const DockingEnv& env, int index) {
  episode_ = index;
  episode_file_ = std::make_unique<AtomicFile>(fmt::format("{}/episodes/episode_{:03d}.csv", dir_, index));
  std::vector<std::string> cols = trajectory_columns(env.model().vehicle);
  n_actions_ = env.action_space().size();
  for (const auto& name : env.action_space().names) cols.push_back("cmd_" + name);
  for (const char* c : {"nose_x", "nose_y", "nose_z", "reward"}) cols.push_back(c);
  for (const auto& term : reward_terms(env.scenario().task.reward, env.model().sim.mode)) cols.push_back(term.name);
  for (const SensorDef& d : env.scenario().sensors)  // held ranges [m], max_range = no return
    for (int b = 0; b < d.sonar.beams; ++b) cols.push_back("range_" + d.name + "_" + beam_index_text(b, d.sonar.beams));
  write_csv_header(episode_file_->out(), cols);
}

void RunWriter::write_row(const DockingEnv& env, const StepResult& r, std::span<const double> action) {
  auto& out = episode_file_->out();
  write_trajectory_values(out, env.model(), env.state());
  for (std::size_t i = 0; i < n_actions_; ++i) out << ',' << format_double(action.empty() ? 0.0 : action[i]);
  const Vec3 nose = env.nose_rel_S();
  out << ',' << format_double(nose.x()) << ',' << format_double(nose.y()) << ',' << format_double(nose.z()) << ','
      << format_double(r.reward);
  for (const auto& term : r.info.reward_terms) out << ',' << format_double(term.value);
  for (std::size_t k = 0; k < env.sensor_count(); ++k)
    for (double range : env.sonar_scan(k).ranges) out << ',' << format_double(range);
  out << '\n';
}

void RunWriter::record(const DockingEnv& env, const StepResult& r, std::span<const double> action) {
  // A diverged step left the state at the step's start (simulator.h): no row for it, so the
  // trajectory ends at the last finite state; events.csv says "diverged".
  if (env.state().status == SimStatus::kOk) write_row(env, r, action);
  for (const ContactEvent& c : env.state().contact_events)
    event_rows_.push_back(fmt::format("{},{},contact,{},{},{},{},{},{},{},{},{}", episode_, format_double(c.t),
                                      format_double(c.point_W.x()), format_double(c.point_W.y()),
                                      format_double(c.point_W.z()), format_double(c.normal_W.x()),
                                      format_double(c.normal_W.y()), format_double(c.normal_W.z()),
                                      format_double(c.impulse), format_double(c.speed),
                                      to_string(env.contact_classifier().classify(c))));
  if (r.terminated || r.truncated) {
    const Vec3 p = env.state().body.p_W;
    event_rows_.push_back(fmt::format("{},{},{},{},{},{},,,,,,", episode_, format_double(env.state().t),
                                      to_string(r.info.reason), format_double(p.x()), format_double(p.y()),
                                      format_double(p.z())));
  }
}

void RunWriter::end_episode(const agents::EpisodeRecord&, const DockingEnv&) {
  episode_file_->commit();
  episode_file_.reset();
}

void RunWriter::finish(const std::string& scenario, const std::string& controller, std::uint64_t seed,
                       const std::vector<agents::EpisodeRecord>& records, const agents::RunSummary& s) {
  {
    AtomicFile ev(dir_ + "/events.csv");
    ev.out() << "episode,t,event,x,y,z,nx,ny,nz,impulse,speed,zone\n";
    for (const auto& row : event_rows_) ev.out() << row << '\n';
    ev.commit();
  }
  nlohmann::json j;
  j["scenario"] = scenario;
  j["controller"] = controller;
  j["seed"] = seed;
  agents::add_summary_json(j, s);
  j[agents::kRecordsKey] = nlohmann::json::array();
  for (const auto& r : records) j[agents::kRecordsKey].push_back(agents::episode_json(r));
  AtomicFile f(dir_ + "/summary.json");
  f.out() << j.dump(2) << '\n';
  f.commit();
}

}  // namespace docksim::cli
