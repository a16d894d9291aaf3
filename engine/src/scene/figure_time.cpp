// docksim figures — the time-dependent part of a figure: paths up to a time, the vehicle there,
// its sonar fans, the contacts so far and the text. See set_figure_time in docksim/scene_builder.h.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "docksim/kinematics.h"
#include "docksim/render_shapes.h"
#include "docksim/scene_builder.h"
#include "docksim/sonar.h"
#include "docksim/sonar_rays.h"
#include "figure_style.h"

namespace docksim {
namespace {

using namespace figure_detail;

// The vehicle: capsule hull, and cruciform tail fins so its heading reads in a top view.
void add_vehicle(RenderScene& scene, const VehicleDef& v, const BodyPose& pose) {
  double length = v.hull.length, diameter = v.hull.diameter;
  Eigen::Vector3d center = v.hull.center_B;
  if (!(length > 0 && diameter > 0)) {  // no hull in the file: from the nose, or 1 m
    length = std::max(2.0 * v.nose_B.norm(), 1.0);
    diameter = 0.1 * length;
    center.setZero();
  }
  scene.meshes.push_back(make_capsule(length, diameter, center, pose.R_WB, pose.p_W, kHull, 40));
  const double r = 0.5 * diameter, rear = center.x() - 0.5 * length + 0.35 * r;
  const double chord = std::min(0.12 * length, 4 * r), span = 1.9 * r, thick = 0.06 * r;
  const Eigen::Vector3d p_fin = pose.p_W + pose.R_WB * Eigen::Vector3d(0, center.y(), center.z());
  scene.meshes.push_back(make_loft({{rear, span, thick}, {rear + chord, 0.9 * r, thick}},
                                   pose.R_WB, p_fin, kFins));
  scene.meshes.push_back(make_loft({{rear, thick, span}, {rear + chord, thick, 0.9 * r}},
                                   pose.R_WB, p_fin, kFins));
}

// The nose path of a trajectory up to time t: the rows before it and the point at t, linearly
// interpolated (a time before the first row: the first point alone).
std::vector<Eigen::Vector3d> path_until(const TrajectoryData& traj, double t) {
  const auto& T = traj.t;
  if (t >= T.back()) return traj.nose_W;
  const std::size_t j = std::size_t(std::upper_bound(T.begin(), T.end(), t) - T.begin());  // first row after t
  std::vector<Eigen::Vector3d> out(traj.nose_W.begin(), traj.nose_W.begin() + std::ptrdiff_t(j));
  if (j == 0) return {traj.nose_W.front()};
  const double dt = T[j] - T[j - 1], a = dt > 0 ? (t - T[j - 1]) / dt : 0.0;
  if (a > 0) out.push_back((1 - a) * traj.nose_W[j - 1] + a * traj.nose_W[j]);
  return out;
}

// The row at or before t (the scan held at t), or 0.
std::size_t row_at(const TrajectoryData& traj, double t) {
  const std::size_t j = std::size_t(std::upper_bound(traj.t.begin(), traj.t.end(), t) - traj.t.begin());
  return j == 0 ? 0 : j - 1;
}

// Sonar fans of the first trajectory at t: the recorded scan held at t, drawn from the pose it was
// taken at; for sensors the file did not record, a noise-free scan of the map at the pose at t.
// Returns whether any fan was recomputed.
bool add_sonar(RenderScene& scene, const ScenarioDef& s, const TrajectoryData& traj, const BodyPose& pose_t,
               double t) {
  bool recomputed = false;
  SonarRayStyle style;
  style.hit_rgba = kSonarHit;
  style.miss_rgba = kSonarMiss;
  for (std::size_t k = 0; k < s.sensors.size(); ++k) {
    const SonarDef& def = s.sensors[k].sonar;
    const auto track = std::find_if(traj.sonar.begin(), traj.sonar.end(), [&](auto& tr) { return tr.sensor == k; });
    std::vector<RenderPolyline> rays;
    if (track != traj.sonar.end()) {
      const std::size_t row = row_at(traj, t);
      const BodyPose at_row = pose_at(traj, traj.t[row]);
      rays = sonar_ray_polylines(def, at_row.p_W, at_row.R_WB, track->ranges[row], style);
    } else {
      std::vector<double> ranges(std::size_t(def.beams));
      Sonar(def, scenario_map(s)).scan_noiseless(pose_t.p_W, Eigen::Quaterniond(pose_t.R_WB), ranges);
      rays = sonar_ray_polylines(def, pose_t.p_W, pose_t.R_WB, ranges, style);
      recomputed = true;
    }
    for (auto& r : rays) {
      r.fit = false;  // a 15 m beam must not move the view
      scene.polylines.push_back(std::move(r));
    }
  }
  return recomputed;
}

std::string fmt_time(double t) { return fmt::format("t = {:.1f} s", t); }

}  // namespace

float figure_detail::contact_radius_px(double impulse_Ns) {
  return float(std::clamp(4.0 * std::sqrt(std::max(impulse_Ns, 0.0) / 10.0), 1.5, 16.0));
}

void set_figure_time(Figure& fig, const ScenarioDef& s, const std::vector<TrajectoryData>& trajectories,
                     const FigureOptions& o, double t) {
  RenderScene& scene = fig.scene;
  scene.meshes.resize(fig.static_meshes);
  scene.polylines.resize(fig.static_polylines);
  scene.points.clear();
  scene.annotations = RenderAnnotations{};
  fig.vehicle.reset();
  fig.time = t;

  // ---- nose paths up to t; the end marker once a path has ended ----
  int ended = 0, docked = 0;
  for (std::size_t i = 0; i < trajectories.size(); ++i) {
    const TrajectoryData& traj = trajectories[i];
    RenderPolyline line;
    line.points = path_until(traj, t);
    line.rgba = trajectory_colour(o.first_colour + i);
    const bool over = t >= traj.t.back(), ok = trajectory_docked(traj, s);
    line.end_marker = over;
    line.end_rgba = ok ? kDocked : kFailed;
    line.width_px = o.line_width_px;
    line.marker_px = o.marker_px;
    scene.polylines.push_back(std::move(line));
    ended += over;
    docked += over && ok;
  }

  // ---- vehicle and its sonar on the first trajectory ----
  bool sonar_drawn = false, sonar_recomputed = false;
  if (o.vehicle && !trajectories.empty()) {
    const TrajectoryData& first = trajectories.front();
    fig.vehicle = pose_at(first, std::clamp(t, first.t.front(), first.t.back()));
    fig.vehicle_mesh = scene.meshes.size();
    add_vehicle(scene, s.vehicle, *fig.vehicle);
    if (o.sonar && !s.sensors.empty()) {
      sonar_recomputed = add_sonar(scene, s, first, *fig.vehicle, std::min(t, first.t.back()));
      sonar_drawn = true;
    }
  }

  // ---- contacts before t ----
  bool contacts_drawn = false;
  if (o.contacts)
    for (const TrajectoryData& traj : trajectories)
      for (const auto& c : traj.contacts)
        if (c.t <= t + 1e-9) {
          scene.points.push_back({c.p_W, contact_radius_px(c.impulse), kContact});
          contacts_drawn = true;
        }

  if (!o.legend) return;
  // ---- title, time, banner, legend ----
  RenderAnnotations& a = scene.annotations;
  a.axes = true;
  a.title = s.name;
  const std::string controller = trajectories.empty() ? "" : trajectories.front().controller;
  if (!controller.empty()) a.title += " · " + controller;
  if (trajectories.size() == 1) {
    const TrajectoryData& traj = trajectories.front();
    if (traj.episode >= 0) a.title += fmt::format(" · episode {}", traj.episode);
    a.time_stamp = fmt_time(std::min(t, traj.t.back()));
    if (ended == 0) {
      a.banner = "not docked yet";
      a.banner_rgba = kBannerRunning;
    } else {
      a.banner = docked ? "DOCKED" : "NOT DOCKED";
      if (!docked && !traj.end_reason.empty()) a.banner += " (" + traj.end_reason + ")";
      a.banner_rgba = docked ? kBannerDocked : kBannerFailed;
    }
  } else if (!trajectories.empty()) {
    a.title += fmt::format(" · {} episodes", trajectories.size());
    a.subtitle = o.vehicle ? "the vehicle on the first path" : "";
    if (o.vehicle_time) a.time_stamp = fmt_time(t);
    a.banner = ended == int(trajectories.size()) ? fmt::format("{} of {} docked", docked, ended)
                                                 : fmt::format("{} of {} ended, {} docked", ended, trajectories.size(), docked);
    a.banner_rgba = kBannerRunning;
  }
  a.legend = fig.static_legend;
  for (auto& e : moving_legend(s, trajectories, o, sonar_drawn, sonar_recomputed, contacts_drawn))
    a.legend.push_back(std::move(e));
}

}  // namespace docksim
