// Start poses that put the hull into the station (issue 16): the segment-triangle distance
// against exact answers, the hull test against the shipped funnel, and the three places that use
// it: DockingEnv::reset_to (refused) and docksim simulate --start (tests/cli/test_cli.sh).
#include <gtest/gtest.h>

#include <cmath>

#include "docksim/env.h"
#include "docksim/hull_placement.h"
#include "docksim/kinematics.h"
#include "station/segment_triangle.h"
#include "support/test_scenarios.h"

using namespace docksim;

namespace {

const std::array<Vec3, 3> kTri = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 2, 0)};

std::shared_ptr<const ScenarioDef> scenario(const std::string& name, const std::string& spawn) {
  const std::string task = "  actuated: [surge, lat_rear, lat_front]\n  workspace: {x: [-9, 9], y: [-9, 9]}\n" + spawn;
  return std::make_shared<const ScenarioDef>(test::scenario_from_yaml(name, test::scenario_yaml(task)));
}

}  // namespace

TEST(SegmentTriangle, ExactDistances) {
  // Parallel to the triangle's plane, above its inside: the height.
  EXPECT_DOUBLE_EQ(segment_triangle_distance(Vec3(0.2, 0.2, 0.7), Vec3(0.8, 0.3, 0.7), kTri), 0.7);
  // Through it: 0; through the plane outside the triangle: not 0.
  EXPECT_EQ(segment_triangle_distance(Vec3(0.5, 0.5, -1), Vec3(0.5, 0.5, 1), kTri), 0.0);
  EXPECT_NEAR(segment_triangle_distance(Vec3(3, 3, -1), Vec3(3, 3, 1), kTri), std::sqrt(2.0) * 2.0, 1e-12);
  // Beside the hypotenuse x + y = 2, parallel to it, 0.5 out in the plane: 0.5.
  const Vec3 out = Vec3(1, 1, 0) + 0.5 * Vec3(1, 1, 0).normalized();
  EXPECT_NEAR(segment_triangle_distance(out + Vec3(-0.3, 0.3, 0), out + Vec3(0.3, -0.3, 0), kTri), 0.5, 1e-12);
  // Beside the edge x = 0 and above the plane: x = -1, z = 1, y in [0.5, 1.5]; the closest points
  // of the triangle lie on that edge, sqrt(1 + 1) away.
  EXPECT_NEAR(segment_triangle_distance(Vec3(-1, 0.5, 1), Vec3(-1, 1.5, 1), kTri), std::sqrt(2.0), 1e-12);
  // End point above the inside, the segment pointing away: that end's height.
  EXPECT_NEAR(segment_triangle_distance(Vec3(0.5, 0.5, 0.25), Vec3(0.5, 0.5, 5), kTri), 0.25, 1e-12);
  // Against brute force on random segments (the minimum over a fine sampling of the segment of
  // the exact point-triangle distance is an upper bound within the sampling step).
  Rng rng(3);
  for (int k = 0; k < 500; ++k) {
    Vec3 a, b;
    for (int i = 0; i < 3; ++i) a(i) = uniform(rng, -2, 3), b(i) = uniform(rng, -2, 3);
    double brute = 1e300;
    for (int j = 0; j <= 4000; ++j) brute = std::min(brute, point_triangle_distance(a + (b - a) * (j / 4000.0), kTri));
    const double d = segment_triangle_distance(a, b, kTri);
    EXPECT_LE(d, brute + 1e-12);
    EXPECT_GE(d, brute - (b - a).norm() / 4000.0 - 1e-12) << k;
  }
}

TEST(HullPlacement, TheShippedFunnel) {
  const auto s = scenario("free.yaml", "");
  const HullPlacement p(*s);
  const Quat level = quat_from_euler(0, 0, 0);
  // The station at (0, 0, 2), opening towards -x, back plate at x = 0 (nose goal), bore radius 0.17 m.
  EXPECT_FALSE(p.overlaps_station(Vec3(-6, 0, 2), level));        // in front of the opening
  EXPECT_FALSE(p.overlaps_station(Vec3(-1.40, 0, 2), level));     // docked: nose 5 cm short of the back plate
  EXPECT_TRUE(p.overlaps_station(Vec3(-0.5, 0, 2), level));       // nose through the back plate
  EXPECT_TRUE(p.overlaps_station(Vec3(-1.0, 0.6, 2), level));     // beside the mouth, into its cone
  EXPECT_TRUE(p.overlaps_station(Vec3(-1.4, 0, 2), quat_from_euler(0, 0, 1.5708)));  // across the tube
  EXPECT_FALSE(p.overlaps_station(Vec3(-1.4, 2.0, 2), quat_from_euler(0, 0, 1.5708)));
  // No collisions, nothing to test.
  const auto ghost = std::make_shared<const ScenarioDef>(test::scenario_from_yaml(
      "ghost.yaml", test::scenario_yaml("", "  collisions: false\n  docking: {success: {type: paper_box}}\n")));
  EXPECT_FALSE(HullPlacement(*ghost).overlaps_station(Vec3(-0.5, 0, 2), level));
}

TEST(HullPlacement, ResetToRefusesAStartIntoTheWalls) {
  DockingEnv env(scenario("reset_to.yaml", ""));
  EXPECT_THROW(env.reset_to(Vec3(-0.5, 0, 0), 0.0), std::invalid_argument);  // body origin in S: nose through the plate
  EXPECT_THROW(env.reset_to(Vec3(-1.4, 0, 0), 1.5708), std::invalid_argument);  // across the tube
  EXPECT_NO_THROW(env.reset_to(Vec3(-6, 0, 0), 0.0));
  EXPECT_NO_THROW(env.reset_to(Vec3(-1.40, 0, 0), 0.0));  // docked, nose 5 cm short of the back plate
}

// The map's solids (sonar-2d: a pile, a moored box, a flat seabed at 6 m) are tested like the
// station: a start in the pile or the seabed is refused, and a random spawn that lands in one
// is drawn again.
namespace {
std::shared_ptr<const ScenarioDef> sonar2d() {
  return std::make_shared<const ScenarioDef>(load_scenario(test::source_path("scenarios/sonar-2d.yaml")));
}
}  // namespace

TEST(HullPlacement, MapObstaclesAndTheSeabed) {
  const auto s = sonar2d();
  const HullPlacement p(*s);
  const Quat level = quat_from_euler(0, 0, 0);
  // The pile: a cylinder of radius 0.3 m at x = -2.5, y = -8, z 1..6 m; the hull 0.2 m thick
  // (DeepLeng's capsule), level, its body origin at depth 2 m.
  EXPECT_EQ(p.solid_at(Vec3(-2.5, -8.0, 2.0), level), "map obstacle 0 (map.obstacles[0])");
  EXPECT_EQ(p.solid_at(Vec3(-2.5, -8.0 + 0.3 + 0.5 * s->vehicle.hull.diameter + 0.01, 2.0), level), std::nullopt);
  EXPECT_EQ(p.solid_at(Vec3(-2.5, -8.0 + 0.3 + 0.5 * s->vehicle.hull.diameter - 0.01, 2.0), level),
            "map obstacle 0 (map.obstacles[0])");
  // The flat seabed at 6 m: touched from above, and the whole half-space below it.
  const double r = 0.5 * s->vehicle.hull.diameter;
  EXPECT_EQ(p.solid_at(Vec3(-6, 4, 6.0 - r - 0.01), level), std::nullopt);
  EXPECT_EQ(p.solid_at(Vec3(-6, 4, 6.0 - r + 0.01), level), "the seabed");
  EXPECT_EQ(p.solid_at(Vec3(-6, 4, 9.0), level), "the seabed");
  EXPECT_EQ(p.solid_at(Vec3(-0.5, 0, 2), level), "the station's walls");
  EXPECT_FALSE(p.map_solid_at(Vec3(-0.5, 0, 2), level));
  EXPECT_TRUE(HullPlacement::has_map_solids(*s));
  // map.collisions: false — the solids are only in the sonar's map, nothing to hit.
  ScenarioDef ghost = *s;
  ghost.map_collisions = false;
  EXPECT_FALSE(HullPlacement::has_map_solids(ghost));
  EXPECT_EQ(HullPlacement(ghost).solid_at(Vec3(-2.5, -8.0, 2.0), level), std::nullopt);
  DockingEnv env(s);
  EXPECT_THROW(env.reset_to(Vec3(-2.5, -8.0, 0.0), 0.0), std::invalid_argument);  // S = W shifted by 2 m in z
}

TEST(HullPlacement, SpawnsAreDrawnAgainOutOfTheMapsSolids) {
  // sonar-2d with its pile moved into the spawn band's corner |x|, |y| in [7, 8.6] m (to x = -7.8,
  // y = -8): drawn without the test, some starts put the hull into it.
  auto moved = std::make_shared<ScenarioDef>(*sonar2d());
  for (auto& v : moved->obstacle_meshes_W[0].vertices) v.x() -= 5.3;
  const std::shared_ptr<const ScenarioDef> s = moved;
  const HullPlacement p(*s);
  auto ghost = std::make_shared<ScenarioDef>(*s);
  ghost->map_collisions = false;  // no redraws
  int in_pile_without = 0, in_pile_with = 0;
  DockingEnv with(s), without(ghost);
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    with.reset(seed);
    without.reset(seed);
    in_pile_without += p.map_solid_at(without.state().body.p_W, without.state().body.q_WB);
    in_pile_with += p.map_solid_at(with.state().body.p_W, with.state().body.q_WB);
  }
  EXPECT_GT(in_pile_without, 0) << "the band should cross the pile";
  EXPECT_EQ(in_pile_with, 0);
  // A spawn region with no free start at all is refused, naming the key.
  auto blocked = std::make_shared<ScenarioDef>(*s);
  blocked->map_scene.seabed_depth = 1.0;  // above every start (depth 2 m)
  blocked->sensors.clear();
  blocked->task.observe_sonar = false;
  DockingEnv env(blocked);
  try {
    env.reset(0);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("task.spawn: 1000 starts drawn from the spawn region in a row put the "
                                         "vehicle's hull into a map obstacle or the seabed"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("in the seabed"), std::string::npos) << e.what();
  }
}
