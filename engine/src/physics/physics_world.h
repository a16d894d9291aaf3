// docksim — the Bullet world (private; the only module that includes Bullet).
// It holds one dynamic body, the vehicle, whose frame is the vehicle's body origin with the
// SNAME axes, in a NED world with zero gravity. Each substep Bullet's pre-tick callback asks a
// SubstepHandler for the force and torque to apply (forces are cleared first), then Bullet
// integrates (semi-implicit Euler) and resolves contacts.
#pragma once

#include <memory>

#include <Eigen/Geometry>

#include "docksim/model.h"
#include "docksim/state.h"

namespace docksim {

// What the handler sees of the body at the start of a substep (Bullet's stored values).
struct BodyKinematics {
  Vec3 p_W;
  Quat q_WB;
  Vec3 v_W;   // Bullet's linear velocity (docksim: the mid-substep velocity)
  Vec3 w_W;   // Bullet's angular velocity
};

struct BodyForces {
  Vec3 force_W = Vec3::Zero();
  Vec3 torque_W = Vec3::Zero();
};

// Contact between the vehicle and static geometry after a substep.
struct ContactSummary {
  bool touching = false;
  Vec3 point_W = Vec3::Zero();    // point of the largest impulse, on the static body
  Vec3 normal_W = Vec3::Zero();   // from the static body towards the vehicle
  int static_index = -1;          // Model::static_meshes index of the body of that point
  double impulse = 0.0;           // sum of normal impulses of all contact points [N s]
  double penetration = 0.0;       // deepest penetration [m] (>= 0)
};

class SubstepHandler {
 public:
  virtual ~SubstepHandler() = default;
  virtual BodyForces forces(const BodyKinematics& body) = 0;
};

class PhysicsWorld {
 public:
  explicit PhysicsWorld(const Model& model);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // The body's mass and rotational inertia about its origin (body axes), as Bullet believes them
  // (Model::bullet_mass/inertia; an episode with scaled coefficients has its own).
  void set_body_mass(double mass, const Vec3& inertia);
  // Writes pose and (mid-substep) velocities into the Bullet body.
  void load(const BodyState& body);
  // Reads pose and velocities back (accelerations are not touched).
  void store(BodyState& body) const;
  // One Bullet step of h seconds; calls handler.forces() from the pre-tick callback.
  void substep(double h, SubstepHandler& handler);
  // The same step without collision detection and contact solving (free_motion.h): bit-identical
  // to substep() while the vehicle touches nothing; the caller makes sure it does not.
  void free_substep(double h, SubstepHandler& handler);
  // True if the box is clear of every static body's bounds (margins included).
  bool clear_of_statics(const Eigen::AlignedBox3d& box) const;
  bool has_statics() const;
  // Contacts of the vehicle found in the last substep.
  ContactSummary contacts() const;
  // Forgets cached contact points (after a reset: warm starting must not carry over).
  void clear_contacts();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace docksim
