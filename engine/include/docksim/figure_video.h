// docksim — a video of trajectories (an episode, or several played together): the figure of
// scene_builder.h built once, moved to each frame's time (set_figure_time: the path up to that
// time, the vehicle, its sonar, the contacts so far, the time stamp and the docked / not docked
// banner), rendered with one kept Renderer and encoded as MP4 or GIF (docksim/video.h).
//
// Frame k shows time t0 + k * speed / fps up to the last row of the longest trajectory (which is
// always a frame), then that last frame is held for hold_s seconds of video. The default speed
// is one control step of the scenario per frame (0.5 s x 10 fps = 5x real time for the shipped
// scenarios). Top, side and iso views keep the view of the whole paths; chase follows the
// vehicle.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "docksim/render.h"
#include "docksim/scene_builder.h"
#include "docksim/video.h"

namespace docksim {

struct FigureVideoOptions {
  CameraDef::Kind camera = CameraDef::Kind::kTop;
  int width = 1280, height = 720;  // [px]
  int samples = 2;                 // supersampling per axis, 1..4
  bool fog = true;
  bool docking_view = false;       // frame the station and the docking region (--view docking)
  int fps = 10;                    // [1/s] frames per second of video
  std::optional<double> speed;     // [-] episode seconds per video second; default: control step x fps
  double hold_s = 1.0;             // [s] of video the last frame is held (the outcome banner)
  FigureOptions figure;            // what is drawn (vehicle_time is ignored)
};

struct FigureVideoResult {
  int frames = 0;           // frames written, held ones included
  double duration_s = 0.0;  // [s] of video
  double speed = 0.0;       // [-] the speed used
  std::string codec;        // as VideoWriter::codec()
};

// Throws std::invalid_argument for bad options (fps, speed <= 0, hold_s < 0, size, an odd MP4
// size, a file that is neither .mp4 nor .gif, no trajectory) before anything is written.
FigureVideoResult write_figure_video(const ScenarioDef& scenario, const std::vector<TrajectoryData>& trajectories,
                                     const FigureVideoOptions& options, const std::string& path);

// One video per trajectory, out_dir/episode_NNN.<ext> (NNN: the episode number, else the index;
// ext: "mp4" or "gif"), creating out_dir. Returns the files written.
std::vector<std::string> write_episode_videos(const ScenarioDef& scenario,
                                              const std::vector<TrajectoryData>& trajectories,
                                              const std::string& out_dir, const FigureVideoOptions& options = {},
                                              const std::string& ext = "mp4");

}  // namespace docksim
