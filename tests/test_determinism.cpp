// Same inputs, same bits: two independent simulators, and a golden hash of a fixed run.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "docksim/simulator.h"
#include "support/test_vehicles.h"

using namespace docksim;

namespace {

std::uint64_t fnv1a(std::uint64_t h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  return h;
}

// 60 s of 6-DOF motion through a Gauss-Markov current with a fixed pseudo-random command
// sequence; hashes every bit of eta, nu and rpm at every control step.
std::uint64_t run_hash(Mode mode) {
  CurrentDef c;
  c.type = CurrentType::kGaussMarkov;
  c.speed = {0.3, 0.0, 0.6, 0.1, 0.05};
  c.horizontal_angle = {0.5, -1.0, 2.0, 0.1, 0.1};
  c.vertical_angle = {0.0, -0.2, 0.2, 0.1, 0.02};
  SimDef sd;
  sd.mode = mode;
  Simulator sim(compile_model(test::deepleng(), c, sd));
  Vec6 e0;
  e0 << 1, 2, 3, 0.1, -0.05, 0.3;
  State s = sim.reset(e0, Vec6::Zero(), 1234);
  std::uint64_t h = 0xcbf29ce484222325ull, lcg = 99;
  std::vector<double> cmd(5);
  for (int k = 0; k < 120; ++k) {
    for (auto& x : cmd) {
      lcg = lcg * 6364136223846793005ull + 1442695040888963407ull;
      x = static_cast<double>(lcg >> 11) * 0x1.0p-52 - 1.0;
    }
    sim.step(s, cmd);
    const Vec6 e = eta(s), n = nu(sim.model(), s);
    h = fnv1a(h, e.data(), sizeof(double) * 6);
    h = fnv1a(h, n.data(), sizeof(double) * 6);
    h = fnv1a(h, s.rpm.data(), sizeof(double) * s.rpm.size());
  }
  return h;
}

}  // namespace

TEST(Determinism, TwoSimulatorsGiveIdenticalBits) {
  EXPECT_EQ(run_hash(Mode::kSixDof), run_hash(Mode::kSixDof));
  EXPECT_EQ(run_hash(Mode::kPlanar), run_hash(Mode::kPlanar));
  EXPECT_NE(run_hash(Mode::kSixDof), run_hash(Mode::kPlanar));
}

// Golden hashes are bit-exact for one build flavour: the default/release presets
// (-O3 -march=native, GCC 12) on the two CPUs docksim is developed and tested on, an Intel Xeon
// with AVX-512 and an AMD EPYC Zen 3 (AVX2 + FMA, -march=native = znver3), which give the same
// bits (checked 2026-12-17). Other flavours (asan, portable, other CPUs) may round differently
// in the last bits; for them only the test above applies, and this one says so and skips.
// History: 0x8fea30a759be6af1 / 0x2cfbe25b051a582c until the hydrodynamic wrench was computed in
// vector form (coriolis_times, damping_times, restoring_from_down: the same equations, other
// rounding); the free-water path (simulator.h) changed no bit.
TEST(Determinism, GoldenTrajectoryHash) {
#if defined(DOCKSIM_GOLDEN_FLAVOUR) && (defined(__AVX512F__) || defined(__znver3__)) && defined(__FMA__) && \
    __GNUC__ == 12
  EXPECT_EQ(run_hash(Mode::kSixDof), 0xc3286a333b9039d2ull) << std::hex << run_hash(Mode::kSixDof);
  EXPECT_EQ(run_hash(Mode::kPlanar), 0x0e83a25a39ecfcc5ull) << std::hex << run_hash(Mode::kPlanar);
#else
  GTEST_SKIP() << "golden hashes are recorded for the -march=native GCC 12 builds on AVX-512 and on Zen 3 only";
#endif
}
