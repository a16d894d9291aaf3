// docksim figures — the legend: one line for each kind of thing a figure draws. See figure_style.h.
#include <algorithm>

#include <fmt/format.h>

#include "docksim/station.h"
#include "figure_style.h"

namespace docksim::figure_detail {
namespace {

// A translucent colour made opaque enough to read as a swatch.
Eigen::Vector4f solid(Eigen::Vector4f c, float alpha = 0.85f) {
  c[3] = std::max(c[3], alpha);
  return c;
}

}  // namespace

std::vector<LegendEntry> static_legend(const ScenarioDef& s, const RenderScene& scene, bool map_seabed) {
  using Sw = LegendEntry::Swatch;
  std::vector<LegendEntry> out;
  if (s.station_mesh_W) out.push_back({Sw::kPatch, kStation, "station", 0});
  out.push_back({Sw::kPatch, solid(kRegion, 0.55f), "docking region", 0});
  const DockingDef& dock = s.station.docking;
  const bool capture = dock.success.type == SuccessType::kCapture && dock.capture.defined();
  out.push_back({Sw::kPatch, solid(kGoalZone),
                 capture ? "capture volume (docked: nose inside)" : "success box (paper)", 0});
  if (!s.obstacle_meshes_W.empty())
    out.push_back({Sw::kPatch, kObstacle, fmt::format("obstacles ({})", s.obstacle_meshes_W.size()), 0});
  if (map_seabed)
    out.push_back({Sw::kPatch, kMapSeabed,
                   s.map_scene.seabed_depth ? fmt::format("seabed, {:.3g} m deep", *s.map_scene.seabed_depth)
                                            : std::string("seabed (mesh)"),
                   0});
  if (scene.workspace_W) out.push_back({Sw::kLine, scene.workspace_rgba, "workspace", 0});
  if (scene.current)
    out.push_back({Sw::kArrow, scene.current->rgba, "current " + scene.current->label, 0});
  return out;
}

std::vector<LegendEntry> moving_legend(const ScenarioDef&, const std::vector<TrajectoryData>& trajectories,
                                       const FigureOptions& o, bool sonar_drawn, bool sonar_recomputed,
                                       bool contacts_drawn) {
  using Sw = LegendEntry::Swatch;
  std::vector<LegendEntry> out;
  if (trajectories.empty()) return out;
  constexpr std::size_t kMaxPaths = 4;  // more episodes: one line says how many colours follow
  for (std::size_t i = 0; i < std::min(trajectories.size(), kMaxPaths); ++i) {
    const int ep = trajectories[i].episode;
    out.push_back({Sw::kLine, trajectory_colour(o.first_colour + i),
                   ep >= 0 ? fmt::format("nose path, episode {}", ep)
                           : trajectories.size() == 1 ? std::string("nose path")
                                                      : fmt::format("nose path {}", i + 1),
                   0});
  }
  if (trajectories.size() > kMaxPaths)
    out.push_back({Sw::kLine, trajectory_colour(o.first_colour + kMaxPaths),
                   fmt::format("… {} more paths, one colour each", trajectories.size() - kMaxPaths), 0});
  out.push_back({Sw::kDisc, {0.9f, 0.9f, 0.9f, 1.f}, "start", 0});
  out.push_back({Sw::kSquare, kDocked, "end: docked", 0});
  out.push_back({Sw::kSquare, kFailed, "end: not docked", 0});
  if (o.vehicle) out.push_back({Sw::kPatch, kHull, "vehicle", 0});
  if (sonar_drawn) {
    out.push_back({Sw::kRay, kSonarHit, sonar_recomputed ? "sonar hit (recomputed, noise-free)" : "sonar beam and hit", 0});
    out.push_back({Sw::kLine, kSonarMiss, "sonar beam, no return", 0});
  }
  if (contacts_drawn)
    out.push_back({Sw::kDisc, kContact, "contact, area ∝ impulse (this: 10 N s)", contact_radius_px(10.0)});
  return out;
}

}  // namespace docksim::figure_detail
