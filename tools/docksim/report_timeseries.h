// docksim report — time series of a run's episodes: per episode and over episodes.
//
// From each episodes/episode_NNN.csv (and the contact onsets of events.csv), one value per row
// (control step k, time t) of:
//   distance_m         |nose - goal| (x, y; and z in 6 DOF), as the reward's d
//   cross_track_m      distance of the nose from the docking axis (the line through the goal
//                      along x_S): |y| planar, sqrt(y^2 + z^2) in 6 DOF (station frame)
//   heading_error_rad  |yaw of the body in the station frame| (wrapped to [0, pi])
//   pitch_error_rad    |pitch in the station frame| (6 DOF only)
//   contacts           contact onsets so far in the episode (cumulative)
//   contact_impulse_Ns sum of the impulses of the onsets in (t_{k-1}, t_k] [N s]
//   cmd_<thruster>     the normalised command in [-1, 1] applied in the step that ended at row k
//   reward, r_<term>   the step reward and its terms (the run's reward type)
// Row 0 is the start (t = 0, before any step): commands and rewards are 0 there.
// Over episodes, per step k: the mean and the 10 % and 90 % quantiles (linear interpolation
// between order statistics, numpy's default) of the episodes that are still running at k (an
// episode that ended has no row k); the count n is written with them.
#pragma once

#include <string>
#include <vector>

#include "docksim/scenario.h"
#include "docksim/scene_builder.h"

namespace docksim::cli {

struct EpisodeSeries {
  int episode = 0;
  std::vector<double> t;                   // [s] one per row
  std::vector<std::vector<double>> value;  // value[q][row], q indexes TimeSeries::names
};

struct TimeSeries {
  std::vector<std::string> names;  // quantities, in the order above
  std::vector<EpisodeSeries> episodes;
};

struct StepStats {
  int n = 0;                        // episodes running at this step
  double mean = 0, p10 = 0, p90 = 0;
};

// Reads every episode of the listing and the contact onsets of DIR/events.csv (none if the file
// is absent). Throws LoadError naming file:line for a malformed file or a missing column.
TimeSeries read_time_series(const RunListing& run, const ScenarioDef& scenario);

// Mean and 10/90 % quantiles of xs (not empty).
StepStats step_stats(std::vector<double> xs);

// Writes DIR/timeseries.csv (episode,step,t,<names>) and DIR/timeseries_stats.csv
// (step,t,n,<name>_mean,<name>_p10,<name>_p90 ...), atomically; t of the stats is the step's time
// in the longest episode.
void write_time_series(const TimeSeries& ts, const std::string& dir);

// Draws DIR/timeseries_{state,commands,rewards}.png from those files (tools/plot_timeseries.py)
// and writes the report's section; returns the number of figures drawn. A failed plot is said in
// the section and in *error.
int write_time_series_section(std::ostream& md, const TimeSeries& ts, const std::string& figures_dir,
                              std::string* error);

}  // namespace docksim::cli
