// Checks of the success test against the station mesh: the capture volume is free space inside
// the mesh (within its bounds, through no wall, not inside the material), the hold time fits in
// an episode, and a paper box on a station with walls is flagged when it reaches outside the
// capture volume (a nose beside the station would count as docked).
#include <fmt/format.h>

#include "docksim/scenario.h"
#include "docksim/station_geometry.h"
#include "io/yaml_reader.h"
#include "scenario/scenario_internal.h"

namespace docksim {

namespace {

constexpr double kTouch = 1e-6;  // [m] the capture volume may touch the walls within this

std::string fmt_box(const Eigen::AlignedBox3d& b) {
  return fmt::format("x [{:.4g}, {:.4g}], y [{:.4g}, {:.4g}], z [{:.4g}, {:.4g}]", b.min().x(), b.max().x(), b.min().y(),
                     b.max().y(), b.min().z(), b.max().z());
}

}  // namespace

void check_success_test(ScenarioDef& s, const YamlNode& root) {
  const DockingDef& d = s.station.docking;
  const Mode mode = s.sim.mode;
  auto docking = [&]() { return root["station"]["docking"]; };
  if (d.success.hold_steps > s.task.max_steps)
    docking()["success"]["hold_steps"].fail(fmt::format(
        "longer than an episode (got {}, expected <= time.max_steps = {})", d.success.hold_steps, s.task.max_steps));

  const bool colliding = s.station_mesh_W && s.station.collisions;
  if (d.capture.defined()) {
    const YamlNode node = docking()["capture_volume"];
    if (!s.station_mesh_W)
      node.fail("a capture volume is free space inside the station, and there is no station mesh (expected station.mesh)");
    const StationGeometry g(*s.station_mesh_W, station_frame(s.station));
    const Eigen::AlignedBox3d cb = d.capture.bounds();
    Eigen::AlignedBox3d mb = g.bounds_S();
    mb.extend(mb.min() - Vec3::Constant(kTouch));
    mb.extend(mb.max() + Vec3::Constant(kTouch));
    if (!mb.contains(cb))
      node.fail(fmt::format("reaches outside the station mesh (got {}, expected within the mesh's bounds {} in the "
                            "station frame)", fmt_box(cb), fmt_box(g.bounds_S())));
    if (auto tri = g.capture_overlap(d.capture, kTouch)) {
      const auto& t = g.triangle_S(*tri);
      const Vec3 c = (t[0] + t[1] + t[2]) / 3.0;
      node.fail(fmt::format("cuts through the station's walls (got triangle {} of the mesh, centred at ({:.4g}, {:.4g}, "
                            "{:.4g}) in the station frame, inside it; expected free space inside the mesh, e.g. a "
                            "radius smaller than the bore's)", *tri, c.x(), c.y(), c.z()));
    }
    if (g.inside_material(cb.center()))
      node.fail(fmt::format("lies inside the station's material (got its centre ({:.4g}, {:.4g}, {:.4g}) inside the "
                            "closed mesh; expected free space such as the bore)", cb.center().x(), cb.center().y(),
                            cb.center().z()));
    if (d.success.type == SuccessType::kCapture && !d.capture.contains(d.goal_S, Mode::kSixDof))
      s.warnings.push_back(fmt::format("{}: station.docking.goal ({:g}, {:g}, {:g}) lies outside the capture volume: "
                                       "the reward leads elsewhere than the success test", s.file, d.goal_S.x(),
                                       d.goal_S.y(), d.goal_S.z()));
  }
  if (d.success.type == SuccessType::kPaperBox && colliding) {
    bool outside = !d.capture.defined();
    for (const PaperBoxSection& sec : paper_box_sections(d, mode))
      for (double sy : {-1.0, 1.0})
        for (double sz : {-1.0, 1.0})
          outside = outside || !d.capture.contains(d.goal_S + Vec3(-sec.d, sy * sec.half_y, sz * sec.half_z), mode);
    if (outside)
      s.warnings.push_back(fmt::format(
          "{}: the paper_box success test on a station with collisions {}: a nose beside the station can count as "
          "docked (declare station.docking.capture_volume and use success.type: capture)", s.file,
          d.capture.defined() ? "reaches outside the capture volume" : "has no capture volume to stay inside"));
  }
}

}  // namespace docksim
