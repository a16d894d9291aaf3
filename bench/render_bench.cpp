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

#include "bench_trajectories.h"
#include "docksim/scene_builder.h"

using namespace docksim;

namespace {

using bench::scenario;
using bench::trajectories;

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
