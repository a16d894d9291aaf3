// docksim report — time series of a run's episodes (see report_timeseries.h).
#include "report_timeseries.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "docksim/csv_io.h"
#include "docksim/error.h"
#include "docksim/kinematics.h"
#include "docksim/reward.h"
#include "docksim/station.h"
#include "report_python.h"

namespace docksim::cli {

namespace {

namespace fs = std::filesystem;

struct Onset {
  double t = 0, impulse = 0;
};

int column_of(const CsvTable& table, const std::string& name) {
  const auto it = std::find(table.header.begin(), table.header.end(), name);
  if (it == table.header.end())
    throw LoadError({table.file, 1, 0}, name, "missing column (written by `docksim run`)");
  return int(it - table.header.begin());
}

double parse_cell(const std::string& cell, const std::string& file, int line, int col, const char* key) {
  double v = 0;
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (ec != std::errc() || end != cell.data() + cell.size() || !std::isfinite(v))
    throw LoadError({file, line, col}, key, fmt::format("expected a finite number (got '{}')", cell));
  return v;
}

// Contact onsets of events.csv per episode (episode,t,event,x,y,z,nx,ny,nz,impulse,speed,zone).
std::map<int, std::vector<Onset>> read_onsets(const std::string& dir) {
  std::map<int, std::vector<Onset>> onsets;
  const std::string path = (fs::path(dir) / "events.csv").string();
  std::ifstream in(path);
  if (!in) return onsets;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (n == 1 || line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (cells.size() < 3 || cells[2] != "contact") continue;
    if (cells.size() < 10) throw LoadError({path, n, 0}, "", "a contact row needs 12 columns");
    const int episode = int(parse_cell(cells[0], path, n, 1, "episode"));
    onsets[episode].push_back({parse_cell(cells[1], path, n, 2, "t"), parse_cell(cells[9], path, n, 10, "impulse")});
  }
  return onsets;
}

EpisodeSeries episode_series(const std::string& file, int episode, const ScenarioDef& s,
                             const std::vector<std::string>& names, const std::vector<Onset>& onsets) {
  const CsvTable csv = read_numeric_csv(file);
  const bool six = s.sim.mode == Mode::kSixDof;
  const int ct = column_of(csv, "t"), cphi = column_of(csv, "phi"), cth = column_of(csv, "theta"),
            cpsi = column_of(csv, "psi"), cx = column_of(csv, "nose_x"), cy = column_of(csv, "nose_y"),
            cz = column_of(csv, "nose_z");
  // Columns copied as they are: cmd_*, reward, r_* (by name, from `names`).
  std::vector<int> copied(names.size(), -1);
  for (std::size_t q = 0; q < names.size(); ++q)
    if (names[q].rfind("cmd_", 0) == 0 || names[q] == "reward" || names[q].rfind("r_", 0) == 0)
      copied[q] = column_of(csv, names[q]);
  const StationFrame frame = station_frame(s.station);
  EpisodeSeries e;
  e.episode = episode;
  e.value.assign(names.size(), {});
  std::size_t next_onset = 0;
  int contacts = 0;
  for (const auto& row : csv.rows) {
    const double t = row[std::size_t(ct)];
    const Vec3 rel(row[std::size_t(cx)], row[std::size_t(cy)], row[std::size_t(cz)]);
    const Quat q_WB = quat_from_euler(row[std::size_t(cphi)], row[std::size_t(cth)], row[std::size_t(cpsi)]);
    const Vec3 e_S = euler_from_quat(Quat(frame.R_WS.transpose() * q_WB.toRotationMatrix()));
    double impulse = 0;
    for (; next_onset < onsets.size() && onsets[next_onset].t <= t; ++next_onset) {
      ++contacts;
      impulse += onsets[next_onset].impulse;
    }
    e.t.push_back(t);
    for (std::size_t q = 0; q < names.size(); ++q) {
      const std::string& name = names[q];
      double v = 0;
      if (copied[q] >= 0) v = row[std::size_t(copied[q])];
      else if (name == "distance_m") v = six ? rel.norm() : std::hypot(rel.x(), rel.y());
      else if (name == "cross_track_m") v = six ? std::hypot(rel.y(), rel.z()) : std::abs(rel.y());
      else if (name == "heading_error_rad") v = std::abs(wrap_angle(e_S.z()));
      else if (name == "pitch_error_rad") v = std::abs(wrap_angle(e_S.y()));
      else if (name == "contacts") v = contacts;
      else if (name == "contact_impulse_Ns") v = impulse;
      e.value[q].push_back(v);
    }
  }
  return e;
}

}  // namespace

TimeSeries read_time_series(const RunListing& run, const ScenarioDef& scenario) {
  TimeSeries ts;
  ts.names = {"distance_m", "cross_track_m", "heading_error_rad"};
  if (scenario.sim.mode == Mode::kSixDof) ts.names.push_back("pitch_error_rad");
  ts.names.insert(ts.names.end(), {"contacts", "contact_impulse_Ns"});
  // The command and reward-term columns of the first episode (every episode of a run has the
  // same header; a missing one is an error naming the file).
  const CsvTable first = read_numeric_csv(run.episode_files.at(0));
  for (const auto& h : first.header)
    if (h.rfind("cmd_", 0) == 0) ts.names.push_back(h);
  ts.names.push_back("reward");
  for (const auto& term : reward_term_names(scenario.task.reward, scenario.sim.mode))
    if (std::find(first.header.begin(), first.header.end(), term) != first.header.end()) ts.names.push_back(term);
  auto onsets = read_onsets(run.dir);
  for (std::size_t i = 0; i < run.episode_files.size(); ++i) {
    auto& ep = onsets[run.episodes[i]];
    std::stable_sort(ep.begin(), ep.end(), [](const Onset& a, const Onset& b) { return a.t < b.t; });
    ts.episodes.push_back(episode_series(run.episode_files[i], run.episodes[i], scenario, ts.names, ep));
  }
  return ts;
}

StepStats step_stats(std::vector<double> xs) {
  std::sort(xs.begin(), xs.end());
  StepStats s;
  s.n = int(xs.size());
  double sum = 0;
  for (double x : xs) sum += x;
  s.mean = sum / double(xs.size());
  auto quantile = [&](double q) {
    const double pos = q * double(xs.size() - 1);
    const std::size_t lo = std::size_t(std::floor(pos)), hi = std::min(lo + 1, xs.size() - 1);
    return xs[lo] + (pos - double(lo)) * (xs[hi] - xs[lo]);
  };
  s.p10 = quantile(0.1);
  s.p90 = quantile(0.9);
  return s;
}

void write_time_series(const TimeSeries& ts, const std::string& dir) {
  {
    AtomicFile f((fs::path(dir) / "timeseries.csv").string());
    f.out() << "episode,step,t";
    for (const auto& n : ts.names) f.out() << ',' << n;
    f.out() << '\n';
    for (const auto& e : ts.episodes)
      for (std::size_t k = 0; k < e.t.size(); ++k) {
        f.out() << e.episode << ',' << k << ',' << format_double(e.t[k]);
        for (const auto& v : e.value) f.out() << ',' << format_double(v[k]);
        f.out() << '\n';
      }
    f.commit();
  }
  std::size_t steps = 0, longest = 0;
  for (std::size_t i = 0; i < ts.episodes.size(); ++i)
    if (ts.episodes[i].t.size() > steps) steps = ts.episodes[longest = i].t.size();
  AtomicFile f((fs::path(dir) / "timeseries_stats.csv").string());
  f.out() << "step,t,n";
  for (const auto& n : ts.names) f.out() << ',' << n << "_mean," << n << "_p10," << n << "_p90";
  f.out() << '\n';
  for (std::size_t k = 0; k < steps; ++k) {
    int n = 0;
    for (const auto& e : ts.episodes) n += k < e.t.size();
    f.out() << k << ',' << format_double(ts.episodes[longest].t[k]) << ',' << n;
    for (std::size_t q = 0; q < ts.names.size(); ++q) {
      std::vector<double> xs;
      for (const auto& e : ts.episodes)
        if (k < e.t.size()) xs.push_back(e.value[q][k]);
      const StepStats s = step_stats(std::move(xs));
      f.out() << ',' << format_double(s.mean) << ',' << format_double(s.p10) << ',' << format_double(s.p90);
    }
    f.out() << '\n';
  }
  f.commit();
}

int write_time_series_section(std::ostream& md, const TimeSeries& ts, const std::string& figures_dir,
                              std::string* error) {
  md << "## Time series\n\n";
  if (ts.episodes.empty()) {
    md << "No episodes.\n\n";
    return 0;
  }
  write_time_series(ts, figures_dir);
  try {
    run_plot_script("plot_timeseries.py",
                    {"--series", (fs::path(figures_dir) / "timeseries.csv").string(), "--stats",
                     (fs::path(figures_dir) / "timeseries_stats.csv").string(), "--out-prefix",
                     (fs::path(figures_dir) / "timeseries").string()});
  } catch (const std::exception& e) {
    *error = e.what();
    md << "The time series could not be drawn: `" << *error << "`\n\n";
    return 0;
  }
  md << "Every episode over time (thin lines, one colour per episode), and over episodes: the "
        "mean (black) and the 10-90 % band of the episodes still running at that step (an "
        "episode that ended has no value; the last panel of the first figure counts them; where "
        "episodes end, the mean and band jump). The axis is time since the start [s] = step × "
        "control step, the same for every episode. Errors are relative to the station frame: "
        "distance of the nose to the goal, its distance from the docking axis (cross-track), the "
        "heading error (and pitch in 6 DOF); contacts counts contact onsets so far, with the "
        "impulse of the onsets in each step. The first row (t = 0) is the start, before any step: "
        "its commands and reward are 0. The numbers are in `figures/timeseries.csv` (per episode) "
        "and `figures/timeseries_stats.csv` (mean, p10, p90, n per step).\n\n"
     << "![Distance, cross-track and heading error, contacts over time](figures/timeseries_state.png)\n\n"
     << "![Thruster commands over time](figures/timeseries_commands.png)\n\n"
     << "![Reward and its terms over time](figures/timeseries_rewards.png)\n\n";
  return 3;
}

}  // namespace docksim::cli
