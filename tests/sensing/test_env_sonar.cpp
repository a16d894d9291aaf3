// Sonar through the environment: analytic ranges from scenario-built maps read back from the
// observation, the observation's size, names and bounds, seeded noise, sample-and-hold,
// collisions with obstacles, and the rays drawn for snapshots.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "docksim/env.h"
#include "docksim/kinematics.h"
#include "docksim/sonar_rays.h"
#include "scene_helpers.h"
#include "sensing_scenarios.h"

using namespace docksim;
using test::sensing_yaml;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::shared_ptr<const ScenarioDef> shipped(const std::string& name) {
  return std::make_shared<const ScenarioDef>(load_scenario(test::source_path("scenarios/" + name + ".yaml")));
}

// The sonar part of an observation, back in metres: obs[first + i] * max_range.
std::vector<double> ranges_from_obs(const DockingEnv& env, const StepResult& r, std::size_t sensor) {
  std::size_t first = env.observation_space().size();
  for (std::size_t k = env.sensor_count(); k-- > sensor;) first -= static_cast<std::size_t>(env.sonar(k).beams());
  std::vector<double> out;
  for (int i = 0; i < env.sonar(sensor).beams(); ++i)
    out.push_back(static_cast<double>(r.obs[first + static_cast<std::size_t>(i)]) * env.sonar(sensor).max_range());
  return out;
}

}  // namespace

// Altimeters over the scenario's flat seabed at 8 m, read from the observation: range
// (depth - z_origin) / cos(tilt) at several vehicle depths, headings and mount tilts. The map
// reaches 12 m beyond the workspace so that every tilted beam meets mapped seabed.
TEST(EnvSonar, AltimeterOverTheSeabedGivesDepthMinusZ) {
  const double depth = 8.0;
  auto s = test::sensing_scenario("altimeter.yaml", sensing_yaml(
      "map: {resolution: 0.1, margin: 12, seabed: {depth: 8.0}}\n"
      "sensors:\n"
      "  - {name: alt, type: altimeter, max_range: 20}\n"
      "  - {name: rolled, type: altimeter, pose: {roll_deg: 20}, max_range: 20}\n"
      "  - {name: pitched, type: altimeter, pose: {position: [0.5, 0, 0.1], pitch_deg: -35}, max_range: 20}\n"
      "  - {name: both, type: altimeter, pose: {roll_deg: 30, pitch_deg: 40}, max_range: 20}\n",
      "6dof", "[-7, 0, 0]", "  observe_sonar: true\n"));
  DockingEnv env(s);
  ASSERT_EQ(env.observation_space().size(), 17u + 4u);
  EXPECT_EQ(env.observation_space().names[17], "alt_beam00");
  // Mount tilt of each beam from the vertical and the origin's depth offset below the body origin.
  const double tilt[4] = {0.0, 20 * kDeg, 35 * kDeg, std::acos(std::cos(30 * kDeg) * std::cos(40 * kDeg))};
  const double dz[4] = {0.0, 0.0, 0.1, 0.0};
  double worst = 0.0;
  for (double z_S : {-1.5, 0.0, 1.5})  // world depths 0.5, 2, 3.5 m: the hull below the surface
    for (double yaw : {0.0, 0.7, -2.0})
      for (const Vec3& xy : {Vec3(-7, 0, 0), Vec3(-5, 6, 0), Vec3(4, -7, 0)}) {
        const StepResult r = env.reset_to(Vec3(xy.x(), xy.y(), z_S), yaw);
        const double z_W = 2.0 + z_S;
        ASSERT_NEAR(env.state().body.p_W.z(), z_W, 1e-12);
        for (std::size_t k = 0; k < 4; ++k) {
          const double expected = (depth - z_W - dz[k]) / std::cos(tilt[k]);
          const double got = ranges_from_obs(env, r, k)[0];
          worst = std::max(worst, std::fabs(got - expected));
          EXPECT_NEAR(got, expected, 1e-4) << "sensor " << k << " at z " << z_W << " yaw " << yaw;
        }
      }
  RecordProperty("worst_altimeter_error_m", std::to_string(worst));
}

// The funnel's opening is free space in the scenario-built map: a beam down the axis from 8 m in
// front reaches the back plate (x = 0), one a little off the axis too; one aimed at the cone
// wall stops at the cone.
TEST(EnvSonar, FunnelOpeningIsFreeThroughAScenarioMap) {
  auto s = test::sensing_scenario("funnel.yaml", sensing_yaml(
      "sensors:\n"
      "  - {name: axis, type: multibeam_fan, beams: 1, max_range: 20}\n"
      "  - {name: off, type: multibeam_fan, beams: 1, max_range: 20, pose: {position: [0, 0.05, -0.05]}}\n"
      "  - {name: cone, type: multibeam_fan, beams: 1, max_range: 20, pose: {position: [0, 0.4, 0]}}\n",
      "planar", "[-8, 0, 0]", "  observe_sonar: true\n"));
  DockingEnv env(s);
  const StepResult r = env.reset_to(Vec3(-8, 0, 0), 0.0);
  const double res = s->map_scene.resolution;
  EXPECT_NEAR(ranges_from_obs(env, r, 0)[0], 8.0, res);
  EXPECT_NEAR(ranges_from_obs(env, r, 1)[0], 8.0, res);
  // At y = 0.4 the cone's inner wall (radius 0.55 at x = -2.6 to 0.17 at -1.8) is at x ~ -2.23.
  const double cone = ranges_from_obs(env, r, 2)[0];
  EXPECT_GT(cone, 8.0 - 2.6 + 0.2);
  EXPECT_LT(cone, 8.0 - 1.8);
}

// A box obstacle's face across a fan, through a scenario: each beam's range is the exact ray-box
// distance to within the voxel rule (the first occupied layer is within r/2 of the face).
TEST(EnvSonar, BoxObstacleFacesAcrossAFan) {
  auto s = test::sensing_scenario("box_fan.yaml", sensing_yaml(
      "map: {obstacles: [{box: {center: [0, -6, 2], half_extents: [0.5, 2.0, 1.0]}}]}\n"
      "sensors: [{name: fan, type: multibeam_fan, beams: 9, fov_deg: 60, max_range: 15}]\n",
      "planar", "[-7, -6, 0]", "  observe_sonar: true\n"));
  DockingEnv env(s);
  const StepResult r = env.reset_to(Vec3(-7, -6, 0), 0.0);
  const std::vector<double> got = ranges_from_obs(env, r, 0);
  const BoxObstacle& box = s->map_scene.boxes[0];
  const double res = s->map_scene.resolution;
  int hits = 0;
  for (int i = 0; i < 9; ++i) {
    const double a = env.sonar(0).beam_angles()[static_cast<std::size_t>(i)];
    const Vec3 d(std::cos(a), std::sin(a), 0);
    const auto exact = test::ray_box_distance(Vec3(-7, -6, 2), d, box);
    if (!exact || *exact > 15.0) {
      EXPECT_FLOAT_EQ(got[static_cast<std::size_t>(i)], 15.0) << "beam " << i;
      continue;
    }
    ++hits;
    EXPECT_NEAR(got[static_cast<std::size_t>(i)], *exact, 0.5 * res / std::cos(a) + 1e-5) << "beam " << i;
  }
  EXPECT_EQ(hits, 5);  // the 4 m face 6.5 m ahead spans +-17 deg: beams 0, +-7.5, +-15 deg
}

TEST(EnvSonar, ObservationSizeNamesAndBounds) {
  DockingEnv planar(shipped("sonar-2d"));
  const Box& o = planar.observation_space();
  ASSERT_EQ(o.size(), 9u + 32u);
  EXPECT_EQ(o.names[8], "n_lat_front");
  EXPECT_EQ(o.names[9], "fan_beam00");
  EXPECT_EQ(o.names[40], "fan_beam31");
  for (std::size_t i = 9; i < o.size(); ++i) {
    EXPECT_EQ(o.low[i], 0.0f);
    EXPECT_EQ(o.high[i], 1.0f);
  }
  DockingEnv six(shipped("sonar-3d"));
  ASSERT_EQ(six.observation_space().size(), 17u + 32u + 16u + 1u);
  EXPECT_EQ(six.observation_space().names[17], "fls_beam00");
  EXPECT_EQ(six.observation_space().names[49], "fan_beam00");
  EXPECT_EQ(six.observation_space().names.back(), "altimeter_beam00");
  EXPECT_EQ(six.reset(1).obs.size(), six.observation_space().size());
  // Sensors without observe_sonar: the paper's observation, ranges still scanned (for the CSV).
  ScenarioDef quiet = *shipped("sonar-2d");
  quiet.task.observe_sonar = false;
  DockingEnv env(std::make_shared<const ScenarioDef>(quiet));
  EXPECT_EQ(env.observation_space().size(), 9u);
  EXPECT_EQ(env.reset(1).obs.size(), 9u);
  ASSERT_EQ(env.sensor_count(), 1u);
  EXPECT_EQ(env.sonar_scan(0).t, 0.0);
  EXPECT_EQ(env.sonar_scan(0).ranges.size(), 32u);
  DockingEnv none(shipped("paper-2d"));
  EXPECT_EQ(none.sensor_count(), 0u);
}

// Over thousands of random steps, every observation lies in its space and the sonar entries are
// the held scans' ranges / max_range.
TEST(EnvSonar, ObservationsStayInBoundsOverRandomSteps) {
  for (const char* name : {"sonar-2d", "sonar-3d"}) {
    DockingEnv env(shipped(name));
    Rng rng(17);
    StepResult r = env.reset(2);
    int episodes = 0, returns = 0, misses = 0;
    for (int k = 0; k < 3000; ++k) {
      ASSERT_TRUE(env.observation_space().contains(r.obs)) << name << " step " << k;
      for (std::size_t j = 0; j < env.sensor_count(); ++j) {
        const std::vector<double> from_obs = ranges_from_obs(env, r, j);
        for (std::size_t i = 0; i < from_obs.size(); ++i) {
          const double held = env.sonar_scan(j).ranges[i];
          ASSERT_GE(held, 0.0);
          ASSERT_LE(held, env.sonar(j).max_range());
          ASSERT_NEAR(from_obs[i], held, 1e-6 * env.sonar(j).max_range());
          (held < env.sonar(j).max_range() ? returns : misses)++;
        }
      }
      std::vector<double> a(env.action_space().size());
      for (auto& x : a) x = uniform(rng, -1.0, 1.0);
      r = env.step(a);
      if (r.terminated || r.truncated) {
        r = env.reset();
        ++episodes;
      }
    }
    EXPECT_GT(episodes, 5) << name;
    EXPECT_GT(returns, 1000) << name;  // the sonar sees things, and open water
    EXPECT_GT(misses, 1000) << name;
  }
}

// Range noise is seeded from the episode's seed: the same seed gives the same noisy ranges, another
// seed other ranges; from the same pose only the noise differs.
TEST(EnvSonar, SameSeedSameNoisyRanges) {
  auto run = [](std::uint64_t seed) {
    DockingEnv env(shipped("sonar-2d"));
    std::vector<float> tail;
    StepResult r = env.reset(seed);
    const std::vector<double> a = {0.6, 0.1, -0.1};
    for (int k = 0; k < 30 && !r.terminated && !r.truncated; ++k) {
      tail.insert(tail.end(), r.obs.begin() + 9, r.obs.end());
      r = env.step(a);
    }
    return tail;
  };
  EXPECT_EQ(run(5), run(5));
  EXPECT_NE(run(5), run(6));
  DockingEnv env(shipped("sonar-2d"));
  const Vec3 p(-5.0, 0.3, 0.0);  // facing the station: most beams return
  env.reset_to(p, 0.0, 11);
  const std::vector<double> a = env.sonar_scan(0).ranges;
  env.reset_to(p, 0.0, 11);
  const std::vector<double> b = env.sonar_scan(0).ranges;
  env.reset_to(p, 0.0, 12);
  const std::vector<double> c = env.sonar_scan(0).ranges;
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  std::vector<double> exact(32);
  env.sonar(0).scan_noiseless(env.state().body.p_W, env.state().body.q_WB, exact);
  double sum2 = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < 32; ++i) {
    if (exact[i] >= 15.0) {
      EXPECT_EQ(c[i], 15.0);  // a miss has no noise
      continue;
    }
    sum2 += (c[i] - exact[i]) * (c[i] - exact[i]);
    ++n;
  }
  ASSERT_GT(n, 10);
  EXPECT_GT(std::sqrt(sum2 / n), 0.02);  // noise std 0.05 m
  EXPECT_LT(std::sqrt(sum2 / n), 0.10);
}

// Sample-and-hold: the 1 Hz altimeter of sonar-3d scans every second control step and holds its
// (noisy) range in between; the 2 Hz sensors scan every step.
TEST(EnvSonar, SensorsSampleAndHoldAtTheirRate) {
  DockingEnv env(shipped("sonar-3d"));
  ASSERT_EQ(env.sonar(2).def().update_rate_hz, 1.0);
  StepResult r = env.reset(3);
  const std::vector<double> a = {0.5, 0.0, 0.0, 0.4, 0.4};  // surge and dive: the range changes
  double last_alt = env.sonar_scan(2).ranges[0];
  for (int k = 1; k <= 12; ++k) {
    r = env.step(a);
    EXPECT_EQ(env.sonar_scan(0).t, r.info.steps * 0.5);
    EXPECT_EQ(env.sonar_scan(2).t, 1.0 * std::floor(r.info.steps * 0.5));
    const double alt = env.sonar_scan(2).ranges[0];
    if (k % 2 == 1) EXPECT_EQ(alt, last_alt) << "held at step " << k;
    else EXPECT_NE(alt, last_alt) << "new scan at step " << k;
    EXPECT_FLOAT_EQ(r.obs.back(), static_cast<float>(alt / 30.0));
    last_alt = alt;
  }
}

// Obstacles are collision bodies: driving into the box stops at its face, with contacts.
TEST(EnvSonar, ObstaclesAreCollisionBodies) {
  auto s = test::sensing_scenario("box_hit.yaml", sensing_yaml(
      "map: {obstacles: [{box: {center: [0, -6, 2], half_extents: [0.5, 2.0, 1.0]}}]}\n", "planar", "[-7, -6, 0]"));
  DockingEnv env(s);
  env.reset_to(Vec3(-7, -6, 0), 0.0);
  const std::vector<double> full = {1.0, 0.0, 0.0, 0.0, 0.0};  // all five thrusters
  StepResult r;
  for (int k = 0; k < 40; ++k) r = env.step(full);
  EXPECT_GT(r.info.contact.onsets, 0);
  const double nose_x = env.state().body.p_W.x() + 1.35;
  EXPECT_LT(nose_x, -0.5 + 0.02);  // the face at x = -0.5
  EXPECT_GT(nose_x, -0.5 - 0.2);
}

TEST(EnvSonar, ScanRaysForSnapshots) {
  DockingEnv env(shipped("sonar-2d"));
  env.reset_to(Vec3(-5.0, 0.3, 0.0), 0.2, 1);
  const SonarScan& scan = env.sonar_scan(0);
  const SonarDef& def = env.sonar(0).def();
  const Mat3 R = scan.q_WB.toRotationMatrix();
  const auto rays = sonar_ray_polylines(def, scan.p_W, R, scan.ranges);
  ASSERT_EQ(rays.size(), 32u);
  int hits = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const Vec3 o = scan.p_W + R * def.position_B;
    ASSERT_EQ(rays[i].points.size(), 2u);
    EXPECT_TRUE(rays[i].points[0].isApprox(o, 1e-12));
    EXPECT_NEAR((rays[i].points[1] - o).norm(), scan.ranges[i], 1e-9);
    EXPECT_TRUE((rays[i].points[1] - o).normalized().isApprox(R * env.sonar(0).beam_directions_B()[i], 1e-9));
    EXPECT_FALSE(rays[i].start_marker);
    EXPECT_EQ(rays[i].end_marker, scan.ranges[i] < def.max_range);
    hits += rays[i].end_marker;
  }
  EXPECT_GT(hits, 5);
  SonarRayStyle only_hits;
  only_hits.draw_misses = false;
  EXPECT_EQ(sonar_ray_polylines(def, scan.p_W, R, scan.ranges, only_hits).size(), static_cast<std::size_t>(hits));
}
