// docksim Python extension — render(): the current episode as an RGB picture in memory.
// The episode so far becomes a TrajectoryData (scene_builder.h) and is drawn like `docksim
// render` draws a trajectory file: station, docking region, success zone, workspace, the nose's
// path, the vehicle at its current pose, current, seabed. OSMesa stays in docksim_render.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "docksim/env.h"
#include "docksim/scene_builder.h"

namespace docksim::python {

// The poses of one episode, one row per observation (reset, then every step).
class EpisodeTrail {
 public:
  void clear();
  void record(const DockingEnv& env);  // appends the environment's current state
  // The trail as a trajectory file would give it (nose positions included).
  TrajectoryData trajectory(bool docked) const;
  std::size_t size() const { return data_.t.size(); }

 private:
  TrajectoryData data_;
};

struct FrameOptions {
  int width = 640;                          // [px] 1..8192
  int height = 480;                         // [px] 1..8192
  CameraDef::Kind camera = CameraDef::Kind::kTop;
  int samples = 2;                          // supersampling per axis, 1..4
  bool docking_view = false;                // frame the station and docking region only
};

// Keeps one OSMesa context for every frame of an environment (made at the first frame).
class FrameRenderer {
 public:
  // Pixels, row-major from the top row, 3 bytes (RGB) each, width*height*3 bytes. The path ends
  // in a square once the episode has ended (green: docked, red: not). Throws
  // std::invalid_argument for bad sizes or an empty trail.
  std::vector<std::uint8_t> render(const ScenarioDef& scenario, const EpisodeTrail& trail, bool docked,
                                   bool ended, const FrameOptions& options);

 private:
  std::unique_ptr<Renderer> renderer_;
  Image image_;
};

}  // namespace docksim::python
