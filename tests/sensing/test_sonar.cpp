// Sonar geometry (beam directions, mounting), seeded noise, normalisation.
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <new>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "docksim/kinematics.h"
#include "docksim/sonar.h"
#include "scene_helpers.h"

// Counts heap allocations in this test binary (to show scan() makes none). GCC 12 flags the
// replaced operator delete's free() as mismatched once it inlines the replaced new: it is not.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
std::atomic<long> g_allocations{0};
}  // namespace
void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace docksim {
namespace {

using test::box3;

OccupancyMap wall_map() {
  MapSceneDef def = default_map_scene_def();
  def.bounds = box3(-10.0, 10.0);
  def.boxes.push_back({Eigen::Vector3d(6, 0, 0), Eigen::Vector3d(1, 8, 8), 0.0});  // face x = 5
  return OccupancyMap(def);
}

TEST(Sonar, BeamDirections) {
  const OccupancyMap map = wall_map();
  SonarDef def = default_sonar_def();
  def.beams = 5;
  def.fov = std::numbers::pi / 2;
  const Sonar fan(def, map);
  const double step = std::numbers::pi / 8;
  for (int i = 0; i < 5; ++i) {
    const double a = -std::numbers::pi / 4 + i * step;
    EXPECT_NEAR(fan.beam_angles()[i], a, 1e-12);
    EXPECT_TRUE(fan.beam_directions_B()[i].isApprox(Eigen::Vector3d(std::cos(a), std::sin(a), 0), 1e-12));
  }
  def.type = SonarDef::Type::kForwardLooking;
  const Sonar fls(def, map);
  EXPECT_TRUE(fls.beam_directions_B()[4].isApprox(Eigen::Vector3d(1, 0, 1).normalized(), 1e-12));  // down
  def.fov = 2 * std::numbers::pi;  // full circle: 2 pi / beams apart, from -pi
  def.beams = 4;
  def.type = SonarDef::Type::kMultibeamFan;
  const Sonar ring(def, map);
  EXPECT_NEAR(ring.beam_angles()[0], -std::numbers::pi, 1e-12);
  EXPECT_NEAR(ring.beam_angles()[3], std::numbers::pi / 2, 1e-12);
  // Mounting: yaw 90 deg turns the boresight to starboard; pitch +90 deg (up, as for a vehicle's
  // nose) to body -z, pitch -90 deg down to body +z.
  def.beams = 1;
  def.yaw = std::numbers::pi / 2;
  EXPECT_TRUE(Sonar(def, map).beam_directions_B()[0].isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  def.yaw = 0.0;
  def.pitch = std::numbers::pi / 2;
  EXPECT_TRUE(Sonar(def, map).beam_directions_B()[0].isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));
  // A downward across-track swath (bathymetric multibeam): a fan pitched -90 deg lies in body y-z.
  def.pitch = -std::numbers::pi / 2;
  def.beams = 3;
  def.fov = std::numbers::pi / 2;
  const Sonar swath(def, map);
  EXPECT_TRUE(swath.beam_directions_B()[1].isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_TRUE(swath.beam_directions_B()[2].isApprox(Eigen::Vector3d(0, 1, 1).normalized(), 1e-12));
  SonarDef alt = default_sonar_def();
  alt.type = SonarDef::Type::kAltimeter;
  alt.beams = 1;
  EXPECT_TRUE(Sonar(alt, map).beam_directions_B()[0].isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_EQ(sonar_type_from_string("forward_looking"), SonarDef::Type::kForwardLooking);
  EXPECT_EQ(sonar_type_from_string("fan"), std::nullopt);
}

// Seeded: same seed, same ranges; another seed, other ranges; misses stay at max range.
TEST(Sonar, NoiseIsSeeded) {
  const OccupancyMap map = wall_map();
  SonarDef def = default_sonar_def();
  def.beams = 32;
  def.fov = std::numbers::pi;  // beams beyond +-58 deg miss the wall within 10 m
  def.max_range = 10.0;
  def.range_noise_std = 0.1;
  const Sonar sonar(def, map);
  const Eigen::Vector3d p(0.3, -0.2, 0.1);
  const Quat q = quat_from_euler(0.05, -0.02, 0.1);
  auto scan = [&](std::uint64_t seed) {
    Rng rng(seed);
    std::vector<double> ranges(32);
    sonar.scan(p, q, rng, ranges);
    sonar.scan(p, q, rng, ranges);  // the second scan of the stream
    return ranges;
  };
  const std::vector<double> a = scan(42), b = scan(42), c = scan(43);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  std::vector<double> exact(32);
  sonar.scan_noiseless(p, q, exact);
  int misses = 0;
  for (int i = 0; i < 32; ++i) {
    EXPECT_GE(a[i], 0.0);
    EXPECT_LE(a[i], def.max_range);
    if (exact[i] == def.max_range) {
      EXPECT_EQ(a[i], def.max_range) << "a miss is no return, without noise";
      ++misses;
    }
  }
  EXPECT_GT(misses, 4);
  EXPECT_LT(misses, 28);
}

// Over many scans the range errors have mean ~0 and standard deviation ~range_noise_std, and the
// Rng advances by one normal per beam whatever the scene.
TEST(Sonar, NoiseStatistics) {
  const OccupancyMap map = wall_map();
  SonarDef def = default_sonar_def();
  def.beams = 16;
  def.fov = std::numbers::pi / 3;
  def.max_range = 15.0;
  def.range_noise_std = 0.07;
  const Sonar sonar(def, map);
  const Eigen::Vector3d p(0, 0, 0);
  const Quat q = Quat::Identity();
  std::vector<double> exact(16), noisy(16);
  sonar.scan_noiseless(p, q, exact);
  Rng rng(2024);
  double sum = 0.0, sum2 = 0.0;
  const int scans = 4000;
  for (int s = 0; s < scans; ++s) {
    sonar.scan(p, q, rng, noisy);
    for (int i = 0; i < 16; ++i) {
      const double e = noisy[i] - exact[i];
      sum += e;
      sum2 += e * e;
    }
  }
  const double n = scans * 16.0, mean = sum / n, std_dev = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4.0 * def.range_noise_std / std::sqrt(n));
  EXPECT_NEAR(std_dev, def.range_noise_std, 0.02 * def.range_noise_std);

  Rng after_hits(5), after_misses(5);
  sonar.scan(p, q, after_hits, noisy);
  sonar.scan({0, 0, 0}, quat_from_euler(0, 0, std::numbers::pi), after_misses, noisy);  // facing away
  for (double r : noisy) EXPECT_EQ(r, def.max_range);
  EXPECT_EQ(after_hits(), after_misses());
}

TEST(Sonar, NormalisedRangesLieInUnitInterval) {
  const OccupancyMap map = wall_map();
  SonarDef def = default_sonar_def();
  def.beams = 9;
  def.max_range = 8.0;
  def.range_noise_std = 3.0;  // large: clipping at 0 and max_range is exercised
  const Sonar sonar(def, map);
  std::vector<double> ranges(9), unit(9);
  Rng rng(1);
  for (int s = 0; s < 200; ++s) {
    sonar.scan({4.9, 0, 0}, Quat::Identity(), rng, ranges);  // 0.1 m from the wall
    sonar.normalised(ranges, unit);
    for (int i = 0; i < 9; ++i) {
      EXPECT_GE(ranges[i], 0.0);
      EXPECT_LE(ranges[i], 8.0);
      EXPECT_GE(unit[i], 0.0);
      EXPECT_LE(unit[i], 1.0);
      EXPECT_DOUBLE_EQ(unit[i], ranges[i] / 8.0);
    }
  }
  sonar.normalised(ranges, ranges);  // in place
  EXPECT_DOUBLE_EQ(ranges[0], unit[0]);
}

TEST(Sonar, ScanDoesNotAllocate) {
  const OccupancyMap map = wall_map();
  SonarDef def = default_sonar_def();
  def.range_noise_std = 0.02;
  const Sonar sonar(def, map);
  std::vector<double> ranges(static_cast<std::size_t>(sonar.beams()));
  Rng rng(3);
  sonar.scan({0.1, 0.2, 0.3}, Quat::Identity(), rng, ranges);  // warm up
  const long before = g_allocations.load();
  for (int i = 0; i < 100; ++i) {
    sonar.scan({0.01 * i, 0.2, 0.3}, quat_from_euler(0.01 * i, 0.0, 0.02 * i), rng, ranges);
    sonar.normalised(ranges, ranges);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

// The sonar keeps the map's tree alive after the OccupancyMap object is gone.
TEST(Sonar, OutlivesTheMapHandle) {
  SonarDef def = default_sonar_def();
  def.beams = 1;
  auto map = std::make_unique<OccupancyMap>(wall_map());
  const Sonar sonar(def, *map);
  map.reset();
  double range = 0.0;
  sonar.scan_noiseless({0, 0, 0}, Quat::Identity(), std::span<double>(&range, 1));
  EXPECT_NEAR(range, 5.0, 1e-9);
}

}  // namespace
}  // namespace docksim
