// docksim render — a picture of a scenario with trajectories (files or a whole run directory),
// drawn off screen (OSMesa; no display, no GPU) and written as PNG.
#include <cstdio>
#include <filesystem>
#include <regex>
#include <stdexcept>

#include <fmt/format.h>

#include "commands.h"
#include "docksim/error.h"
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

  std::optional<RunListing> run;
  if (!o.run.empty()) run = list_run(o.run);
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
  if (o.time && trajectories.empty())
    throw std::invalid_argument("--time needs a trajectory (--trajectory CSV or --run DIR)");
  const Figure figure = build_figure(scenario, trajectories, fo);
  CameraDef cam = figure_camera(figure, *kind, width, height);
  cam.samples = o.samples;
  cam.fog = !o.no_fog;
  if (o.view == "docking") cam.view_bounds_W = docking_view_bounds(figure);

  const std::filesystem::path out(o.out);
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
  app.add_option("--time", o->time, "Time [s] of the vehicle pose on the first trajectory (default: its last row)");
  app.add_option("--size", o->size, "Image size WxH [px], each 1..8192")->capture_default_str();
  app.add_option("--samples", o->samples, "Anti-aliasing: supersampling per axis, 1..4")->capture_default_str();
  app.add_flag("--no-fog", o->no_fog, "No underwater fog/tint");
  app.add_flag("--no-vehicle", o->no_vehicle, "Do not draw the vehicle (except for the chase camera)");
  app.add_option("--out", o->out, "Output PNG file (written atomically)")->required();
  return [o] { return render_command(*o); };
}

}  // namespace docksim::cli
