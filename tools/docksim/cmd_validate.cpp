// docksim validate — check a scenario and summarise what it describes.
#include <cstdio>

#include <fmt/format.h>

#include "commands.h"
#include "docksim/env.h"
#include "docksim/scenario.h"
#include "docksim/thrusters.h"

namespace docksim::cli {

namespace {

const char* spawn_name(SpawnType t) {
  switch (t) {
    case SpawnType::kBand: return "band";
    case SpawnType::kUniformRing: return "uniform_ring";
    case SpawnType::kFixed: return "fixed";
  }
  return "?";
}

const char* current_name(CurrentType t) {
  switch (t) {
    case CurrentType::kNone: return "none";
    case CurrentType::kConstant: return "constant";
    case CurrentType::kGaussMarkov: return "gauss_markov";
  }
  return "?";
}

int validate(const std::string& path) {
  auto s = std::make_shared<const ScenarioDef>(load_scenario(path));
  DockingEnv env(s);  // compiles the model: everything a run needs is checked
  const VehicleDef& v = s->vehicle;
  std::printf("%s: ok\n", s->file.c_str());
  std::printf("  name          %s (%s), seed %llu\n", s->name.c_str(), to_string(s->sim.mode),
              static_cast<unsigned long long>(s->seed));
  std::printf("  time          control step %g s = %d physics steps of %g s, at most %d steps (%g s)\n",
              s->sim.control_step, env.model().substeps_per_control, s->sim.physics_step, s->task.max_steps,
              s->task.max_steps * s->sim.control_step);
  std::printf("  water         density %g kg/m^3, current %s\n", s->sim.water_density, current_name(s->current.type));
  std::printf("  vehicle       %s (%s): %g kg, hull %g x %g m, %zu thrusters, top surge speed %.3f m/s\n",
              v.name.c_str(), s->vehicle_file.c_str(), v.mass, v.hull.length, v.hull.diameter, v.thrusters.size(),
              steady_surge_speed(v, [&] {
                double t = 0;
                for (const auto& th : v.thrusters)
                  t += peak_thrust(th) * std::max(0.0, th.direction_B.x());
                return t;
              }()));
  std::string actions;
  for (const auto& n : env.action_space().names) actions += (actions.empty() ? "" : ", ") + n;
  std::printf("  actions       %s\n", actions.c_str());
  std::printf("  observation   %zu values\n", env.observation_space().size());
  const StationDef& st = s->station;
  std::printf("  station       at (%g, %g, %g) m, yaw %.3f rad\n", st.position_W.x(), st.position_W.y(),
              st.position_W.z(), st.yaw);
  if (s->station_mesh_W) {
    const auto b = s->station_mesh_W->bounds();
    std::printf("  station mesh  %s: %zu triangles, area %.3f m^2, world bounds [%.3f, %.3f] x [%.3f, %.3f] x [%.3f, %.3f] m%s\n",
                st.mesh->path.c_str(), s->station_mesh_W->triangles.size(), s->station_mesh_W->area(), b.min().x(),
                b.max().x(), b.min().y(), b.max().y(), b.min().z(), b.max().z(), st.collisions ? "" : " (no collisions)");
  } else {
    std::printf("  station mesh  none (no collision geometry)\n");
  }
  const DockingDef& d = st.docking;
  std::printf("  goal          nose at (%g, %g, %g) in the station frame\n", d.goal_S.x(), d.goal_S.y(), d.goal_S.z());
  std::printf("  region        %g m deep, half-angles %g rad (y), %g rad (z)\n", d.region.length, d.region.half_angle_y,
              d.region.half_angle_z);
  std::printf("  success       %s\n", describe_success_test(d, s->sim.mode).c_str());
  const TaskDef& t = s->task;
  std::printf("  workspace     x [%g, %g], y [%g, %g]%s m (nose, station frame)\n", t.workspace_min_S.x(),
              t.workspace_max_S.x(), t.workspace_min_S.y(), t.workspace_max_S.y(),
              s->sim.mode == Mode::kSixDof ? fmt::format(", z [{:g}, {:g}]", t.workspace_min_S.z(), t.workspace_max_S.z()).c_str() : "");
  std::printf("  spawn         %s\n", spawn_name(t.spawn.type));
  std::printf("  reward        %s", to_string(t.reward.type));
  if (t.reward.shaping.type != ShapingType::kNone)
    std::printf(" + %s shaping (weight %g per rad, gamma %g)", to_string(t.reward.shaping.type), t.reward.shaping.weight,
                t.reward.shaping.gamma);
  std::printf("\n");
  std::printf("  outputs       %s\n", s->outputs.dir.c_str());
  for (const auto& w : s->warnings) std::printf("  warning       %s\n", w.c_str());
  return 0;
}

}  // namespace

Action add_validate(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  app.add_option("scenario", *path, "Scenario file")->required();
  return [path] { return validate(*path); };
}

}  // namespace docksim::cli
