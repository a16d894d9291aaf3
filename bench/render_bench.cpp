// Renderer speed (OSMesa llvmpipe, no GPU): the paper's scenario with four trajectories at
// 1280x720, 2x2 supersampling.
//   BM_SnapshotWithContext   one snapshot as `docksim render` makes it: figure, OSMesa context,
//                            first-frame shader compilation, render, PNG encoding (the baseline)
//   BM_SequenceFrame/<cam>   per frame of a 100-frame sequence (the vehicle moving along a
//                            trajectory) with one kept Renderer (made before timing; the
//                            first frame's shader compilation is in the average); no PNG
// Wall-clock time (llvmpipe rasterises on its own threads). "frames" = frames per second.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <unistd.h>

#include "docksim/kinematics.h"
#include "docksim/scene_builder.h"

using namespace docksim;

namespace {

const ScenarioDef& scenario() {
  static const ScenarioDef s = load_scenario(std::string(DOCKSIM_SOURCE_DIR) + "/scenarios/paper-2d.yaml");
  return s;
}

// One trajectory per quadrant, a quadratic Bezier from the spawn band into the funnel, 150 rows
// (the paper's episode length); no simulation in the benchmark.
std::vector<TrajectoryData> trajectories() {
  const ScenarioDef& s = scenario();
  std::vector<TrajectoryData> out;
  for (const auto& [sx, sy] : {std::pair{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}) {
    TrajectoryData t;
    const Eigen::Vector3d a(7.8 * sx, 7.8 * sy, 2), c(-5.5, 1.5 * sy, 2), b(-2.3, 0, 2);
    for (int k = 0; k < 150; ++k) {
      const double u = k / 149.0;
      const Eigen::Vector3d nose = (1 - u) * (1 - u) * a + 2 * u * (1 - u) * c + u * u * b;
      const Eigen::Vector3d d = 2 * (1 - u) * (c - a) + 2 * u * (b - c);
      const double psi = std::atan2(d.y(), d.x());
      t.t.push_back(0.5 * k);
      t.euler.emplace_back(0, 0, psi);
      t.p_W.push_back(nose - quat_from_euler(0, 0, psi) * s.vehicle.nose_B);
      t.nose_W.push_back(nose);
    }
    t.success = sx < 0 || sy > 0;
    out.push_back(std::move(t));
  }
  return out;
}

void BM_SnapshotWithContext(benchmark::State& st) {
  const auto trajs = trajectories();
  const std::string path = "/tmp/docksim_render_bench_" + std::to_string(::getpid()) + ".png";
  for (auto _ : st) {
    FigureOptions fo;
    fo.zones_on_top = true;
    const Figure fig = build_figure(scenario(), trajs, fo);
    const Image image = render(fig.scene, figure_camera(fig, CameraDef::Kind::kTop, 1280, 720));
    write_png(image, path);
  }
  std::remove(path.c_str());
  st.counters["frames"] = benchmark::Counter(double(st.iterations()), benchmark::Counter::kIsRate);
}

void BM_SequenceFrame(benchmark::State& st, CameraDef::Kind kind) {
  const auto trajs = trajectories();
  std::vector<Figure> frames;
  for (int k = 0; k < 100; ++k) {
    FigureOptions fo;
    fo.vehicle_time = trajs[0].t.back() * k / 99.0;
    fo.zones_on_top = kind == CameraDef::Kind::kTop;
    frames.push_back(build_figure(scenario(), trajs, fo));
  }
  Renderer renderer;
  Image image;
  std::size_t k = 0;
  for (auto _ : st) {
    const Figure& fig = frames[k++ % frames.size()];
    renderer.render(fig.scene, figure_camera(fig, kind, 1280, 720), image);
    benchmark::DoNotOptimize(image.rgba.data());
  }
  st.counters["frames"] = benchmark::Counter(double(st.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_SnapshotWithContext)->UseRealTime()->MinTime(3.0);
BENCHMARK_CAPTURE(BM_SequenceFrame, top, CameraDef::Kind::kTop)->UseRealTime()->Iterations(100);
BENCHMARK_CAPTURE(BM_SequenceFrame, iso, CameraDef::Kind::kIso)->UseRealTime()->Iterations(100);
BENCHMARK_CAPTURE(BM_SequenceFrame, chase, CameraDef::Kind::kChase)->UseRealTime()->Iterations(100);

BENCHMARK_MAIN();
