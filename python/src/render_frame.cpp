#include "render_frame.h"

#include <stdexcept>

#include "docksim/kinematics.h"
#include "docksim/state.h"

namespace docksim::python {

void EpisodeTrail::clear() { data_ = TrajectoryData{}; }

void EpisodeTrail::record(const DockingEnv& env) {
  const Vec6 e = eta(env.state());
  const Vec3 p_W = e.head<3>();
  const Vec3 euler = e.tail<3>();
  data_.t.push_back(env.state().t);
  data_.p_W.push_back(p_W);
  data_.euler.push_back(euler);
  data_.nose_W.push_back(p_W + quat_from_euler(euler.x(), euler.y(), euler.z()) * env.model().vehicle.nose_B);
}

TrajectoryData EpisodeTrail::trajectory(bool docked) const {
  TrajectoryData t = data_;
  t.file = "<episode>";
  t.nose_from_file = true;
  t.success = docked;
  return t;
}

std::vector<std::uint8_t> FrameRenderer::render(const ScenarioDef& scenario, const EpisodeTrail& trail, bool docked,
                                                bool ended, const FrameOptions& o) {
  if (trail.size() == 0) throw std::invalid_argument("docksim: render() needs a reset() first (no episode yet)");
  FigureOptions fo;
  fo.zones_on_top = o.camera == CameraDef::Kind::kTop;
  fo.legend = false;  // frames for learning and Gymnasium's video recorders: the scene alone
  Figure figure = build_figure(scenario, {trail.trajectory(docked)}, fo);
  figure.scene.polylines[figure.static_polylines].end_marker = ended;  // the path: the first moving polyline
  CameraDef cam = figure_camera(figure, o.camera, o.width, o.height);
  cam.samples = o.samples;
  if (o.docking_view) cam.view_bounds_W = docking_view_bounds(figure);
  if (!renderer_) renderer_ = std::make_unique<Renderer>();
  renderer_->render(figure.scene, cam, image_);
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(image_.width) * image_.height * 3);
  for (std::size_t i = 0, n = rgb.size() / 3; i < n; ++i)
    for (int c = 0; c < 3; ++c) rgb[3 * i + c] = image_.rgba[4 * i + c];
  return rgb;
}

}  // namespace docksim::python
