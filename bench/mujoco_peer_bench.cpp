// docksim against a MuJoCo peer (Debian's MuJoCo 2.2.2), side by side in one run.
//
// The peer is the same DeepLeng in MuJoCo: planar (slide x, slide y, hinge yaw) or 6 DOF (a
// free joint), one capsule hull, three static box walls (a stand-in for a station, 10 m away
// from the starts), the same 0.01 s substeps and 0.5 s control steps. Each substep the Fossen
// acceleration is computed with docksim's own hydrodynamics (hydro_wrench + the mass inverse,
// the thrust of the held commands) and applied through qfrc_applied as M qacc (plus MuJoCo's
// own bias forces, which it subtracts again), so both engines integrate the same dynamics and
// the comparison is of the rigid-body and collision machinery plus what wraps it. Protocol, both
// sides: random commands in [-1, 1] held for 10 control steps, a reset every 150 steps (or
// when docksim's episode ends first), starts from the scenario's spawn distribution.
// Reported: time per control step; counter "control_steps" per second. bench/ratios.py prints
// each benchmark's ratio to the first (docksim planar). BM_Interleaved runs both sides in
// alternating blocks and reports the ratio of their CPU times (mujoco_over_docksim): the ratio
// to quote on a machine whose speed drifts.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <ctime>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "docksim/env.h"
#include "docksim/hydrodynamics.h"
#include "docksim/kinematics.h"

using namespace docksim;

namespace {

constexpr int kHold = 10, kEpisode = 150;

std::shared_ptr<const ScenarioDef> scenario(const char* name) {
  return std::make_shared<const ScenarioDef>(
      load_scenario(std::string(DOCKSIM_SOURCE_DIR) + "/scenarios/" + name + ".yaml"));
}

// docksim's side of the protocol: random commands held kHold steps, a reset every kEpisode steps
// or when the episode ends first.
class DocksimRunner {
 public:
  explicit DocksimRunner(const char* name) : env_(scenario(name)), rng_(1), a_(env_.action_space().size()) {
    env_.reset(0);
  }
  void step() {
    if (k_ % kHold == 0)
      for (auto& x : a_) x = uniform(rng_, -1.0, 1.0);
    const StepResult r = env_.step(a_);
    free_steps += env_.state().free_step ? 1.0 : 0.0;
    free_substeps += env_.state().free_substeps;
    if (++k_ == kEpisode || r.terminated || r.truncated) {
      env_.reset();
      k_ = 0;
    }
  }
  const DockingEnv& env() const { return env_; }
  double free_steps = 0.0, free_substeps = 0.0;

 private:
  DockingEnv env_;
  Rng rng_;
  std::vector<double> a_;
  int k_ = 0;
};

void BM_Docksim(benchmark::State& st, const char* name) {
  DocksimRunner ds(name);
  for (auto _ : st) ds.step();
  const double n = static_cast<double>(st.iterations());
  st.counters["control_steps"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
  st.counters["free_share"] = ds.free_steps / n;  // steps on the free path
  st.counters["free_substep_share"] =             // substeps on it, also in steps near the station
      ds.free_substeps / (n * ds.env().model().substeps_per_control);
}

// The MuJoCo model of the vehicle and three walls; planar or with a free joint.
std::string mjcf(const Model& m, bool six) {
  const VehicleDef& v = m.vehicle;
  const double r = 0.5 * v.hull.diameter, half = 0.5 * v.hull.length - r, cx = v.hull.center_B.x();
  const std::string joints = six ? "<freejoint/>"
                                 : "<joint type=\"slide\" axis=\"1 0 0\"/><joint type=\"slide\" axis=\"0 1 0\"/>"
                                   "<joint type=\"hinge\" axis=\"0 0 1\"/>";
  return fmt::format(
      "<mujoco model=\"deepleng\"><option timestep=\"{}\" gravity=\"0 0 0\" integrator=\"Euler\"/>"
      "<worldbody>"
      "<geom type=\"box\" pos=\"-1.3 0.3 2\" size=\"1.3 0.02 0.3\"/>"
      "<geom type=\"box\" pos=\"-1.3 -0.3 2\" size=\"1.3 0.02 0.3\"/>"
      "<geom type=\"box\" pos=\"0.02 0 2\" size=\"0.02 0.3 0.3\"/>"
      "<body name=\"auv\" pos=\"0 0 2\">{}"
      "<inertial pos=\"0 0 0\" mass=\"{}\" diaginertia=\"{} {} {}\"/>"
      "<geom type=\"capsule\" fromto=\"{} 0 0 {} 0 0\" size=\"{}\" mass=\"0\"/>"
      "</body></worldbody></mujoco>",
      m.sim.physics_step, joints, m.bullet_mass, m.bullet_inertia.x(), m.bullet_inertia.y(), m.bullet_inertia.z(),
      cx - half, cx + half, r);
}

class MujocoPeer {
 public:
  MujocoPeer(const DockingEnv& env, bool six) : m_(env.model()), env_(env), six_(six) {
    const std::string path = fmt::format("/tmp/docksim_mujoco_peer_{}.xml", six ? "6dof" : "planar");
    std::ofstream(path) << mjcf(m_, six);
    char error[1000] = "";
    model_ = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
    if (!model_) throw std::runtime_error(std::string("MuJoCo: ") + error);
    data_ = mj_makeData(model_);
    T_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m_.vehicle.thrusters.size()));
  }
  ~MujocoPeer() {
    mj_deleteData(data_);
    mj_deleteModel(model_);
  }

  // A start as the environment draws it (body origin, yaw), at rest.
  void reset(Rng& rng) {
    const Spawn sp = draw_spawn(env_.scenario().task.spawn, env_.scenario().station.docking.goal_S, m_.sim.mode, rng);
    mj_resetData(model_, data_);
    if (six_) {
      data_->qpos[0] = sp.p_S.x();
      data_->qpos[1] = sp.p_S.y();
      data_->qpos[2] = 2.0 + sp.p_S.z();
      const Quat q = quat_from_euler(0, 0, sp.yaw_S);
      data_->qpos[3] = q.w(), data_->qpos[4] = q.x(), data_->qpos[5] = q.y(), data_->qpos[6] = q.z();
    } else {
      data_->qpos[0] = sp.p_S.x();
      data_->qpos[1] = sp.p_S.y();
      data_->qpos[2] = sp.yaw_S;
    }
  }

  // One control step: thrust of the held commands, then the substeps.
  void step(const std::vector<double>& commands, const std::vector<std::size_t>& actuated) {
    T_.setZero();
    for (std::size_t i = 0; i < actuated.size(); ++i) {
      const ThrusterDef& t = m_.vehicle.thrusters[actuated[i]];
      const double n = commands[i] * t.max_rpm;
      T_(static_cast<Eigen::Index>(actuated[i])) = std::clamp(t.thrust_coefficient * n * std::fabs(n), -t.max_thrust, t.max_thrust);
    }
    const Vec6 tau = m_.allocation * T_;
    for (int k = 0; k < m_.substeps_per_control; ++k) {
      apply_fossen(tau);
      mj_step(model_, data_);
    }
  }

 private:
  void apply_fossen(const Vec6& tau_thrust) {
    const mjtNum* q = data_->qpos;
    const mjtNum* dq = data_->qvel;
    HydroInputs in;
    Mat3 R;
    if (six_) {
      R = Quat(q[3], q[4], q[5], q[6]).toRotationMatrix();
      in.nu << R.transpose() * Vec3(dq[0], dq[1], dq[2]), dq[3], dq[4], dq[5];  // free joint: omega in the body
      in.down_B = R.row(2).transpose();
    } else {
      R = Eigen::AngleAxisd(q[2], Vec3::UnitZ()).toRotationMatrix();
      const Vec3 v_B = R.transpose() * Vec3(dq[0], dq[1], 0.0);
      in.nu << v_B.x(), v_B.y(), 0.0, 0.0, 0.0, dq[2];
    }
    const Vec6 total = tau_thrust + hydro_wrench(m_.hydro, in);
    const Vec6 nu_dot = six_ ? body_acceleration_6dof(m_.hydro, total) : body_acceleration_planar(m_.hydro, total);
    const Vec3 omega = in.nu.tail<3>();
    const Vec3 a_W = R * (nu_dot.head<3>() + omega.cross(Vec3(in.nu.head<3>())));
    mjtNum* f = data_->qfrc_applied;
    if (six_) {
      const Vec3 I = m_.bullet_inertia;
      const Vec3 Iw = I.cwiseProduct(omega);
      const Vec3 torque = I.cwiseProduct(nu_dot.tail<3>()) + omega.cross(Iw);  // MuJoCo subtracts omega x I omega
      for (int i = 0; i < 3; ++i) f[i] = m_.bullet_mass * a_W(i), f[3 + i] = torque(i);
    } else {
      f[0] = m_.bullet_mass * a_W.x();
      f[1] = m_.bullet_mass * a_W.y();
      f[2] = m_.bullet_inertia.z() * nu_dot(5);
    }
  }

  const Model& m_;
  const DockingEnv& env_;
  bool six_;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  Eigen::VectorXd T_;
};

// The peer's side of the same protocol.
class MujocoRunner {
 public:
  MujocoRunner(const char* name, bool six) : env_(scenario(name)), peer_(env_, six), rng_(1), a_(env_.action_space().size()) {
    peer_.reset(rng_);
  }
  void step() {
    if (k_ % kHold == 0)
      for (auto& x : a_) x = uniform(rng_, -1.0, 1.0);
    peer_.step(a_, env_.actuated());
    if (++k_ == kEpisode) {
      peer_.reset(rng_);
      k_ = 0;
    }
  }

 private:
  DockingEnv env_;  // for the model, the spawns and the actuated thrusters
  MujocoPeer peer_;
  Rng rng_;
  std::vector<double> a_;
  int k_ = 0;
};

void BM_Mujoco(benchmark::State& st, const char* name, bool six) {
  MujocoRunner mj(name, six);
  for (auto _ : st) mj.step();
  st.counters["control_steps"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Both sides in alternating blocks of kBlock control steps, each block timed in this thread's
// CPU time: a machine that changes speed during the run (this VM's steal time did, by up to
// 1.5x within minutes) slows both alike, so the ratio of the totals, "mujoco_over_docksim", is
// the figure to quote; the separate benchmarks above run one after the other and are not.
void BM_Interleaved(benchmark::State& st, const char* name, bool six) {
  constexpr int kBlock = 300;
  DocksimRunner ds(name);
  MujocoRunner mj(name, six);
  double t_ds = 0.0, t_mj = 0.0;
  for (auto _ : st) {
    const double t0 = thread_cpu_s();
    for (int i = 0; i < kBlock; ++i) ds.step();
    const double t1 = thread_cpu_s();
    for (int i = 0; i < kBlock; ++i) mj.step();
    const double t2 = thread_cpu_s();
    t_ds += t1 - t0;
    t_mj += t2 - t1;
    st.SetIterationTime(t2 - t0);
  }
  const double steps = static_cast<double>(st.iterations()) * kBlock;
  st.counters["docksim_us"] = 1e6 * t_ds / steps;
  st.counters["mujoco_us"] = 1e6 * t_mj / steps;
  st.counters["mujoco_over_docksim"] = t_mj / t_ds;
}

}  // namespace

BENCHMARK_CAPTURE(BM_Docksim, paper2d, "paper-2d");
BENCHMARK_CAPTURE(BM_Mujoco, paper2d_planar_peer, "paper-2d", false);
BENCHMARK_CAPTURE(BM_Docksim, pyramid3d, "pyramid-3d");
BENCHMARK_CAPTURE(BM_Mujoco, pyramid3d_6dof_peer, "pyramid-3d", true);
BENCHMARK_CAPTURE(BM_Interleaved, paper2d, "paper-2d", false)->UseManualTime()->Iterations(40);
BENCHMARK_CAPTURE(BM_Interleaved, pyramid3d, "pyramid-3d", true)->UseManualTime()->Iterations(40);

BENCHMARK_MAIN();
