// docksim figures — videos of trajectories. See docksim/figure_video.h.
#include "docksim/figure_video.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

namespace docksim {

FigureVideoResult write_figure_video(const ScenarioDef& s, const std::vector<TrajectoryData>& trajectories,
                                     const FigureVideoOptions& o, const std::string& path) {
  const auto format = video_format_from_path(path);
  if (!format) throw std::invalid_argument(fmt::format("--out: {}: a video is .mp4 or .gif", path));
  if (trajectories.empty())
    throw std::invalid_argument("--animate needs a trajectory (--trajectory CSV or --run DIR)");
  const double speed = o.speed.value_or(s.sim.control_step * o.fps);
  if (!(speed > 0) || !std::isfinite(speed))
    throw std::invalid_argument(fmt::format("--speed: {} is invalid (expected > 0)", speed));
  if (!(o.hold_s >= 0)) throw std::invalid_argument(fmt::format("video: hold {} s is invalid", o.hold_s));

  // ---- the scene once, at the end; the camera's view fixed from it ----
  double t0 = trajectories.front().t.front(), t1 = trajectories.front().t.back();
  for (const auto& t : trajectories) t0 = std::min(t0, t.t.front()), t1 = std::max(t1, t.t.back());
  FigureOptions fo = o.figure;
  fo.vehicle_time.reset();
  Figure fig = build_figure(s, trajectories, fo);
  set_figure_time(fig, s, trajectories, fo, t1);
  auto camera = [&] {
    CameraDef cam = figure_camera(fig, o.camera, o.width, o.height);
    cam.samples = o.samples;
    cam.fog = o.fog;
    if (o.docking_view) cam.view_bounds_W = docking_view_bounds(fig);
    return cam;
  };
  const CameraDef fixed = camera();
  VideoSettings vs;
  vs.format = *format;
  vs.width = o.width;
  vs.height = o.height;
  vs.fps = o.fps;
  Image last;  // the end: the GIF palette's hint, and the held frames
  vs.palette_hints = {&last};
  auto writer = open_video(path, vs);  // checks the settings; the hint is read at the first frame
  Renderer renderer;                   // one context, one font, for every frame
  renderer.render(fig.scene, fixed, last);

  // ---- frames: the figure moved to each time, rendered into one reused image ----
  const double dt = speed / o.fps;
  const long n = std::max(1L, long(std::ceil((t1 - t0) / dt - 1e-9)));
  Image image;
  for (long k = 0; k < n; ++k) {
    set_figure_time(fig, s, trajectories, fo, t0 + double(k) * dt);
    renderer.render(fig.scene, o.camera == CameraDef::Kind::kChase ? camera() : fixed, image);
    writer->add_frame(image);
  }
  const long hold = std::max(1L, long(std::lround(o.hold_s * o.fps)));
  for (long k = 0; k < hold; ++k) writer->add_frame(last);  // the end, with its banner
  writer->finish();
  FigureVideoResult r;
  r.frames = writer->frames();
  r.duration_s = double(r.frames) / o.fps;
  r.speed = speed;
  r.codec = writer->codec();
  return r;
}

std::vector<std::string> write_episode_videos(const ScenarioDef& s, const std::vector<TrajectoryData>& trajectories,
                                              const std::string& out_dir, const FigureVideoOptions& o,
                                              const std::string& ext) {
  std::filesystem::create_directories(out_dir);
  std::vector<std::string> written;
  for (std::size_t i = 0; i < trajectories.size(); ++i) {
    const int n = trajectories[i].episode >= 0 ? trajectories[i].episode : int(i);
    FigureVideoOptions oi = o;
    oi.figure.first_colour = i;  // the colour the episode has in the overview
    const std::string path = (std::filesystem::path(out_dir) / fmt::format("episode_{:03d}.{}", n, ext)).string();
    write_figure_video(s, {trajectories[i]}, oi, path);
    written.push_back(path);
  }
  return written;
}

}  // namespace docksim
