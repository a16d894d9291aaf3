#include "docksim/simulator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "docksim/kinematics.h"
#include "docksim/thrusters.h"
#include "physics/physics_world.h"
#include "sim/body_acceleration.h"

namespace docksim {

namespace {

// The stages of one substep, run from Bullet's pre-tick callback (simulator.h).
class SubstepStages final : public SubstepHandler {
 public:
  SubstepStages(const Model& m, const BodyDynamics& d, State& s) : m_(m), d_(d), s_(s) {}

  BodyForces forces(const BodyKinematics& k) override {
    const double h = m_.sim.physics_step;
    // Velocity at the substep start from Bullet's mid-substep velocity (leapfrog).
    const Vec3 v_W = k.v_W + 0.5 * h * s_.body.a_W;
    const Vec3 w_W = k.w_W + 0.5 * h * s_.body.alpha_W;
    // Thrusters at t+: zero-order rotors jump to the new command. If the wrench jumps, the
    // kick straddling t gets half of the old and half of the new wrench.
    const Vec6 tau_before = s_.tau_thrust_B;
    const Vec6 tau_after = thruster_stage(m_.vehicle.thrusters, m_.allocation, s_.commands, s_.rpm, s_.thrust, 0.0);
    const Vec6 tau_thrust = 0.5 * (tau_before + tau_after);
    // Current at t, hydrodynamics, acceleration.
    const WorldAcceleration acc = world_acceleration(d_.hydro, m_.sim.mode, k.q_WB, v_W, w_W, s_.current_W, tau_thrust);
    s_.body.a_W = acc.a_W;
    s_.body.alpha_W = acc.alpha_W;
    // The force and torque that make Bullet's update produce exactly these accelerations.
    const Mat3 R = k.q_WB.toRotationMatrix();
    BodyForces f;
    f.force_W = d_.bullet_mass * acc.a_W;
    f.torque_W = R * (d_.bullet_inertia.asDiagonal() * (R.transpose() * acc.alpha_W));
    return f;
  }

 private:
  const Model& m_;
  const BodyDynamics& d_;
  State& s_;
};

// The point of the hull's axis (the segment between its end caps' centres) nearest p_W.
Vec3 hull_axis_point(const Model& m, const BodyState& b, const Vec3& p_W) {
  const HullDef& hull = m.vehicle.hull;
  const double half = std::max(0.0, 0.5 * (hull.length - hull.diameter));
  const Vec3 c_W = b.p_W + b.q_WB * hull.center_B, e_W = b.q_WB * Vec3::UnitX();
  return c_W + std::clamp((p_W - c_W).dot(e_W), -half, half) * e_W;
}

// One substep's contacts. The contact impulse is what the station did to the hull's momentum:
// Bullet's update is v' = v + h a + J / m_b, so J = m_b (v' - v - h a) (normal and friction,
// net over all contact points; opposing points squeezing a wedged hull cancel out).
void record_contacts(const Model& m, double bullet_mass, State& s, const ContactSummary& c, double t, double h,
                     const Vec3& v_before) {
  Vec3 dv = s.body.v_half_W - v_before - h * s.body.a_W;
  if (m.sim.mode == Mode::kPlanar) dv.z() = 0.0;  // Bullet's linear factor locks z
  const double J = c.touching ? bullet_mass * dv.norm() : 0.0;
  if (c.touching && !s.touching)
    s.contact_events.push_back({t, c.point_W, c.normal_W, J, v_before.norm(), c.static_index,
                                hull_axis_point(m, s.body, c.point_W)});
  s.touching = c.touching;
  s.contact_impulse += c.impulse;
  s.max_contact_impulse = std::max(s.max_contact_impulse, J);
  if (c.touching) s.contact_time += h;
}

bool body_is_sane(const BodyState& b) {
  const double kMaxSpeed = 1e3, kMaxRate = 1e3;  // far beyond any vehicle: the state diverged
  return b.p_W.allFinite() && b.q_WB.coeffs().allFinite() && b.v_half_W.allFinite() && b.w_half_W.allFinite() &&
         b.v_half_W.norm() < kMaxSpeed && b.w_half_W.norm() < kMaxRate;
}

}  // namespace

Simulator::Simulator(std::shared_ptr<const Model> model)
    : model_(std::move(model)), world_(std::make_unique<PhysicsWorld>(*model_)) {
  dyn_ = nominal_dynamics();
  max_accel_ = max_accel(dyn_.hydro);
  const HullDef& hull = model_->vehicle.hull;
  lever_ = hull.center_B.norm() + 0.5 * hull.length;
}

// A bound on the acceleration for the reach of a control step (reach_box): all thrust on the
// lightest axis, and up to 2 m/s of current to catch up with within a step. Only a hint: the
// swept bounds after the step decide.
double Simulator::max_accel(const HydroModel& hydro) const {
  const Mat6 M = hydro.M_RB + hydro.M_A;
  double thrust = 0;
  for (const auto& t : model_->vehicle.thrusters) thrust += t.max_thrust;
  return thrust / std::min({M(0, 0), M(1, 1), M(2, 2)}) + 2.0 / model_->sim.control_step;
}

BodyDynamics Simulator::nominal_dynamics() const {
  return {model_->hydro, model_->bullet_mass, model_->bullet_inertia};
}

void Simulator::use_coefficients(const CoefficientScale& scale) {
  if (scale == scale_) return;
  dyn_ = scale.nominal() ? nominal_dynamics() : body_dynamics(model_->vehicle, model_->sim, scale);
  scale_ = scale;
  world_->set_body_mass(dyn_.bullet_mass, dyn_.bullet_inertia);
  max_accel_ = max_accel(dyn_.hydro);
}

Simulator::~Simulator() = default;

State Simulator::reset(const Vec6& eta0, const Vec6& nu0, std::uint64_t seed, const CoefficientScale& coefficients) {
  use_coefficients(coefficients);  // (checks them first: a bad scale leaves the simulator as it was)
  world_->clear_contacts();  // a new episode keeps no contact cache of the last one
  const Model& m = *model_;
  const bool planar = m.sim.mode == Mode::kPlanar;
  State s;
  const std::size_t n = m.vehicle.thrusters.size();
  s.commands.assign(n, 0.0);
  s.rpm.assign(n, 0.0);
  s.thrust.assign(n, 0.0);
  s.contact_events.reserve(static_cast<std::size_t>(m.substeps_per_control));
  s.coefficients = scale_;
  s.current = current_initial(m.current, seed);
  s.current_W = current_velocity_W(m.current, s.current);
  s.body.p_W = eta0.head<3>();
  s.body.q_WB = planar ? quat_from_euler(0.0, 0.0, eta0(5)) : quat_from_euler(eta0(3), eta0(4), eta0(5));
  Vec6 nu_start = nu0;
  if (planar) nu_start(2) = nu_start(3) = nu_start(4) = 0.0;
  const Mat3 R = s.body.q_WB.toRotationMatrix();
  const Vec3 v_W = R * nu_start.head<3>(), w_W = R * nu_start.tail<3>();
  const WorldAcceleration acc = world_acceleration(dyn_.hydro, m.sim.mode, s.body.q_WB, v_W, w_W, s.current_W, Vec6::Zero());
  s.body.a_W = acc.a_W;
  s.body.alpha_W = acc.alpha_W;
  s.body.v_half_W = v_W - 0.5 * m.sim.physics_step * acc.a_W;
  s.body.w_half_W = w_W - 0.5 * m.sim.physics_step * acc.alpha_W;
  return s;
}

void Simulator::step(State& s, std::span<const double> commands) {
  const Model& m = *model_;
  if (commands.size() != m.vehicle.thrusters.size())
    throw std::invalid_argument(fmt::format("expected {} thruster commands (got {})", m.vehicle.thrusters.size(),
                                            commands.size()));
  for (std::size_t i = 0; i < commands.size(); ++i) {
    if (!std::isfinite(commands[i]))
      throw std::invalid_argument(fmt::format("thruster command {} ('{}') is not finite (got {})", i,
                                              m.vehicle.thrusters[i].name, commands[i]));
    s.commands[i] = std::clamp(commands[i], -1.0, 1.0);
  }
  if (s.status != SimStatus::kOk) return;
  // The state at the start of the step: a step that diverges leaves it (finite, with its thrust
  // and energy totals), marked diverged, and the free path's fallback redoes the step from it.
  saved_ = s;

  world_->load(s.body);
  // Free water: the step without Bullet's world (free_motion.h, bit-identical to it) when the
  // hull cannot reach a static body; its result stands only if the hull's bounds over every
  // substep stayed clear of them, else the step is redone with Bullet from the saved state.
  const bool statics = world_->has_statics();
  bool free = m.sim.free_motion && (!statics || world_->clear_of_statics(reach_box(s.body)));
  if (free) {
    Eigen::AlignedBox3d swept = statics ? hull_box(s.body) : Eigen::AlignedBox3d();
    const bool ok = run_substeps(s, Path::kFree, statics ? &swept : nullptr);
    swept.extend(swept.min() - Vec3::Constant(kClearance)).extend(swept.max() + Vec3::Constant(kClearance));
    if (statics && (!ok || !world_->clear_of_statics(swept))) {
      s = saved_;
      world_->load(s.body);
      free = false;
    } else if (!ok) {
      mark_diverged(s);
      return;
    }
  }
  s.free_step = free;
  if (!free && !run_substeps(s, m.sim.free_motion ? Path::kMixed : Path::kBullet, nullptr)) {
    mark_diverged(s);
    return;
  }
  s.step += 1;
  s.t = static_cast<double>(s.step) * m.sim.control_step;
}

void Simulator::mark_diverged(State& s) const {
  std::string why = std::move(s.warning);
  s = saved_;
  s.status = SimStatus::kDiverged;
  s.warning = std::move(why);
}

bool Simulator::run_substeps(State& s, Path path, Eigen::AlignedBox3d* swept) {
  const Model& m = *model_;
  const BodyState before = s.body;
  const double h = m.sim.physics_step;
  s.contact_events.clear();
  s.contact_impulse = 0.0;
  s.max_contact_impulse = 0.0;
  s.contact_time = 0.0;
  s.free_substeps = 0;
  SubstepStages stages(m, dyn_, s);
  for (int k = 0; k < m.substeps_per_control; ++k) {
    const Vec3 v_before = s.body.v_half_W;
    const bool free = path == Path::kFree || (path == Path::kMixed && substep_clear(s.body));
    s.free_substeps += free;
    if (free) world_->free_substep(h, stages);  // thrusters -> current -> hydrodynamics -> integration
    else world_->substep(h, stages);            // the same through Bullet's world, with contacts
    world_->store(s.body);
    if (free) {
      s.touching = false;
      if (swept) swept->extend(hull_box(s.body));
    } else if (!m.static_meshes.empty()) {
      record_contacts(m, dyn_.bullet_mass, s, world_->contacts(), s.t + (k + 1) * h, h, v_before);
    }
    // Thrust held over this substep (the rotors' state after the command's jump at its start):
    // its impulse, and its work through the water, [F; M]_B . [nu_r]_B h =
    // sum_i T_i d_i . (v_r + w x r_i) h with the leapfrog mid-substep velocities.
    for (double T : s.thrust) s.thrust_impulse += std::fabs(T) * h;
    {
      const Vec6 tau_held_B =
          m.allocation * Eigen::Map<const Eigen::VectorXd>(s.thrust.data(), static_cast<Eigen::Index>(s.thrust.size()));
      const Eigen::Matrix3d R_BW = s.body.q_WB.conjugate().toRotationMatrix();
      const Vec3 v_r_B = R_BW * (s.body.v_half_W - s.current_W), w_B = R_BW * s.body.w_half_W;
      s.thrust_energy += (tau_held_B.head<3>().dot(v_r_B) + tau_held_B.tail<3>().dot(w_B)) * h;
    }
    s.tau_thrust_B = thruster_stage(m.vehicle.thrusters, m.allocation, s.commands, s.rpm, s.thrust, h);
    current_advance(m.current, s.current, h);
    s.current_W = current_velocity_W(m.current, s.current);
    if (!body_is_sane(s.body)) {
      s.body = before;  // the whole state goes back to the step's start (mark_diverged)
      s.status = SimStatus::kDiverged;
      s.warning = fmt::format("physics diverged at t = {:.3f} s (non-finite or runaway velocity)", s.t + (k + 1) * h);
      return false;
    }
  }
  return true;
}

Eigen::AlignedBox3d Simulator::hull_box(const BodyState& b) const {
  const HullDef& hull = model_->vehicle.hull;
  const double r = 0.5 * hull.diameter, half = std::max(0.0, 0.5 * hull.length - r);
  const Vec3 c = b.p_W + b.q_WB * hull.center_B, e = b.q_WB * Vec3(half, 0.0, 0.0);
  Eigen::AlignedBox3d box(c - e, c - e);
  box.extend(c + e);
  return {box.min() - Vec3::Constant(r), box.max() + Vec3::Constant(r)};
}

// Bullet finds a substep's contacts at its start pose, within its breaking threshold (2 cm,
// under kClearance) plus the distance the capsules' ends can travel in the substep
// (capsule_triangle.h: the speculative contacts); beyond that the substep adds no contact point
// and every cached one is dropped (its points are body-fixed on the hull: a hull this far from
// the mesh has them farther apart than the threshold allows), so it is the free substep.
bool Simulator::substep_clear(const BodyState& b) const {
  const double travel = model_->sim.physics_step * (b.v_half_W.norm() + b.w_half_W.norm() * lever_);
  const Eigen::AlignedBox3d box = hull_box(b);
  const Vec3 grow = Vec3::Constant(kClearance + travel);
  return world_->clear_of_statics({box.min() - grow, box.max() + grow});
}

Eigen::AlignedBox3d Simulator::reach_box(const BodyState& b) const {
  const Model& m = *model_;
  const double T = m.sim.control_step;
  const double reach = 0.5 * m.vehicle.hull.length + m.vehicle.hull.center_B.norm() + kClearance +
                       (b.v_half_W.norm() + max_accel_ * T) * T;
  const Vec3 c = b.p_W;
  return {c - Vec3::Constant(reach), c + Vec3::Constant(reach)};
}

}  // namespace docksim
