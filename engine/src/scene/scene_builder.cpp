// docksim figures — a scenario and its trajectories as a RenderScene. See docksim/scene_builder.h.
#include "docksim/scene_builder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "docksim/render_shapes.h"
#include "docksim/station.h"
#include "figure_style.h"

namespace docksim {
namespace {

using namespace figure_detail;

// Planar figures put the flat region a little below the trajectories (z is down), so the lines
// stay on top in the top view and the translucent sheets do not fight.
constexpr double kRegionDrop = 0.03;    // [m]
constexpr double kGoalZoneDrop = 0.015;  // [m]

// The goal tolerance of the paper box (the box clipped to the region) as loft sections in the
// goal's frame (x = -d).
std::vector<LoftSection> goal_zone_sections(const DockingDef& dock, bool planar) {
  std::vector<LoftSection> out;
  for (const PaperBoxSection& p : paper_box_sections(dock, planar ? Mode::kPlanar : Mode::kSixDof))
    out.push_back({-p.d, p.half_y, p.half_z});
  if (out.size() < 2) out.clear();
  return out;
}

// The capture volume as a solid in the world (planar: its x-y footprint as a flat polygon).
RenderMesh capture_mesh(const CaptureVolumeDef& c, const StationFrame& frame, bool planar, double drop,
                        const Eigen::Vector4f& rgba) {
  const Eigen::AlignedBox3d b = c.bounds();
  const Eigen::Vector3d centre(0.0, 0.5 * (b.min().y() + b.max().y()), 0.5 * (b.min().z() + b.max().z()));
  const Eigen::Vector3d offset_W = frame.to_world(planar ? Eigen::Vector3d(0, centre.y(), 0) : centre) +
                                   drop * Eigen::Vector3d(0, 0, 1);
  const double hy = 0.5 * b.sizes().y(), hz = planar ? 0.0 : 0.5 * b.sizes().z();
  if (c.shape == CaptureVolumeDef::Shape::kCylinder && !planar)
    return make_revolution({{c.x_min, 0.0}, {c.x_min, c.radius}, {c.x_max, c.radius}, {c.x_max, 0.0}}, 32,
                           frame.R_WS, offset_W, rgba);
  return make_loft({{b.min().x(), hy, hz}, {b.max().x(), hy, hz}}, frame.R_WS, offset_W, rgba);
}

// Top-view outline of the capture volume, closed, in the world at depth z_W.
RenderPolyline capture_outline(const CaptureVolumeDef& c, const StationFrame& frame, double z_W,
                               const Eigen::Vector4f& rgba) {
  const Eigen::AlignedBox3d b = c.bounds();
  RenderPolyline line;
  for (const auto& [x, y] : {std::pair{b.min().x(), b.min().y()}, {b.max().x(), b.min().y()},
                             {b.max().x(), b.max().y()}, {b.min().x(), b.max().y()}, {b.min().x(), b.min().y()}})
    line.points.push_back(frame.to_world(Eigen::Vector3d(x, y, 0.0)));
  for (auto& p : line.points) p.z() = z_W;
  line.rgba = rgba;
  line.width_px = 1.5f;
  line.start_marker = line.end_marker = false;
  return line;
}

// Top-view footprint of a loft in F (the outline of its widest extent in y), closed, in the
// world at depth z_W.
RenderPolyline footprint(const std::vector<LoftSection>& sections, const StationFrame& frame,
                         const Eigen::Vector3d& p_goal_S, double z_W, const Eigen::Vector4f& rgba) {
  RenderPolyline line;
  for (const auto& s : sections) line.points.push_back(frame.to_world(p_goal_S + Eigen::Vector3d(s.x, s.half_y, 0)));
  for (auto it = sections.rbegin(); it != sections.rend(); ++it)
    line.points.push_back(frame.to_world(p_goal_S + Eigen::Vector3d(it->x, -it->half_y, 0)));
  line.points.push_back(line.points.front());
  for (auto& p : line.points) p.z() = z_W;
  line.rgba = rgba;
  line.width_px = 1.5f;
  line.start_marker = line.end_marker = false;
  return line;
}

// The workspace box in S (planar: flat at the goal depth; an unbounded z likewise).
std::array<Eigen::Vector3d, 2> workspace_S(const ScenarioDef& s) {
  Eigen::Vector3d lo = s.task.workspace_min_S, hi = s.task.workspace_max_S;
  if (s.sim.mode == Mode::kPlanar || !std::isfinite(lo.z()) || !std::isfinite(hi.z()))
    lo.z() = hi.z() = s.station.docking.goal_S.z();
  return {lo, hi};
}

std::array<Eigen::Vector3d, 8> box_corners(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  std::array<Eigen::Vector3d, 8> c;
  for (int i = 0; i < 8; ++i)
    c[i] = Eigen::Vector3d((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                           (i & 4) ? hi.z() : lo.z());
  return c;
}

// An axis-aligned workspace (station not rotated) uses the renderer's box outline; a rotated
// one becomes closed polylines without markers.
void add_workspace(RenderScene& scene, const ScenarioDef& s, const StationFrame& frame) {
  const auto [lo, hi] = workspace_S(s);
  if (!lo.allFinite() || !hi.allFinite()) return;
  const bool aligned = (frame.R_WS - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-12;
  if (aligned) {
    scene.workspace_W = Eigen::AlignedBox3d(frame.to_world(lo), frame.to_world(hi));
    return;
  }
  const auto c = box_corners(lo, hi);
  auto line = [&](std::vector<int> idx) {
    RenderPolyline p;
    for (int i : idx) p.points.push_back(frame.to_world(c[i]));
    p.rgba = scene.workspace_rgba;
    p.width_px = 1.5f;
    p.start_marker = p.end_marker = false;
    scene.polylines.push_back(std::move(p));
  };
  line({0, 1, 3, 2, 0});
  if (hi.z() > lo.z()) {
    line({4, 5, 7, 6, 4});
    for (int i = 0; i < 4; ++i) line({i, i + 4});
  }
}

// Constant: its vector; Gauss-Markov: the vector of the channel means.
Eigen::Vector3d mean_current_W(const CurrentDef& c) {
  switch (c.type) {
    case CurrentType::kConstant:
      return c.velocity_W;
    case CurrentType::kGaussMarkov: {
      const double s = c.speed.mean, a = c.horizontal_angle.mean, b = c.vertical_angle.mean;
      return s * Eigen::Vector3d(std::cos(a) * std::cos(b), std::sin(a) * std::cos(b), std::sin(b));
    }
    default:
      return Eigen::Vector3d::Zero();
  }
}

// Arrow of fixed drawn length (14% of the workspace) east of the workspace's north-east corner
// (outside it, clear of the trajectories), labelled with the speed.
void add_current(RenderScene& scene, const ScenarioDef& s, const StationFrame& frame) {
  const Eigen::Vector3d v = mean_current_W(s.current);
  const double speed = v.norm();
  if (!(speed > 1e-9)) return;
  const auto [lo, hi] = workspace_S(s);
  Eigen::AlignedBox3d ws_W;
  for (const auto& p : box_corners(lo, hi)) ws_W.extend(frame.to_world(p));
  if (ws_W.isEmpty() || !ws_W.sizes().allFinite()) return;
  const Eigen::Vector3d size = ws_W.sizes();
  const double length = 0.14 * std::max({size.x(), size.y(), 1.0});
  const Eigen::Vector3d centre(ws_W.max().x() - 0.1 * size.x(), ws_W.max().y() + 0.12 * size.y(),
                               frame.to_world(s.station.docking.goal_S).z());
  RenderArrow arrow;
  arrow.vector_W = length * v / speed;
  arrow.origin_W = centre - 0.5 * arrow.vector_W;
  arrow.label = fmt::format("{:.3g} m/s", speed);
  scene.current = arrow;
}

}  // namespace

Eigen::Vector4f trajectory_colour(std::size_t i) {
  static const std::array<Eigen::Vector4f, 10> kPalette = {{
      {0.55f, 0.88f, 1.00f, 1.f},  // sky
      {1.00f, 0.55f, 0.15f, 1.f},  // orange
      {1.00f, 0.52f, 0.75f, 1.f},  // pink
      {0.80f, 0.65f, 1.00f, 1.f},  // lavender
      {0.45f, 0.95f, 0.88f, 1.f},  // aqua
      {1.00f, 0.78f, 0.60f, 1.f},  // peach
      {0.62f, 0.72f, 1.00f, 1.f},  // periwinkle
      {0.95f, 0.95f, 0.95f, 1.f},  // white
      {0.85f, 0.70f, 0.45f, 1.f},  // sand
      {0.93f, 0.60f, 0.93f, 1.f},  // orchid
  }};
  return kPalette[i % kPalette.size()];
}

std::optional<CameraDef::Kind> camera_kind_from_string(std::string_view name) {
  if (name == "top") return CameraDef::Kind::kTop;
  if (name == "side") return CameraDef::Kind::kSide;
  if (name == "iso") return CameraDef::Kind::kIso;
  if (name == "chase") return CameraDef::Kind::kChase;
  return std::nullopt;
}

const char* to_string(CameraDef::Kind kind) {
  switch (kind) {
    case CameraDef::Kind::kTop:
      return "top";
    case CameraDef::Kind::kSide:
      return "side";
    case CameraDef::Kind::kIso:
      return "iso";
    default:
      return "chase";
  }
}

Figure build_figure(const ScenarioDef& s, const std::vector<TrajectoryData>& trajectories,
                    const FigureOptions& o) {
  Figure fig;
  RenderScene& scene = fig.scene;
  const StationFrame frame = station_frame(s.station);
  const bool planar = s.sim.mode == Mode::kPlanar;
  const DockingDef& dock = s.station.docking;

  // ---- station ----
  if (s.station_mesh_W) {
    RenderMesh m;
    m.vertices = s.station_mesh_W->vertices;
    m.triangles = s.station_mesh_W->triangles;
    m.rgba = kStation;
    scene.meshes.push_back(std::move(m));
  }

  // ---- docking region and goal tolerance, in S with the apex at the goal ----
  const Eigen::Vector3d down_W(0, 0, 1);
  const Eigen::Vector3d p_goal_W = frame.to_world(dock.goal_S);
  const double len = dock.region.length;
  const std::vector<LoftSection> region = {
      {0.0, 0.0, 0.0},
      {-len, len * std::tan(dock.region.half_angle_y),
       planar ? 0.0 : len * std::tan(dock.region.half_angle_z)}};
  // The success zone: the capture volume, or the paper box clipped to the region.
  const bool capture = dock.success.type == SuccessType::kCapture && dock.capture.defined();
  const auto zone = o.goal_tolerance && !capture ? goal_zone_sections(dock, planar) : std::vector<LoftSection>{};
  scene.translucent.push_back(
      make_loft(region, frame.R_WS, p_goal_W + (planar ? kRegionDrop : 0.0) * down_W, kRegion));
  if (!zone.empty())
    scene.translucent.push_back(
        make_loft(zone, frame.R_WS, p_goal_W + (planar ? kGoalZoneDrop : 0.0) * down_W, kGoalZone));
  if (o.goal_tolerance && capture)
    scene.translucent.push_back(capture_mesh(dock.capture, frame, planar, planar ? kGoalZoneDrop : 0.0, kGoalZone));
  if (o.zones_on_top) {  // above the station and the region (z is down)
    double z_top = p_goal_W.z();
    for (const auto& m : scene.meshes)
      for (const auto& p : m.vertices) z_top = std::min(z_top, p.z());
    for (const auto& p : scene.translucent.front().vertices) z_top = std::min(z_top, p.z());
    z_top -= 0.1;
    scene.polylines.push_back(footprint(region, frame, dock.goal_S, z_top, kRegionLine));
    if (!zone.empty()) scene.polylines.push_back(footprint(zone, frame, dock.goal_S, z_top, kGoalZoneLine));
    if (o.goal_tolerance && capture) scene.polylines.push_back(capture_outline(dock.capture, frame, z_top, kGoalZoneLine));
  }

  fig.docking_W = s.station_mesh_W ? s.station_mesh_W->bounds() : Eigen::AlignedBox3d(p_goal_W, p_goal_W);
  for (const auto& p : scene.translucent.front().vertices) fig.docking_W.extend(p);

  // ---- workspace, current ----
  add_workspace(scene, s, frame);
  if (o.current) add_current(scene, s, frame);

  // ---- the map: obstacles and seabed ----
  if (o.obstacles)
    for (const TriangleMesh& m : s.obstacle_meshes_W) {
      RenderMesh r;
      r.vertices = m.vertices;
      r.triangles = m.triangles;
      r.rgba = kObstacle;
      scene.meshes.push_back(std::move(r));
    }
  const bool map_seabed = o.obstacles && (s.map_scene.seabed_depth || s.map_scene.seabed_mesh);
  if (o.obstacles && s.map_scene.seabed_mesh) {
    RenderMesh r;
    r.vertices = s.map_scene.seabed_mesh->vertices;
    r.triangles = s.map_scene.seabed_mesh->triangles;
    r.rgba = kMapSeabed;
    scene.meshes.push_back(std::move(r));
  }

  // ---- seabed: the map's flat seabed, else 3 m below the deepest thing drawn (half-metre step) ----
  double deepest = p_goal_W.z();
  for (const auto* list : {&scene.meshes, &scene.translucent})
    for (const auto& m : *list)
      for (const auto& p : m.vertices)
        if (std::isfinite(p.z())) deepest = std::max(deepest, p.z());
  for (const auto& l : scene.polylines)  // the outlines on top are never the deepest
    for (const auto& p : l.points)
      if (std::isfinite(p.z())) deepest = std::max(deepest, p.z());
  for (const auto& t : trajectories)
    for (const auto& p : t.nose_W)
      if (std::isfinite(p.z())) deepest = std::max(deepest, p.z());
  if (scene.workspace_W) deepest = std::max(deepest, scene.workspace_W->max().z());
  fig.seabed_depth_m = std::ceil((deepest + 3.0) * 2.0) / 2.0;
  if (map_seabed && s.map_scene.seabed_depth) fig.seabed_depth_m = *s.map_scene.seabed_depth;
  if (o.seabed && !(map_seabed && s.map_scene.seabed_mesh)) {
    scene.seabed = RenderSeabed{};
    scene.seabed->depth_m = fig.seabed_depth_m;
    scene.seabed->rgba = map_seabed ? kMapSeabed : kSeabed;
    scene.seabed->grid_rgba = map_seabed ? kMapSeabedGrid : kSeabedGrid;
  }

  // ---- the view fits the whole paths, whatever time is shown ----
  Eigen::AlignedBox3d paths_W;
  for (const auto& t : trajectories)
    for (const auto& p : t.nose_W)
      if (p.allFinite()) paths_W.extend(p);
  if (o.vehicle && !trajectories.empty())  // and the hull's tail along the first trajectory
    for (std::size_t k = 0; k < trajectories.front().p_W.size(); ++k) {
      const Eigen::Vector3d p = trajectories.front().p_W[k];
      const Eigen::Vector3d tail = p + (p - trajectories.front().nose_W[k]);
      if (p.allFinite() && tail.allFinite()) paths_W.extend(p).extend(tail);
    }
  if (!paths_W.isEmpty()) scene.fit_extra_W = paths_W;

  fig.static_meshes = scene.meshes.size();
  fig.static_polylines = scene.polylines.size();
  if (o.legend) fig.static_legend = static_legend(s, scene, map_seabed);
  if (o.vehicle_time && trajectories.empty())
    throw std::invalid_argument("--time needs a trajectory (--trajectory CSV or --run DIR)");
  double t = 0.0;
  if (o.vehicle_time) {
    t = *o.vehicle_time;
    pose_at(trajectories.front(), t);  // throws for a time outside the first trajectory
  } else if (!trajectories.empty()) {  // every path whole, the vehicle at the end of the first
    t = trajectories.front().t.back();
    for (const auto& traj : trajectories) t = std::max(t, traj.t.back());
  }
  set_figure_time(fig, s, trajectories, o, t);
  return fig;
}

Eigen::AlignedBox3d docking_view_bounds(const Figure& figure, double margin_m) {
  Eigen::AlignedBox3d box = figure.docking_W;
  if (figure.vehicle) {  // and the hull, if one is drawn
    const RenderMesh& hull = figure.scene.meshes[figure.vehicle_mesh];
    for (const auto& p : hull.vertices) box.extend(p);
  }
  box.extend(box.min() - Eigen::Vector3d(margin_m, margin_m, 0));
  box.extend(box.max() + Eigen::Vector3d(margin_m, margin_m, 0));
  return box;
}

CameraDef figure_camera(const Figure& figure, CameraDef::Kind kind, int width, int height) {
  CameraDef cam;
  cam.kind = kind;
  cam.width = width;
  cam.height = height;
  if (kind == CameraDef::Kind::kChase) {
    if (!figure.vehicle)
      throw std::invalid_argument(
          "--camera chase follows the vehicle: give a trajectory (--trajectory CSV or --run DIR)");
    cam.p_WB = figure.vehicle->p_W;
    cam.R_WB = figure.vehicle->R_WB;
  }
  return cam;
}

}  // namespace docksim
