// The vehicle against the station: contacts are reported and the hull never passes through a
// wall, head-on or glancing, at top speed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <optional>

#include "docksim/env.h"
#include "docksim/kinematics.h"
#include "docksim/simulator.h"
#include "station/segment_triangle.h"
#include "support/test_scenarios.h"

using namespace docksim;

namespace {

// Distance from point p to triangle (a, b, c): the engine's Ericson 5.1.5, itself checked against
// brute force in tests/test_hull_placement.cpp.
double point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  return docksim::point_triangle_distance(p, std::array<Vec3, 3>{a, b, c});
}

// Smallest distance from the hull's axis (sampled every 2 cm) to the station surface, minus
// the hull radius: negative means the hull is inside a wall by that much.
double hull_clearance(const DockingEnv& env, const TriangleMesh& mesh) {
  const VehicleDef& v = env.model().vehicle;
  const double r = 0.5 * v.hull.diameter, half = 0.5 * v.hull.length - r;
  double best = INFINITY;
  for (double s = -half; s <= half + 1e-9; s += 0.02) {
    const Vec3 p = env.state().body.p_W + env.state().body.q_WB * (v.hull.center_B + Vec3(s, 0, 0));
    for (const auto& t : mesh.triangles)
      best = std::min(best, point_triangle_distance(p, mesh.vertices[t.x()], mesh.vertices[t.y()], mesh.vertices[t.z()]));
  }
  return best - r;
}

struct Impact {
  const char* name;
  Vec3 start_S;   // body origin
  double yaw_S;
  ContactZone first_zone;  // where on the station the first contact is (contact_quality.h)
};

}  // namespace

class WallImpact : public ::testing::TestWithParam<Impact> {};

TEST_P(WallImpact, HullNeverPassesThroughAWallAtTopSpeed) {
  auto s = std::make_shared<const ScenarioDef>(test::scenario_from_yaml(
      "impact.yaml", test::scenario_yaml("  workspace: {x: [-20, 20], y: [-20, 20]}\n  actuated: [surge, lat_rear, lat_front]\n")));
  DockingEnv env(s);
  env.reset_to(GetParam().start_S, GetParam().yaw_S);
  const TriangleMesh& mesh = *s->station_mesh_W;
  double top_speed = 0, min_clearance = INFINITY;
  int contacts = 0;
  std::optional<ContactZone> first;
  for (int k = 0; k < 60; ++k) {  // 30 s at full surge thrust
    const std::vector<double> full = {1.0, 0.0, 0.0};
    StepResult r = env.step(full);
    top_speed = std::max(top_speed, nu(env.model(), env.state())(0));
    const bool near = (s->station_mesh_W->bounds().exteriorDistance(env.state().body.p_W)) < 2.0;
    if (near) min_clearance = std::min(min_clearance, hull_clearance(env, mesh));
    contacts = r.info.contact.onsets;
    for (const auto& c : env.state().contact_events) {
      EXPECT_NEAR(c.normal_W.norm(), 1.0, 1e-9);
      EXPECT_GE(c.impulse, 0.0);
      if (!first) first = env.contact_classifier().classify(c);
    }
  }
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(to_string(*first), std::string(to_string(GetParam().first_zone)));
  EXPECT_GT(top_speed, 1.25) << "the impact happened near top speed (1.29 m/s)";
  EXPECT_GE(contacts, 1) << "the vehicle hit the station";
  EXPECT_GT(min_clearance, -0.02) << "the hull entered a wall by " << -min_clearance << " m";
}

// Body origins 1.35 m behind the nose. Head-on: from behind into the back plate (x = 0.02).
// Glancing: 20 and 35 degrees onto the outer wall of the tube and the cone.
INSTANTIATE_TEST_SUITE_P(Station, WallImpact,
                         ::testing::Values(Impact{"HeadOnBackPlate", Vec3(14.0, 0.0, 0.0), M_PI, ContactZone::kOutside},
                                           Impact{"HeadOnConeOutside", Vec3(14.0, 0.4, 0.0), M_PI, ContactZone::kOutside},
                                           Impact{"GlancingTube20deg", Vec3(12.0, 4.6, 0.0), M_PI + 0.35, ContactZone::kOutside},
                                           Impact{"GlancingCone35deg", Vec3(6.0, -6.0, 0.0), M_PI - 0.61, ContactZone::kOutside},
                                           Impact{"FrontIntoRim", Vec3(-16.0, 0.5, 0.0), 0.0, ContactZone::kMouth},
                                           Impact{"OffAxisIntoCone", Vec3(-16.0, 0.25, 0.0), 0.0, ContactZone::kCone}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(Contacts, EventsCarryTimePointAndNormal) {
  auto s = std::make_shared<const ScenarioDef>(test::scenario_from_yaml(
      "contact.yaml", test::scenario_yaml("  workspace: {x: [-20, 20], y: [-20, 20]}\n  actuated: [surge, lat_rear, lat_front]\n")));
  DockingEnv env(s);
  env.reset_to(Vec3(6.0, 0.0, 0.0), M_PI);  // nose 4.65 m behind the back plate, pointing at it
  const std::vector<double> half = {0.6, 0.0, 0.0};
  bool seen = false;
  for (int k = 0; k < 40 && !seen; ++k) {
    env.step(half);
    for (const auto& c : env.state().contact_events) {
      seen = true;
      EXPECT_GT(c.t, 0.0);
      EXPECT_LE(c.t, env.state().t + 1e-12);
      EXPECT_NEAR(c.point_W.x(), 0.02, 0.01) << "on the back face of the plate";
      EXPECT_GT(c.normal_W.x(), 0.9) << "pointing from the station to the vehicle";
      EXPECT_GT(c.impulse, 0.0);
    }
  }
  EXPECT_TRUE(seen);
}

// An episode does not depend on the one before it: after an episode wedged in the funnel, one
// that starts where it ended runs bit for bit as in a fresh simulator. (Simulator::reset drops
// Bullet's cached contact points; with docksim's capsule contacts they happen not to change the
// result today — the test passes without that too — so this guards any state a simulator carries
// from one episode into the next: contact caches, the saved step, the free-water bounds.)
TEST(Contacts, ResetForgetsTheLastEpisodesContacts) {
  const ScenarioDef def = test::scenario_from_yaml(
      "contact-reset.yaml", test::scenario_yaml("  workspace: {x: [-20, 20], y: [-20, 20]}\n"));
  const std::shared_ptr<const Model> model = compile_scenario(def);
  std::vector<double> push(model->vehicle.thrusters.size(), 0.0);
  push[0] = 0.6;  // surge: into the funnel
  push[1] = 0.4;  // and sideways, wedging it
  Simulator used(model);
  State s = used.reset(Vec6((Eigen::Matrix<double, 6, 1>() << -4.0, 0.3, 2, 0, 0, 0.15).finished()), Vec6::Zero(), 1);
  int pressed = 0;
  for (int k = 0; k < 60 && pressed < 10; ++k) {
    used.step(s, push);
    pressed += s.touching ? 1 : 0;
  }
  ASSERT_EQ(pressed, 10) << "the hull did not stay pressed against the back plate";
  const Vec6 pressed_eta = eta(s);
  auto run = [&](Simulator& sim) {
    State st = sim.reset(pressed_eta, Vec6::Zero(), 1);
    std::vector<double> bits;
    for (int k = 0; k < 6; ++k) {
      sim.step(st, push);
      for (int i = 0; i < 3; ++i) bits.insert(bits.end(), {st.body.p_W(i), st.body.v_half_W(i), st.body.w_half_W(i)});
      bits.push_back(st.contact_impulse);
    }
    EXPECT_GT(st.contact_impulse, 0.0) << "the compared episode is in contact";
    return bits;
  };
  const std::vector<double> again = run(used);
  Simulator fresh(model);
  const std::vector<double> first = run(fresh);
  ASSERT_EQ(again.size(), first.size());
  EXPECT_EQ(std::memcmp(again.data(), first.data(), sizeof(double) * first.size()), 0);
}

// Continuous collision (speculative contacts, capsule_triangle.h): a hull held in the bore by a
// strong current across it or along it stays out of the 20 mm walls. Deepest overlap of the
// hull's surface with the tube (radius 0.17 m) and of the nose with the back plate's face: at
// most 5 mm (issue 13's bound up to 10 m/s; measured: none, the hull rests 2-3 mm off the walls,
// their collision margin, up to 20 m/s), and the current does press it there (within 10 mm).
TEST(Contacts, StrongCurrentsDoNotPushTheHullThroughTheWalls) {
  struct Case {
    double speed, bound;  // [m/s], [m]
  };
  for (const Case c : {Case{2.0, 0.005}, Case{5.0, 0.005}, Case{10.0, 0.005}, Case{20.0, 0.005}}) {
    for (int along = 0; along < 2; ++along) {
      ScenarioDef sd = test::scenario_from_yaml(
          "current.yaml", test::scenario_yaml("  workspace: {x: [-50, 50], y: [-50, 50]}\n  actuated: [surge, lat_rear, lat_front]\n"));
      sd.current.type = CurrentType::kConstant;
      sd.current.velocity_W = along ? Vec3(c.speed, 0, 0) : Vec3(0, c.speed, 0);
      DockingEnv env(std::make_shared<const ScenarioDef>(sd));
      env.reset_to(Vec3(-1.0 - env.model().vehicle.nose_B.x(), 0, 0), 0.0);  // nose 1 m deep on the axis
      const std::vector<double> idle = {0, 0, 0};
      double deepest = -1.0;  // signed: < 0 a gap, > 0 an overlap [m]
      for (int k = 0; k < 10; ++k) {
        env.step(idle);
        const BodyState& b = env.state().body;
        const VehicleDef& v = env.model().vehicle;
        deepest = std::max(deepest, env.nose_rel_S().x());  // past the back plate's face (x = 0)
        for (double s = -0.5 * v.hull.length + 0.14; s <= 0.5 * v.hull.length - 0.14; s += 0.02) {
          const Vec3 p = b.p_W + b.q_WB * (v.hull.center_B + Vec3(s, 0, 0)) - sd.station.position_W;
          if (p.x() > -1.8 && p.x() < 0.0) deepest = std::max(deepest, std::hypot(p.y(), p.z()) + 0.14 - 0.17);
        }
      }
      EXPECT_LE(deepest, c.bound) << c.speed << " m/s " << (along ? "along" : "across") << " the axis";
      EXPECT_GT(deepest, -0.010) << c.speed << " m/s " << (along ? "along" : "across") << ": pressed against a wall";
    }
  }
}
