// Engine speed: physics substeps/s and control steps/s of the Bullet path, planar and 6-DOF,
// against the independent RK4 reference integrator on the same maneuver in the same run.
// Counters: "substeps" = physics steps per second (items), "control_steps" per second.
#include <benchmark/benchmark.h>

#include "docksim/simulator.h"
#include "reference_fossen.h"

using namespace docksim;

namespace {

VehicleDef deepleng() { return load_vehicle(std::string(DOCKSIM_SOURCE_DIR) + "/assets/vehicles/deepleng.yaml"); }

// A turning, reversing maneuver with a 0.3 m/s current: every hydrodynamic term is active.
std::vector<double> command_at(std::int64_t k) {
  const int phase = static_cast<int>((k / 20) % 4);
  switch (phase) {
    case 0: return {1.0, -0.6, 0.6, 0.3, 0.3};
    case 1: return {0.5, 1.0, 1.0, -0.3, 0.2};
    case 2: return {-1.0, 0.4, -0.4, 0.0, 0.0};
    default: return {0.8, 0.0, 0.0, 0.5, 0.5};
  }
}

void BM_Simulator(benchmark::State& st, Mode mode, double physics_step) {
  CurrentDef c;
  c.type = CurrentType::kConstant;
  c.velocity_W = Vec3(0.3, 0.1, 0.0);
  SimDef sd;
  sd.mode = mode;
  sd.physics_step = physics_step;
  auto model = compile_model(deepleng(), c, sd);
  Simulator sim(model);
  Vec6 e0 = Vec6::Zero();
  e0(2) = 2.0;
  State s = sim.reset(e0, Vec6::Zero(), 1);
  std::int64_t k = 0;
  std::vector<std::vector<double>> cmds;
  for (int i = 0; i < 80; ++i) cmds.push_back(command_at(i));
  for (auto _ : st) {
    sim.step(s, cmds[static_cast<std::size_t>(k % 80)]);
    if (++k % 240 == 0) s = sim.reset(e0, Vec6::Zero(), 1);  // keep the vehicle near its start
  }
  st.counters["control_steps"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["substeps"] = benchmark::Counter(static_cast<double>(st.iterations() * model->substeps_per_control),
                                               benchmark::Counter::kIsRate);
}

void BM_Reference(benchmark::State& st, bool planar, double dt) {
  reference::RefOptions o;
  o.planar = planar;
  o.current_W = Eigen::Vector3d(0.3, 0.1, 0.0);
  o.dt = dt;
  reference::ReferenceFossen ref(deepleng(), o);
  reference::Vec6 e0 = reference::Vec6::Zero();
  e0(2) = 2.0;
  auto s = ref.initial_state(e0, reference::Vec6::Zero());
  std::vector<std::vector<double>> cmds;
  for (int i = 0; i < 80; ++i) cmds.push_back(command_at(i));
  std::int64_t k = 0;
  for (auto _ : st) {
    ref.advance(s, cmds[static_cast<std::size_t>(k % 80)], 0.5);
    if (++k % 240 == 0) s = ref.initial_state(e0, reference::Vec6::Zero());
  }
  st.counters["control_steps"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["substeps"] = benchmark::Counter(static_cast<double>(st.iterations()) * (0.5 / dt),
                                               benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK_CAPTURE(BM_Simulator, planar_h0.01, Mode::kPlanar, 0.01);
BENCHMARK_CAPTURE(BM_Simulator, 6dof_h0.01, Mode::kSixDof, 0.01);
BENCHMARK_CAPTURE(BM_Reference, planar_rk4_h0.01, true, 0.01);
BENCHMARK_CAPTURE(BM_Reference, 6dof_rk4_h0.01, false, 0.01);
BENCHMARK_CAPTURE(BM_Reference, planar_rk4_h0.001, true, 0.001);
BENCHMARK_CAPTURE(BM_Reference, 6dof_rk4_h0.001, false, 0.001);

BENCHMARK_MAIN();
