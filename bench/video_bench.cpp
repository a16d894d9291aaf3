// Episode videos on ONE core: the process is pinned to one CPU and llvmpipe to one rasteriser
// thread (LP_NUM_THREADS=1, set before the first OpenGL context), x264 runs one thread. Each
// iteration is what `docksim render --animate` does after reading its files: the figure built once,
// every frame moved, rendered (2x2 supersampling) and encoded, the file written and renamed.
//   BM_EpisodeVideo/mp4_top_1280x720    a 150-step episode (0.5 s steps, 75 s) at one frame per
//                                       step: 150 frames + 10 held = 16 s of video (issue 18's
//                                       target: <= 15 s of wall time)
//   BM_EpisodeVideo/mp4_chase_1280x720  the same with the chase camera (the view moves)
//   BM_EpisodeVideo/gif_top_480x270     the README's kind of GIF
// Wall-clock seconds per video; "frames" = frames per second of wall time; "process_cpu_s" = CPU
// seconds of every thread of the process per video (getrusage), which is the wall time on an idle
// core: on a shared machine the wall time includes waiting for the pinned core.
#include <benchmark/benchmark.h>
#include <sched.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench_trajectories.h"
#include "docksim/figure_video.h"

using namespace docksim;

namespace {

void pin_to_one_core() {
  cpu_set_t allowed;
  if (sched_getaffinity(0, sizeof allowed, &allowed) != 0) return;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &allowed)) {
      cpu_set_t one;
      CPU_ZERO(&one);
      CPU_SET(c, &one);
      sched_setaffinity(0, sizeof one, &one);
      return;
    }
}

double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

void BM_EpisodeVideo(benchmark::State& st, CameraDef::Kind camera, int w, int h, const char* ext) {
  const std::vector<TrajectoryData> episode = {bench::trajectories().front()};
  FigureVideoOptions o;
  o.camera = camera;
  o.width = w;
  o.height = h;
  const std::string path = "/tmp/docksim_video_bench_" + std::to_string(::getpid()) + "." + ext;
  FigureVideoResult r;
  double cpu_s = 0;
  for (auto _ : st) {
    const double before = process_cpu_s();
    r = write_figure_video(bench::scenario(), episode, o, path);
    cpu_s += process_cpu_s() - before;
  }
  st.counters["process_cpu_s"] = cpu_s / double(st.iterations());
  std::remove(path.c_str());
  st.counters["frames"] = benchmark::Counter(double(r.frames) * double(st.iterations()), benchmark::Counter::kIsRate);
  st.SetLabel(r.codec + ", " + std::to_string(r.frames) + " frames");
}

}  // namespace

BENCHMARK_CAPTURE(BM_EpisodeVideo, mp4_top_1280x720, CameraDef::Kind::kTop, 1280, 720, "mp4")
    ->UseRealTime()->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(BM_EpisodeVideo, mp4_chase_1280x720, CameraDef::Kind::kChase, 1280, 720, "mp4")
    ->UseRealTime()->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(BM_EpisodeVideo, gif_top_480x270, CameraDef::Kind::kTop, 480, 270, "gif")
    ->UseRealTime()->Iterations(1)->Unit(benchmark::kSecond);

int main(int argc, char** argv) {
  setenv("LP_NUM_THREADS", "1", 1);  // before llvmpipe starts: one rasteriser thread
  pin_to_one_core();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
