// docksim simulate — open-loop replay of thruster commands.
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>

#include "commands.h"
#include "docksim/actions_csv.h"
#include "docksim/csv_io.h"
#include "docksim/env.h"
#include "docksim/hull_placement.h"
#include "docksim/kinematics.h"
#include "docksim/output_dir.h"
#include "docksim/scenario.h"
#include "docksim/error.h"
#include "docksim/free_surface.h"
#include "docksim/simulator.h"
#include "docksim/trajectory_io.h"

namespace docksim::cli {

namespace {

struct SimulateOptions {
  std::string input;
  std::string actions;
  std::string out;
  std::string mode = "6dof";
  double control_step = SimDef{}.control_step;  // the defaults are the Model's (model.h)
  double physics_step = SimDef{}.physics_step;
  std::vector<double> current;  // vx, vy, vz
  std::vector<double> start = {0, 0, 2, 0, 0, 0};
  std::uint64_t seed = 0;
  bool mode_given = false, control_step_given = false, physics_step_given = false, start_given = false,
       seed_given = false;
};

int run_simulate(const SimulateOptions& o) {
  // A vehicle file alone, or a scenario (its vehicle, station, map, water, current and first spawn).
  std::vector<std::string> warnings;
  std::optional<ScenarioDef> scenario;
  if (is_scenario_file(o.input)) {
    scenario = load_scenario(o.input);
    warnings = scenario->warnings;
  }
  VehicleDef vehicle = scenario ? scenario->vehicle : load_vehicle(o.input, &warnings);
  for (const auto& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  SimDef sim = scenario ? scenario->sim : SimDef{};
  if (!scenario || o.mode_given) sim.mode = o.mode == "planar" ? Mode::kPlanar : Mode::kSixDof;
  if (!scenario || o.control_step_given) sim.control_step = o.control_step;
  if (!scenario || o.physics_step_given) sim.physics_step = o.physics_step;
  if (const std::string why = time_step_problem(sim.control_step, sim.physics_step); !why.empty())
    throw std::invalid_argument(fmt::format("{}: {}", o.control_step_given && !o.physics_step_given ? "--control-step"
                                                                                                   : "--physics-step",
                                            why));
  CurrentDef current = scenario ? scenario->current : CurrentDef{};
  if (!o.current.empty()) {
    current.type = CurrentType::kConstant;
    current.velocity_W = Vec3(o.current[0], o.current[1], o.current[2]);
  }
  auto actions = read_actions_csv(o.actions, vehicle);
  // A scenario compiles as in `docksim run` (compile_scenario: its station, obstacles and seabed
  // collide), with this command's time steps, mode and current.
  std::shared_ptr<const Model> model;
  if (scenario) {
    ScenarioDef def = *scenario;
    def.sim = sim;
    def.current = current;
    model = compile_scenario(def);
  } else {
    model = compile_model(vehicle, current, sim);
  }
  Simulator simulator(model);
  Vec6 eta0, nu0 = Vec6::Zero();
  for (int i = 0; i < 6; ++i) eta0(i) = o.start[static_cast<std::size_t>(i)];
  if (scenario && !o.start_given) {  // the scenario's first spawn (what `docksim run` starts from)
    Rng rng(derive_seed(o.seed_given ? o.seed : scenario->seed, SeedStream::kSpawns));
    const Spawn sp = draw_spawn(scenario->task.spawn, scenario->station.docking.goal_S, sim.mode, rng);
    eta0 = spawn_pose_W(station_frame(scenario->station), sp.p_S, sp.yaw_S);
  }
  {  // a start pose in free water: not inside the station's walls (a hull started there would be
     // pushed through them, hull_placement.h), not out of the water (free_surface.h)
    const bool planar = sim.mode == Mode::kPlanar;
    const Quat q = quat_from_euler(planar ? 0.0 : eta0(3), planar ? 0.0 : eta0(4), eta0(5));
    const std::string pose = fmt::format("--start: the pose ({:g}, {:g}, {:g}) m, ({:g}, {:g}, {:g}) rad puts ", eta0(0),
                                         eta0(1), eta0(2), eta0(3), eta0(4), eta0(5));
    if (const auto solid = scenario ? HullPlacement(*scenario).solid_at(eta0.head<3>(), q) : std::nullopt)
      throw std::invalid_argument(pose + "the vehicle's hull into " + *solid + " (expected a pose in free water)");
    if (hull_breaks_surface(model->vehicle.hull, eta0.head<3>(), q))
      throw std::invalid_argument(pose + fmt::format("part of the vehicle's hull out of the water (its top at depth "
                                                     "{:.3g} m; expected the whole hull below the surface, z > 0 down)",
                                                     hull_top_z(model->vehicle.hull, eta0.head<3>(), q)));
  }
  State s = simulator.reset(eta0, nu0, o.seed);

  check_can_create(o.out, "--out");
  AtomicFile file(o.out);
  write_csv_header(file.out(), trajectory_columns(model->vehicle));
  write_trajectory_values(file.out(), simulator.model(), s);
  file.out() << '\n';
  bool surfaced = false;
  for (const auto& cmd : actions) {
    simulator.step(s, cmd);
    if (s.status != SimStatus::kOk) break;
    write_trajectory_values(file.out(), simulator.model(), s);
    file.out() << '\n';
    surfaced = hull_breaks_surface(model->vehicle.hull, s.body.p_W, s.body.q_WB);
    if (surfaced) break;  // the row where it happened is the last
  }
  file.commit();
  if (s.status != SimStatus::kOk) std::fprintf(stderr, "warning: %s; trajectory ends there\n", s.warning.c_str());
  if (surfaced)
    std::fprintf(stderr, "warning: the hull reached the water's surface at control step %lld (t = %g s; docksim models a "
                 "fully submerged hull, so the trajectory ends there; %zu of %zu action rows used)\n",
                 static_cast<long long>(s.step), s.step * sim.control_step, static_cast<std::size_t>(s.step), actions.size());
  const Vec6 e = eta(s);
  std::printf("simulated %s, %s mode, %lld control steps of %g s (%d substeps of %g s)\n", model->vehicle.name.c_str(),
              to_string(sim.mode), static_cast<long long>(s.step), sim.control_step, model->substeps_per_control,
              sim.physics_step);
  std::printf("final pose: x %.3f m, y %.3f m, z %.3f m, yaw %.1f deg\n", e(0), e(1), e(2), e(5) * 57.29577951308232);
  std::printf("trajectory written to %s\n", std::filesystem::absolute(o.out).c_str());
  return 0;
}

}  // namespace

Action add_simulate(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  app.add_option("vehicle_or_scenario", o->input,
                 "Vehicle file (assets/vehicles/*.yaml) or scenario (scenarios/*.yaml: its vehicle, station, "
                 "current and time steps; options given explicitly override it)")->required();
  app.add_option("--actions", o->actions,
                 "CSV of normalised commands in [-1, 1]: a header of thruster names, one row per control step "
                 "(missing thrusters get 0)")->required();
  app.add_option("--out", o->out, "Trajectory CSV to write")->required();
  app.add_option("--mode", o->mode, "planar (surge, sway, yaw) or 6dof")
      ->check(CLI::IsMember({"planar", "6dof"}))->capture_default_str();
  app.add_option("--control-step", o->control_step, "Command hold time [s]")->capture_default_str();
  app.add_option("--physics-step", o->physics_step, "Physics substep [s]; must divide the control step")
      ->capture_default_str();
  app.add_option("--current", o->current, "Constant current vx,vy,vz in the world frame (NED) [m/s]")
      ->delimiter(',')->expected(3);
  app.add_option("--start", o->start, "Initial pose x,y,z,phi,theta,psi (NED, rad); a scenario defaults to its first spawn")
      ->delimiter(',')->expected(6)->capture_default_str();
  app.add_option("--seed", o->seed, "Seed of the current process (and of a scenario's spawn)")->capture_default_str();
  return [o, &app] {
    o->mode_given = app.count("--mode") > 0;
    o->control_step_given = app.count("--control-step") > 0;
    o->physics_step_given = app.count("--physics-step") > 0;
    o->start_given = app.count("--start") > 0;
    o->seed_given = app.count("--seed") > 0;
    return run_simulate(*o);
  };
}

}  // namespace docksim::cli
