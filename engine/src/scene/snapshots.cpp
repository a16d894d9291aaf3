// docksim figures — per-episode top views and the overview of a set of trajectories, rendered
// with one kept Renderer. See docksim/scene_builder.h.
#include <filesystem>

#include <fmt/format.h>

#include "docksim/scene_builder.h"

namespace docksim {

std::vector<std::string> write_snapshots(const ScenarioDef& scenario,
                                         const std::vector<TrajectoryData>& trajectories,
                                         const std::string& out_dir, const SnapshotOptions& o) {
  std::filesystem::create_directories(out_dir);
  Renderer renderer;
  std::vector<std::string> written;
  auto draw = [&](const Figure& fig, int w, int h, const std::string& name) {
    CameraDef cam = figure_camera(fig, CameraDef::Kind::kTop, w, h);
    cam.samples = o.samples;
    const std::string path = (std::filesystem::path(out_dir) / name).string();
    write_png(renderer.render(fig.scene, cam), path);
    written.push_back(path);
  };
  for (std::size_t i = 0; i < trajectories.size() && i < o.max_episodes; ++i) {
    FigureOptions fo;
    fo.first_colour = i;  // the colour it has in the overview
    fo.zones_on_top = true;
    const Figure fig = build_figure(scenario, {trajectories[i]}, fo);
    const int n = trajectories[i].episode >= 0 ? trajectories[i].episode : int(i);
    draw(fig, o.episode_width, o.episode_height, fmt::format("episode_{:03d}.png", n));
  }
  FigureOptions all;
  all.vehicle = false;
  all.zones_on_top = true;
  draw(build_figure(scenario, trajectories, all), o.overview_width, o.overview_height,
       "overview.png");
  return written;
}

}  // namespace docksim
