// docksim — figures: a scenario plus trajectories (CSV files, run directories) become a
// RenderScene (library docksim_scene, on top of docksim and docksim_render).
//
// What a figure shows (build_figure):
//   station mesh (lit); the map's obstacles (boxes, cylinders, meshes of the scenario's `map`)
//   and its seabed (a flat seabed at its depth, or the seabed mesh); without a map seabed a
//   decorative seabed grid 3 m below the deepest object; the docking region as a translucent
//   pyramid in the station frame S (planar: a flat triangle at the goal depth) with the success
//   zone (the capture volume, or the paper box clipped to the region) brighter inside it; the
//   task workspace outline (planar: a rectangle at the goal depth); each trajectory as the path
//   of the vehicle's NOSE, one colour per trajectory, a disc at the start and a square at the
//   end, green if it docked and red if not; the vehicle hull (a capsule of the vehicle's hull
//   length and diameter, with tail fins) on the first trajectory; its sonar fans (every sensor
//   of the scenario: the ranges recorded in the trajectory, or recomputed noise-free from the
//   map at the pose when the file has none) with a square at each hit; the contacts of a run
//   (events.csv) as discs whose AREA is proportional to the contact impulse; an arrow for the
//   current (constant: its vector; Gauss-Markov: its mean) with its speed; a scale bar (top and
//   side views); and, unless options.legend is off, a title (scenario, controller, episode),
//   the time, a docked / not docked banner, the view direction with an axis triad and a legend
//   of everything drawn.
// At a time T (FigureOptions::vehicle_time, `docksim render --time T`, every frame of a video)
// each path is drawn only up to T (its end marker once T reaches its last row), the vehicle and
// its sonar at T, the contacts before T; the view is fitted to the whole paths, so every time
// of a figure has the same view.
// Trajectories, files and run directories are read here; the physics never is.
// ABI: unlike render.h this header includes scenario.h (fixed-size Eigen members), so callers
// must be compiled with the same -march as libdocksim (a mismatch crashes in load_scenario).
// The pixels are the renderer's: deterministic for the same scene and camera.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "docksim/render.h"
#include "docksim/scenario.h"

namespace docksim {

// One trajectory file (`docksim simulate` or `docksim run` columns).
struct TrajectoryData {
  std::string file;
  std::vector<double> t;                // [s] non-decreasing
  std::vector<Eigen::Vector3d> p_W;     // [m] body origin, world NED
  std::vector<Eigen::Vector3d> euler;   // [rad] phi, theta, psi of the body in the world (ZYX)
  std::vector<Eigen::Vector3d> nose_W;  // [m] nose tip, world NED
  bool nose_from_file = false;          // nose_x,nose_y,nose_z were read (else pose + nose_B)
  std::optional<bool> success;          // docked, as a run summary says; nullopt: not known
  int episode = -1;                     // episode number in a run directory; -1: none
  std::string controller;               // as the run summary names it; "": not known
  std::string end_reason;               // how it ended (summary: docked, timeout, ...); "": not known
  // Sonar ranges as recorded (run CSV columns range_<sensor>_NN), one track per scenario sensor
  // found in the file: ranges[row][beam] [m], max_range = no return.
  struct SonarTrack {
    std::size_t sensor = 0;                   // index into ScenarioDef::sensors
    std::vector<std::vector<double>> ranges;  // [m] one scan per row
  };
  std::vector<SonarTrack> sonar;
  // Contact onsets of the episode (a run's events.csv).
  struct Contact {
    double t = 0.0;                                  // [s]
    Eigen::Vector3d p_W = Eigen::Vector3d::Zero();   // [m] point on the station, world NED
    double impulse = 0.0;                            // [N s] contact impulse of that substep
    double speed = 0.0;                              // [m/s] vehicle speed entering it
    std::string zone;                                // outside, mouth, cone, bore or map
  };
  std::vector<Contact> contacts;
};

// Reads a trajectory CSV (read_numeric_csv: comments, blank lines, file:line:col errors). Needs
// the columns t,x,y,z,phi,theta,psi; uses nose_x,nose_y,nose_z (station frame, relative to the
// docking goal, as `docksim run` writes them) when present, else places the nose from the pose
// and the scenario's vehicle nose. Throws LoadError: unreadable or malformed file, a missing
// column (named), no rows, time decreasing.
TrajectoryData read_trajectory(const std::string& path, const ScenarioDef& scenario);

// The pose part of the scenario's success test (in_success_pose, station.h) on the last row:
// the nose in the capture volume (or the paper box), heading (and in 6 DOF pitch) within
// tolerance. Hold time and arrival speed are not checked (the run summary knows them).
bool docked_at_end(const TrajectoryData& traj, const ScenarioDef& scenario);

// success if known (run summary), else docked_at_end.
bool trajectory_docked(const TrajectoryData& traj, const ScenarioDef& scenario);

struct BodyPose {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();      // [m] body origin
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();
};

// Pose at time t [s], interpolated between the rows around it (position linearly, orientation
// by slerp). Throws std::invalid_argument naming t, the file and its time range if t is outside.
BodyPose pose_at(const TrajectoryData& traj, double t);

// A run directory written by `docksim run` (or `eval`): DIR/summary.json and
// DIR/episodes/episode_NNN.csv.
struct RunListing {
  std::string dir;
  std::string scenario_file;               // "scenario" in summary.json ("" if absent)
  std::string controller;                  // "controller" in summary.json ("" if absent)
  std::vector<std::string> end_reasons;    // per_episode[].reason (or .end) per file; "" if absent
  std::vector<std::string> episode_files;  // in episode order
  std::vector<int> episodes;               // episode number of each file (NNN)
  std::vector<std::optional<bool>> success;  // summary.json records[].success, if given
};

// Throws LoadError naming the directory or file: no episodes/episode_*.csv, or a summary.json
// that is not valid JSON. A missing summary.json is fine (success then comes from the files).
// With a summary, only the episodes its records list are read (a stale file is not counted).
RunListing list_run(const std::string& dir);

// Reads every episode of a listing, with its episode number, the summary's success, end reason
// and controller, and its contacts from DIR/events.csv (if there is one; a malformed row is a
// LoadError at file:line).
std::vector<TrajectoryData> read_run(const RunListing& run, const ScenarioDef& scenario);

struct FigureOptions {
  bool vehicle = true;                 // draw the hull on the first trajectory (if any)
  std::optional<double> vehicle_time;  // [s] the time shown: the vehicle there, every path up to
                                       // it (see the top); default: the first trajectory's end
  bool goal_tolerance = true;          // the success zone inside the docking region
  bool zones_on_top = false;  // top views: also outline the region and the goal tolerance above
                              // everything, so the station does not hide them
  bool seabed = true;
  bool current = true;
  std::size_t first_colour = 0;        // trajectory i gets trajectory_colour(first_colour + i)
  float line_width_px = 2.5f;  // [px] trajectory lines
  float marker_px = 6.f;       // [px] start/end marker radius
  bool obstacles = true;       // the map's obstacles and seabed
  bool sonar = true;           // the sonar fans of the first trajectory (with the vehicle)
  bool contacts = true;        // the contacts (discs, area proportional to the impulse)
  bool legend = true;          // title, time, banner, view direction, axis triad and legend
};

struct Figure {
  RenderScene scene;  // the static part first (station, map, zones, workspace, current), then
                      // what set_figure_time replaces: paths, vehicle, sonar, contacts, text
  std::optional<BodyPose> vehicle;  // where the hull is drawn (the chase camera follows it)
  std::size_t vehicle_mesh = 0;     // index of the hull in scene.meshes (if vehicle)
  double seabed_depth_m = 0.0;      // [m] where the seabed was put
  Eigen::AlignedBox3d docking_W;    // [m] the station mesh and the docking region: frame it
                                    // (CameraDef::view_bounds_W) for a close-up
  std::size_t static_meshes = 0;     // scene.meshes[0, static_meshes) stay for every time
  std::size_t static_polylines = 0;  // likewise scene.polylines
  std::vector<LegendEntry> static_legend;  // legend lines of the static part
  double time = 0.0;                 // [s] the time shown
};

// See the top of this file. Throws std::invalid_argument if options.vehicle_time is outside the
// first trajectory.
Figure build_figure(const ScenarioDef& scenario, const std::vector<TrajectoryData>& trajectories,
                    const FigureOptions& options = {});

// Moves a figure made by build_figure(scenario, trajectories, options) to time t [s]: paths cut
// at t, vehicle, sonar, contacts and text redone; the static part (meshes, map, zones) is kept,
// so a video builds its scene once. A t outside the first trajectory shows its vehicle at the
// nearer end (the paths of longer trajectories go on).
void set_figure_time(Figure& figure, const ScenarioDef& scenario,
                     const std::vector<TrajectoryData>& trajectories, const FigureOptions& options,
                     double t);

// A camera of the given kind and size for the figure; chase follows figure.vehicle (throws
// std::invalid_argument if there is none). samples and fog keep CameraDef's defaults.
CameraDef figure_camera(const Figure& figure, CameraDef::Kind kind, int width, int height);

// The station mesh, the docking region and the vehicle hull (if drawn) grown by margin_m [m] in
// x and y: view bounds
// (CameraDef::view_bounds_W) for a close-up of the docking.
Eigen::AlignedBox3d docking_view_bounds(const Figure& figure, double margin_m = 1.0);

// "top", "side", "iso", "chase" and back; nullopt for anything else.
std::optional<CameraDef::Kind> camera_kind_from_string(std::string_view name);
const char* to_string(CameraDef::Kind kind);

// Colour of the i-th trajectory: a palette of ten light colours that read on the dark water,
// distinct from the green/red end markers; repeats after ten.
Eigen::Vector4f trajectory_colour(std::size_t i);

// Renders a top view of every trajectory alone (vehicle at its end) to
// out_dir/episode_NNN.png (NNN: the episode number, else the index) and all of them without the
// vehicle to out_dir/overview.png, reusing one Renderer. Creates out_dir. Returns the files
// written, overview last.
struct SnapshotOptions {
  int episode_width = 960, episode_height = 540;      // [px]
  int overview_width = 1280, overview_height = 720;   // [px]
  int samples = 2;
  std::size_t max_episodes = 1000;  // episode pictures beyond this many are not drawn
};
std::vector<std::string> write_snapshots(const ScenarioDef& scenario,
                                         const std::vector<TrajectoryData>& trajectories,
                                         const std::string& out_dir,
                                         const SnapshotOptions& options = {});

}  // namespace docksim
