// docksim — Simulator: advances a State by one control step of the Model.
//
// Each control step holds the commands and runs N = control_step / physics_step Bullet
// substeps. Bullet's pre-tick callback runs the stages of one substep:
//   thrusters -> current -> hydrodynamic wrench -> force on the Bullet body
// and Bullet then integrates (semi-implicit Euler) and resolves contacts.
//
// Added mass on Bullet. Fossen's acceleration nu_dot = (M_RB + M_A)^-1 (tau_thrust + tau_hydro)
// is computed here and Bullet is given exactly the force that produces it:
//   F_W = m_b R (nu_dot_1 + omega x v),   T_W = R I_b nu_dot_2
// (the omega x v term turns the body-frame derivative into Bullet's world-frame one). m_b, I_b
// (Model::bullet_mass/inertia) are what Bullet believes the body weighs: they only matter in
// contacts, where the body feels m + X_udot and its rotational added inertia, not the full M_A.
//
// Leapfrog. Bullet's update v' = v + h a, x' = x + h v' is first order if v is read as the
// velocity at the substep start. docksim reads Bullet's velocity as the mid-substep velocity
// v_{k+1/2}; the pre-tick callback reconstructs v_k = v_{k-1/2} + (h/2) a_{k-1}, evaluates the
// acceleration a_k there, and Bullet's same update becomes the second-order leapfrog scheme
// x_{k+1} = x_k + h v_{k+1/2}. nu(Model, State) reports v_k at the step boundary.
//
// Free water. When the hull cannot touch any static body during a control step (its bounds
// after every substep at least 5 cm from the bounds of every station cell, obstacle and the
// seabed), the substeps skip Bullet's collision machinery (free_motion.h): the same operations
// on the same body, bit for bit the same result, several times faster. A step that comes near
// is redone from the state before it substep by substep: each substep whose start is clear of
// every cell by 5 cm plus the distance the hull can travel in it (the reach of Bullet's
// speculative contacts) still runs free, the others run through Bullet's world, so an approach
// pays for Bullet only while the hull is within centimetres of the station. Bullet finds a
// substep's contacts at its start pose; a substep that starts that clear gets none, so each
// free substep is Bullet's own. SimDef::free_motion = false turns it off.
#pragma once

#include <memory>
#include <span>

#include <Eigen/Geometry>

#include "docksim/model.h"
#include "docksim/state.h"

namespace docksim {

class PhysicsWorld;  // engine/src/physics: the only place that knows Bullet

class Simulator {
 public:
  explicit Simulator(std::shared_ptr<const Model> model);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  // A new episode: the state at pose eta0 with body velocity nu0, rotors at rest, the current at
  // its initial value and its RNG seeded with seed (in planar mode roll, pitch, w, p, q are
  // zeroed); the physics world forgets its contacts of the last episode (Bullet's cached contact
  // points), so an episode does not depend on what ran before it. coefficients scales the
  // vehicle's added mass and damping for this episode (and until the next reset; the Model keeps
  // the vehicle file's; s.coefficients records them); std::invalid_argument unless finite and > 0.
  State reset(const Vec6& eta0, const Vec6& nu0, std::uint64_t seed, const CoefficientScale& coefficients = {});

  // Advances s by one control step with the normalised commands (one per thruster, clipped
  // to [-1, 1]; non-finite commands throw std::invalid_argument). A step whose state turns
  // non-finite or runs away leaves s as it was at the step's start (pose, rotors, current,
  // thrust and energy totals, step count and time: the last finite state) with
  // s.status = kDiverged and s.warning (when and why); later steps leave it frozen.
  void step(State& s, std::span<const double> commands);

  const Model& model() const { return *model_; }
  // The dynamics the current episode integrates (the Model's unless its coefficients are scaled).
  const BodyDynamics& dynamics() const { return dyn_; }

 private:
  static constexpr double kClearance = 0.05;  // [m] free water: the hull this far from every static body
  // How the substeps of a control step run: all free (the caller checks the swept bounds), all
  // through Bullet's world, or each on its own (free when its start is clear, substep_clear).
  enum class Path { kFree, kBullet, kMixed };
  // The substeps of one control step; false if the state diverged. swept (kFree) grows to the
  // hull's bounds after every substep.
  bool run_substeps(State& s, Path path, Eigen::AlignedBox3d* swept);
  bool substep_clear(const BodyState& b) const;  // no contact can arise in a substep from b
  void mark_diverged(State& s) const;  // s back to saved_, status kDiverged, s's warning kept
  Eigen::AlignedBox3d hull_box(const BodyState& b) const;   // the hull capsule's bounds [m]
  Eigen::AlignedBox3d reach_box(const BodyState& b) const;  // where it might get this step

  void use_coefficients(const CoefficientScale& scale);  // dyn_, Bullet's body mass, max_accel_
  double max_accel(const HydroModel& hydro) const;
  BodyDynamics nominal_dynamics() const;  // the Model's (compile_model's body_dynamics)

  std::shared_ptr<const Model> model_;
  std::unique_ptr<PhysicsWorld> world_;
  BodyDynamics dyn_;          // the Model's, or the episode's scaled coefficients'
  CoefficientScale scale_;    // what dyn_ was made with
  double max_accel_ = 0.0;  // [m/s^2] reach_box's bound
  double lever_ = 0.0;      // [m] bound on any hull point's distance from the body origin
  State saved_;             // the state at the step's start: to redo a free step with Bullet, and what a diverged step leaves
};

}  // namespace docksim
