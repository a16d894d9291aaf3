// docksim map — build a scenario's occupancy map and write it as an OctoMap binary file (.bt),
// z up (ENU: x east, y north) for octovis by default, or in the world's NED axes (--frame ned).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include "commands.h"
#include "docksim/occupancy_map.h"
#include "docksim/output_dir.h"
#include "docksim/scenario.h"

namespace docksim::cli {

namespace {

struct MapOptions {
  std::string scenario;
  std::string out;
  std::optional<double> resolution;
  std::string frame = "enu";
};

// liboctomap (Debian's build) prints " done." on stderr after writing a tree: keep it out.
void write_bt_quietly(const OccupancyMap& m, const std::string& path, MapFileFrame frame) {
  std::fflush(stderr);
  const int saved = dup(STDERR_FILENO);
  const int null_fd = open("/dev/null", O_WRONLY);
  if (saved >= 0 && null_fd >= 0) dup2(null_fd, STDERR_FILENO);
  auto restore = [&] {
    std::fflush(stderr);
    if (saved >= 0) {
      dup2(saved, STDERR_FILENO);
      close(saved);
    }
    if (null_fd >= 0) close(null_fd);
  };
  try {
    m.write_bt(path, frame);
  } catch (...) {
    restore();
    throw;
  }
  restore();
}

std::string box_text(const Eigen::AlignedBox3d& b) {
  if (b.isEmpty()) return "none";
  return fmt::format("x [{:.3f}, {:.3f}], y [{:.3f}, {:.3f}], z [{:.3f}, {:.3f}] m", b.min().x(), b.max().x(),
                     b.min().y(), b.max().y(), b.min().z(), b.max().z());
}

int map(const MapOptions& o) {
  namespace fs = std::filesystem;
  const fs::path out(o.out);
  if (out.extension() != ".bt")
    throw std::invalid_argument(fmt::format("--out: expected a .bt file name (OctoMap binary tree; got '{}')", o.out));
  const fs::path dir = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  if (!fs::is_directory(dir))
    throw std::invalid_argument(fmt::format("--out: directory '{}' does not exist", dir.string()));
  check_can_create(o.out, "--out");  // a read-only place fails before the map is built
  if (o.frame != "enu" && o.frame != "ned")
    throw std::invalid_argument(fmt::format("--frame must be enu or ned (got '{}')", o.frame));
  const MapFileFrame frame = o.frame == "enu" ? MapFileFrame::kEnu : MapFileFrame::kNed;
  if (o.resolution && !(*o.resolution > 0.0 && std::isfinite(*o.resolution)))
    throw std::invalid_argument(fmt::format("--resolution must be a finite number > 0 [m] (got {:g})", *o.resolution));

  const ScenarioDef s = load_scenario(o.scenario);
  for (const auto& w : s.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  MapSceneDef scene = s.map_scene;
  if (o.resolution) {  // a flag, not a file key: report problems without a file location
    scene.resolution = *o.resolution;
    scene.where.reset();
    scene.key_path = "map";
  }
  const auto t0 = std::chrono::steady_clock::now();
  const OccupancyMap m(scene);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_bt_quietly(m, o.out, frame);

  const MapStats& st = m.stats();
  std::printf("map of %s (%s)\n", s.name.c_str(), s.file.c_str());
  std::printf("  resolution       %g m%s\n", st.resolution, o.resolution ? " (--resolution)" : "");
  std::printf("  mapped region    %s (world, NED)\n", box_text(scene.bounds).c_str());
  std::printf("  geometry         %zu mesh(es) (station first), %zu box(es), %zu cylinder(s), seabed %s\n",
              scene.meshes.size(), scene.boxes.size(), scene.cylinders.size(),
              scene.seabed_depth ? fmt::format("flat at {:g} m", *scene.seabed_depth).c_str()
                                 : (scene.seabed_mesh ? "mesh" : "none"));
  std::printf("  occupied voxels  %llu (%zu leaf nodes after pruning)\n",
              static_cast<unsigned long long>(st.occupied_voxels), st.leaf_nodes);
  std::printf("  occupied bounds  %s (world, NED)\n", box_text(st.occupied_bounds).c_str());
  std::printf("  memory           %.2f MB (OcTree::memoryUsage)\n", static_cast<double>(st.memory_bytes) / 1e6);
  std::printf("  built in         %.3f s\n", seconds);
  std::printf("  file axes        %s\n", frame == MapFileFrame::kEnu
                                              ? "ENU: x east, y north, z up (x_E = y, y_E = x, z_U = -z of NED)"
                                              : "NED: x north, y east, z down (the world's; octovis shows it upside down)");
  std::printf("wrote %s (%.2f MB; open with octovis)\n", fs::absolute(out).lexically_normal().c_str(),
              static_cast<double>(fs::file_size(out)) / 1e6);
  return 0;
}

}  // namespace

Action add_map(CLI::App& app) {
  auto o = std::make_shared<MapOptions>();
  app.add_option("scenario", o->scenario, "Scenario file")->required();
  app.add_option("--out", o->out, "OctoMap binary file to write (.bt)")->required();
  app.add_option("--resolution", o->resolution, "Voxel edge [m] (default: the scenario's map.resolution, 0.05)");
  app.add_option("--frame", o->frame,
                 "Axes of the written tree: enu (x east, y north, z up, as octovis and ROS expect) or ned "
                 "(the world's x north, y east, z down); the printed bounds are NED either way")
      ->capture_default_str();
  return [o] { return map(*o); };
}

}  // namespace docksim::cli
