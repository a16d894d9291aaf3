// docksim figures — reading trajectories and run directories. See docksim/scene_builder.h.
#include <algorithm>
#include <charconv>
#include <map>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "docksim/csv_io.h"
#include "docksim/error.h"
#include "docksim/kinematics.h"
#include "docksim/scene_builder.h"
#include "docksim/sensor_def.h"
#include "docksim/station.h"

namespace docksim {
namespace {

namespace fs = std::filesystem;

const char* const kEventColumns[] = {"episode", "t", "event", "x", "y", "z", "nx", "ny", "nz", "impulse", "speed", "zone"};

int column(const CsvTable& table, const std::string& name) {
  const auto it = std::find(table.header.begin(), table.header.end(), name);
  return it == table.header.end() ? -1 : int(it - table.header.begin());
}

// Orientation of the body relative to the station frame: (yaw, pitch) of R_SB.
Eigen::Vector3d euler_in_station(const StationFrame& frame, const Eigen::Vector3d& euler_W) {
  const Quat q_WB = quat_from_euler(euler_W.x(), euler_W.y(), euler_W.z());
  return euler_from_quat(Quat(frame.R_WS.transpose() * q_WB.toRotationMatrix()));
}

}  // namespace

TrajectoryData read_trajectory(const std::string& path, const ScenarioDef& scenario) {
  const CsvTable table = read_numeric_csv(path);
  static const char* kPose[] = {"t", "x", "y", "z", "phi", "theta", "psi"};
  int c[7];
  for (int i = 0; i < 7; ++i) {
    c[i] = column(table, kPose[i]);
    if (c[i] < 0)
      throw LoadError({path, 0, 0}, "header",
                      fmt::format("missing column '{}' (a trajectory needs t,x,y,z,phi,theta,psi)",
                                  kPose[i]));
  }
  const int nx = column(table, "nose_x"), ny = column(table, "nose_y"), nz = column(table, "nose_z");
  const int nose_cols = (nx >= 0) + (ny >= 0) + (nz >= 0);
  if (nose_cols != 0 && nose_cols != 3)
    throw LoadError({path, 0, 0}, "header",
                    "has some but not all of the columns nose_x,nose_y,nose_z (expected all three "
                    "or none)");
  if (table.rows.empty()) throw LoadError({path, 0, 0}, "", "no rows (expected at least one state)");

  TrajectoryData traj;
  traj.file = path;
  traj.nose_from_file = nose_cols == 3;
  const StationFrame frame = station_frame(scenario.station);
  const Vec3 goal_S = scenario.station.docking.goal_S;
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    const auto& r = table.rows[k];
    if (!traj.t.empty() && r[c[0]] < traj.t.back())
      throw LoadError({path, table.row_lines[k], c[0] + 1}, "t",
                      fmt::format("time goes backwards (got {}, after {})", r[c[0]], traj.t.back()));
    traj.t.push_back(r[c[0]]);
    traj.p_W.emplace_back(r[c[1]], r[c[2]], r[c[3]]);
    traj.euler.emplace_back(r[c[4]], r[c[5]], r[c[6]]);
    if (traj.nose_from_file)
      traj.nose_W.push_back(frame.to_world(goal_S + Vec3(r[nx], r[ny], r[nz])));
    else
      traj.nose_W.push_back(traj.p_W.back() +
                            quat_from_euler(r[c[4]], r[c[5]], r[c[6]]) * scenario.vehicle.nose_B);
  }
  // Sonar ranges as `docksim run` records them: range_<sensor>_<beam>, all beams of a sensor.
  for (std::size_t k = 0; k < scenario.sensors.size(); ++k) {
    const SensorDef& d = scenario.sensors[k];
    std::vector<int> cols;
    for (int b = 0; b < d.sonar.beams; ++b) cols.push_back(column(table, "range_" + d.name + "_" + beam_index_text(b, d.sonar.beams)));
    if (std::find(cols.begin(), cols.end(), -1) != cols.end()) continue;
    TrajectoryData::SonarTrack track;
    track.sensor = k;
    for (const auto& r : table.rows) {
      std::vector<double>& scan = track.ranges.emplace_back();
      for (int col : cols) scan.push_back(r[col]);
    }
    traj.sonar.push_back(std::move(track));
  }
  return traj;
}

bool docked_at_end(const TrajectoryData& traj, const ScenarioDef& scenario) {
  if (traj.t.empty()) return false;
  const StationFrame frame = station_frame(scenario.station);
  const Eigen::Vector3d e_S = euler_in_station(frame, traj.euler.back());
  return in_success_pose(scenario.station.docking, frame.to_station(traj.nose_W.back()), e_S.z(),
                         e_S.y(), scenario.sim.mode);
}

bool trajectory_docked(const TrajectoryData& traj, const ScenarioDef& scenario) {
  return traj.success ? *traj.success : docked_at_end(traj, scenario);
}

BodyPose pose_at(const TrajectoryData& traj, double t) {
  if (traj.t.empty()) throw std::invalid_argument(traj.file + ": trajectory has no rows");
  const double t0 = traj.t.front(), t1 = traj.t.back(), tol = 1e-9 * std::max(1.0, std::abs(t1));
  if (!std::isfinite(t) || t < t0 - tol || t > t1 + tol)
    throw std::invalid_argument(fmt::format(
        "--time {} is outside the trajectory {} (t from {} to {} s)", t, traj.file, t0, t1));
  t = std::clamp(t, t0, t1);
  // First row with time >= t; interpolate from the row before it.
  const std::size_t j = std::size_t(std::lower_bound(traj.t.begin(), traj.t.end(), t) - traj.t.begin());
  const std::size_t i = j == 0 ? 0 : j - 1, k = std::min(j, traj.t.size() - 1);
  const double dt = traj.t[k] - traj.t[i];
  const double a = dt > 0 ? (t - traj.t[i]) / dt : 1.0;
  auto q = [&](std::size_t n) {
    return quat_from_euler(traj.euler[n].x(), traj.euler[n].y(), traj.euler[n].z());
  };
  BodyPose pose;
  pose.p_W = (1 - a) * traj.p_W[i] + a * traj.p_W[k];
  pose.R_WB = q(i).slerp(a, q(k)).toRotationMatrix();
  return pose;
}

RunListing list_run(const std::string& dir) {
  RunListing run;
  run.dir = dir;
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw LoadError({dir, 0, 0}, "", "not a directory (expected a run directory from `docksim run`)");
  const fs::path episodes = fs::path(dir) / "episodes";
  const std::regex name(R"(episode_(\d+)\.csv)");
  std::vector<std::pair<int, std::string>> files;
  if (fs::is_directory(episodes, ec))
    for (const auto& entry : fs::directory_iterator(episodes)) {
      std::smatch m;
      const std::string file = entry.path().filename().string();
      if (entry.is_regular_file() && std::regex_match(file, m, name))
        files.emplace_back(std::stoi(m[1].str()), entry.path().string());
    }
  if (files.empty())
    throw LoadError({dir, 0, 0}, "",
                    "not a run directory (no episodes/episode_NNN.csv; expected the output of "
                    "`docksim run --out DIR`)");
  std::sort(files.begin(), files.end());
  for (const auto& [n, f] : files) {
    run.episodes.push_back(n);
    run.episode_files.push_back(f);
  }
  run.success.assign(files.size(), std::nullopt);
  run.end_reasons.assign(files.size(), "");

  const fs::path summary = fs::path(dir) / "summary.json";
  if (!fs::exists(summary, ec)) return run;
  std::ifstream in(summary);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw LoadError({summary.string(), 0, 0}, "", std::string("not valid JSON: ") + e.what());
  }
  if (j.contains("controller") && j["controller"].is_string()) run.controller = j["controller"].get<std::string>();
  if (j.contains("scenario") && j["scenario"].is_string()) {
    run.scenario_file = j["scenario"].get<std::string>();
    // A relative path is relative to where the run was started; failing that, to the run.
    if (fs::path(run.scenario_file).is_relative() && !fs::exists(run.scenario_file, ec))
      run.scenario_file = (fs::path(dir) / run.scenario_file).lexically_normal().string();
  }
  // The per-episode records (docs/outputs.md; "per_episode" in files written before "records"):
  // a file the summary does not list is not this run's (an older docksim left it) and is dropped.
  const char* key = j.contains("records") ? "records" : "per_episode";
  if (!j.contains(key) || !j[key].is_array()) return run;
  std::vector<bool> listed(run.episodes.size(), false);
  for (const auto& e : j[key]) {
    if (!e.is_object() || !e.contains("episode") || !e["episode"].is_number_integer()) continue;
    const auto it = std::find(run.episodes.begin(), run.episodes.end(), e["episode"].get<int>());
    if (it == run.episodes.end()) continue;
    const auto i = std::size_t(it - run.episodes.begin());
    listed[i] = true;
    if (e.contains("success") && e["success"].is_boolean()) run.success[i] = e["success"].get<bool>();
    for (const char* reason_key : {"reason", "end"})  // the end of the episode, under either name
      if (e.contains(reason_key) && e[reason_key].is_string()) run.end_reasons[i] = e[reason_key].get<std::string>();
  }
  RunListing kept;
  kept.dir = run.dir;
  kept.scenario_file = run.scenario_file;
  kept.controller = run.controller;
  for (std::size_t i = 0; i < listed.size(); ++i)
    if (listed[i]) {
      kept.episode_files.push_back(run.episode_files[i]);
      kept.episodes.push_back(run.episodes[i]);
      kept.success.push_back(run.success[i]);
      kept.end_reasons.push_back(run.end_reasons[i]);
    }
  if (kept.episodes.empty())
    throw LoadError({summary.string(), 0, 0}, "records",
                    "lists none of the episodes in episodes/ (the directory mixes two runs: run it again with --force)");
  return kept;
}

namespace {

// Contact rows of DIR/events.csv (episode,t,event,x,y,z,nx,ny,nz,impulse,speed,zone), by episode.
std::map<int, std::vector<TrajectoryData::Contact>> read_contacts(const std::string& dir) {
  std::map<int, std::vector<TrajectoryData::Contact>> out;
  const fs::path path = fs::path(dir) / "events.csv";
  std::error_code ec;
  if (!fs::exists(path, ec)) return out;
  std::ifstream in(path);
  std::string line;
  int line_no = 0;
  const std::string header = "episode,t,event,x,y,z,nx,ny,nz,impulse,speed,zone";
  while (std::getline(in, line)) {
    ++line_no;
    if (line_no == 1) {
      if (line != header)
        throw LoadError({path.string(), 1, 1}, "header", fmt::format("unexpected header (expected {})", header));
      continue;
    }
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::size_t pos = 0;
    for (std::size_t comma; (comma = line.find(',', pos)) != std::string::npos; pos = comma + 1)
      f.push_back(line.substr(pos, comma - pos));
    f.push_back(line.substr(pos));
    if (f.size() != 12)
      throw LoadError({path.string(), line_no, 1}, "",
                      fmt::format("expected 12 fields (got {})", f.size()));
    if (f[2] != "contact") continue;
    auto number = [&](int k) {
      double v = 0;
      const auto [end, err] = std::from_chars(f[k].data(), f[k].data() + f[k].size(), v);
      if (err != std::errc() || end != f[k].data() + f[k].size() || !std::isfinite(v))
        throw LoadError({path.string(), line_no, k + 1}, kEventColumns[k],
                        fmt::format("expected a finite number (got '{}')", f[k]));
      return v;
    };
    TrajectoryData::Contact c;
    c.t = number(1);
    c.p_W = Eigen::Vector3d(number(3), number(4), number(5));
    c.impulse = number(9);
    c.speed = number(10);
    c.zone = f[11];
    out[int(number(0))].push_back(c);
  }
  return out;
}

}  // namespace

std::vector<TrajectoryData> read_run(const RunListing& run, const ScenarioDef& scenario) {
  const auto contacts = read_contacts(run.dir);
  std::vector<TrajectoryData> out;
  for (std::size_t i = 0; i < run.episode_files.size(); ++i) {
    out.push_back(read_trajectory(run.episode_files[i], scenario));
    out.back().episode = run.episodes[i];
    out.back().success = run.success[i];
    out.back().controller = run.controller;
    if (i < run.end_reasons.size()) out.back().end_reason = run.end_reasons[i];
    if (auto it = contacts.find(run.episodes[i]); it != contacts.end()) out.back().contacts = it->second;
  }
  return out;
}

}  // namespace docksim
