// docksim run — the files a run leaves behind:
//   DIR/episodes/episode_NNN.csv  trajectory (simulate's columns) + cmd_<thruster> +
//                                 nose_x,nose_y,nose_z (station frame, relative to the goal) +
//                                 reward + one column per reward term
//   DIR/events.csv                episode,t,event,x,y,z,nx,ny,nz,impulse,speed,zone (contact
//                                 onsets, contact_quality.h, and how each episode ended)
//   DIR/summary.json              the run summary and one record per episode
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "docksim/csv_io.h"
#include "docksim/env.h"
#include "docksim/agents/rollout.h"

namespace docksim::cli {

class RunWriter {
 public:
  explicit RunWriter(std::string dir);
  void begin_episode(const DockingEnv& env, int index);
  void record(const DockingEnv& env, const StepResult& r, std::span<const double> action);
  void end_episode(const agents::EpisodeRecord& rec, const DockingEnv& env);
  // Writes events.csv and summary.json; call once after all episodes.
  void finish(const std::string& scenario, const std::string& controller, std::uint64_t seed,
              const std::vector<agents::EpisodeRecord>& records, const agents::RunSummary& summary);
  const std::string& dir() const { return dir_; }

 private:
  void write_row(const DockingEnv& env, const StepResult& r, std::span<const double> action);  // one trajectory row
  std::string dir_;
  std::unique_ptr<AtomicFile> episode_file_;
  std::vector<std::string> event_rows_;
  int episode_ = 0;
  std::size_t n_actions_ = 0;
};

}  // namespace docksim::cli
