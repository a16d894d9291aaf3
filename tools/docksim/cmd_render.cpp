// docksim render — a picture of a scenario with trajectories (files or a whole run directory),
// drawn off screen (OSMesa; no display, no GPU) and written as PNG; with --animate a video
// (MP4 or GIF) of them, one frame per time step.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <stdexcept>

#include <fmt/format.h>

#include "commands.h"
#include "docksim/error.h"
#include "docksim/figure_video.h"
#include "docksim/output_dir.h"
#include "docksim/scene_builder.h"

namespace docksim::cli {

namespace {

struct RenderOptions {
  std::string scenario;
  std::vector<std::string> trajectories;
  std::string run;
  std::string camera = "top";
  std::string view = "all";
  std::optional<double> time;
  std::string size = "1280x720";
  int samples = 2;
  bool no_fog = false;
  bool no_vehicle = false;
  bool no_legend = false;
  std::optional<int> episode;
  bool animate = false;
  std::optional<int> fps;
  std::optional<double> speed;
  std::string out;
};

constexpr int kMaxSizePx = 8192;

// "WxH" with 1 <= W, H <= 8192.
std::pair<int, int> parse_size(const std::string& text) {
  static const std::regex re(R"(\s*(\d{1,9})\s*[xX]\s*(\d{1,9})\s*)");
  std::smatch m;
  if (!std::regex_match(text, m, re))
    throw std::invalid_argument(fmt::format("--size: expected WxH in pixels, e.g. 1280x720 (got '{}')", text));
  const long w = std::stol(m[1].str()), h = std::stol(m[2].str());
  if (w < 1 || h < 1 || w > kMaxSizePx || h > kMaxSizePx)
    throw std::invalid_argument(fmt::format(
        "--size: {}x{} px is out of range (width and height must be 1..{})", w, h, kMaxSizePx));
  return {int(w), int(h)};
}

int render_command(const RenderOptions& o) {
  const auto kind = camera_kind_from_string(o.camera);
  if (!kind)
    throw std::invalid_argument(
        fmt::format("--camera: unknown camera '{}' (expected top, side, iso or chase)", o.camera));
  if (o.view != "all" && o.view != "docking")
    throw std::invalid_argument(fmt::format("--view: unknown view '{}' (expected all or docking)", o.view));
  const auto [width, height] = parse_size(o.size);
  if (o.samples < 1 || o.samples > 4)
    throw std::invalid_argument(fmt::format("--samples: {} is out of range (expected 1..4)", o.samples));

  // ---- still or video: the options that go with each, before anything is read ----
  const auto format = video_format_from_path(o.out);
  if (o.animate && !format)
    throw std::invalid_argument(fmt::format("--out: {}: --animate writes a video, FILE.mp4 or FILE.gif", o.out));
  if (!o.animate && format)
    throw std::invalid_argument(fmt::format("--out: {} is a video: add --animate (or write a .png)", o.out));
  if (!o.animate && (o.fps || o.speed)) throw std::invalid_argument("--fps and --speed go with --animate");
  if (o.animate && o.time) throw std::invalid_argument("--time is for a still picture; --animate shows every time");
  if (o.fps && (*o.fps < 1 || *o.fps > (format == VideoFormat::kGif ? 50 : 60)))
    throw std::invalid_argument(fmt::format("--fps: {} is out of range (expected 1..{})", *o.fps,
                                            format == VideoFormat::kGif ? 50 : 60));
  if (o.speed && !(*o.speed > 0 && *o.speed < 1e6))
    throw std::invalid_argument(fmt::format("--speed: {} is out of range (expected > 0)", *o.speed));
  if (format == VideoFormat::kMp4 && (width % 2 || height % 2))
    throw std::invalid_argument(fmt::format("--size: an MP4 needs an even width and height (got {}x{})", width, height));
  if (o.episode && o.run.empty()) throw std::invalid_argument("--episode picks an episode of --run DIR");

  std::optional<RunListing> run;
  if (!o.run.empty()) run = list_run(o.run);
  if (run && o.episode) {  // keep only that episode
    const auto it = std::find(run->episodes.begin(), run->episodes.end(), *o.episode);
    if (it == run->episodes.end())
      throw std::invalid_argument(fmt::format("--episode: {} has no episode {} (episodes/episode_{:03d}.csv)", o.run,
                                              *o.episode, *o.episode));
    const std::size_t i = std::size_t(it - run->episodes.begin());
    run->episodes = {run->episodes[i]};
    run->episode_files = {run->episode_files[i]};
    run->success = {run->success[i]};
    run->end_reasons = {run->end_reasons[i]};
  }
  std::string scenario_file = o.scenario;
  if (scenario_file.empty() && run) scenario_file = run->scenario_file;
  if (scenario_file.empty())
    throw std::invalid_argument(
        o.run.empty() ? "render: give a SCENARIO file (or --run DIR, whose summary.json names it)"
                      : "render: " + o.run + "/summary.json names no scenario; give the SCENARIO file");
  const ScenarioDef scenario = load_scenario(scenario_file);
  for (const auto& w : scenario.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());

  std::vector<TrajectoryData> trajectories;
  for (const auto& f : o.trajectories) trajectories.push_back(read_trajectory(f, scenario));
  if (run)
    for (auto& t : read_run(*run, scenario)) trajectories.push_back(std::move(t));

  FigureOptions fo;
  fo.vehicle = !o.no_vehicle || *kind == CameraDef::Kind::kChase;
  fo.vehicle_time = o.time;
  fo.zones_on_top = *kind == CameraDef::Kind::kTop;
  fo.legend = !o.no_legend;
  if (o.time && trajectories.empty())
    throw std::invalid_argument("--time needs a trajectory (--trajectory CSV or --run DIR)");
  if (o.animate && trajectories.empty())
    throw std::invalid_argument("--animate needs a trajectory (--trajectory CSV or --run DIR)");
  if (o.animate && *kind == CameraDef::Kind::kChase && o.no_vehicle)
    throw std::invalid_argument("--camera chase follows the vehicle: drop --no-vehicle");

  check_can_create(o.out, "--out");  // a read-only place fails before the frames are drawn
  const std::filesystem::path out(o.out);
  if (o.animate) {
    FigureVideoOptions vo;
    vo.camera = *kind;
    vo.width = width;
    vo.height = height;
    vo.samples = o.samples;
    vo.fog = !o.no_fog;
    vo.docking_view = o.view == "docking";
    vo.fps = o.fps.value_or(10);
    vo.speed = o.speed;
    vo.figure = fo;
    if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
    const FigureVideoResult r = write_figure_video(scenario, trajectories, vo, o.out);
    std::printf("wrote %s (%dx%d, %s view, %zu trajectories, %d frames: %.1f s at %d fps, %gx real time, %s)\n",
                o.out.c_str(), width, height, to_string(*kind), trajectories.size(), r.frames, r.duration_s, vo.fps,
                r.speed, r.codec.c_str());
    return 0;
  }
  const Figure figure = build_figure(scenario, trajectories, fo);
  CameraDef cam = figure_camera(figure, *kind, width, height);
  cam.samples = o.samples;
  cam.fog = !o.no_fog;
  if (o.view == "docking") cam.view_bounds_W = docking_view_bounds(figure);

  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  write_png(render(figure.scene, cam), o.out);
  int docked = 0;
  for (const auto& t : trajectories) docked += trajectory_docked(t, scenario);
  std::printf("wrote %s (%dx%d, %s view, %zu trajectories, %d docked)\n", o.out.c_str(), width, height,
              to_string(*kind), trajectories.size(), docked);
  return 0;
}

}  // namespace

Action add_render(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  app.add_option("scenario", o->scenario, "Scenario file (default with --run: the one its summary.json names)");
  app.add_option("--trajectory", o->trajectories,
                 "Trajectory CSV file(s) from simulate or run; the vehicle is drawn on the first");
  app.add_option("--run", o->run, "Run directory (from run/eval): all its episodes in one figure");
  app.add_option("--camera", o->camera, "top (orthographic, north up), side, iso or chase")->capture_default_str();
  app.add_option("--view", o->view, "all (everything drawn) or docking (station and docking region, 1 m around)")
      ->capture_default_str();
  app.add_option("--time", o->time,
                 "Time [s] shown: the vehicle there on the first trajectory, every path drawn up to it (default: "
                 "every path whole, the vehicle at the first one's last row)");
  app.add_option("--episode", o->episode, "With --run: only this episode (NNN of episodes/episode_NNN.csv)");
  app.add_option("--size", o->size, "Image size WxH [px], each 1..8192")->capture_default_str();
  app.add_option("--samples", o->samples, "Anti-aliasing: supersampling per axis, 1..4")->capture_default_str();
  app.add_flag("--no-fog", o->no_fog, "No underwater fog/tint");
  app.add_flag("--no-vehicle", o->no_vehicle, "Do not draw the vehicle (except for the chase camera)");
  app.add_flag("--no-legend", o->no_legend,
               "A clean picture: no title, time, banner, legend, view direction or axis triad (the scale bar stays)");
  app.add_flag("--animate", o->animate,
               "A video (--out FILE.mp4 or FILE.gif): the paths drawn up to each frame's time, the vehicle, time "
               "stamp and docked / not-docked banner; the last frame held 1 s. MP4: H.264 by libx264 in Debian's "
               "libavcodec (else MPEG-4 Part 2), even sizes only; GIF: one 255-colour palette (giflib)");
  app.add_option("--fps", o->fps, "With --animate: frames per second of video, 1..60 (GIF 1..50; default 10)");
  app.add_option("--speed", o->speed,
                 "With --animate: episode seconds per video second (default: one control step a frame, 5 for "
                 "the shipped 0.5 s step at 10 fps)");
  app.add_option("--out", o->out, "Output PNG file, or with --animate .mp4 / .gif (written atomically)")->required();
  return [o] { return render_command(*o); };
}

}  // namespace docksim::cli
