// Compiled with -ffp-contract=off (engine/CMakeLists.txt): see free_motion.h.
#include "physics/free_motion.h"

namespace docksim {

namespace {

btVector3 to_bt(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
Vec3 from_bt(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

BodyKinematics bullet_kinematics(const btRigidBody& b) {
  const btTransform& X = b.getWorldTransform();
  const btQuaternion q = X.getRotation();
  return {from_bt(X.getOrigin()), Quat(q.w(), q.x(), q.y(), q.z()), from_bt(b.getLinearVelocity()),
          from_bt(b.getAngularVelocity())};
}

void apply_forces(btRigidBody& b, const BodyForces& f) {
  b.applyCentralForce(to_bt(f.force_W));
  b.applyTorque(to_bt(f.torque_W));
}

void free_substep(btRigidBody& b, double h, SubstepHandler& handler) {
  // btDiscreteDynamicsWorld::stepSimulation -> applyGravity (zero), then the internal step:
  // the pre-tick callback (physics_world.cpp) clears the forces and applies docksim's.
  b.clearForces();
  apply_forces(b, handler.forces(bullet_kinematics(b)));
  // predictUnconstraintMotion: damping.
  b.applyDamping(h);
  // btSequentialImpulseConstraintSolver: initSolverBody's external impulses and
  // writeBackBodies (no constraint: the velocity deltas are zero).
  const btVector3 force_impulse = b.getTotalForce() * b.getInvMass() * h;
  const btVector3 torque_impulse = b.getTotalTorque() * b.getInvInertiaTensorWorld() * h;
  btVector3 v = b.getLinearVelocity(), w = b.getAngularVelocity();
  v += btVector3(0, 0, 0);
  w += btVector3(0, 0, 0);
  b.setLinearVelocity(v + force_impulse);
  b.setAngularVelocity(w + torque_impulse);
  // integrateTransforms: the predicted transform becomes the body's.
  btTransform predicted;
  b.predictIntegratedTransform(h, predicted);
  b.proceedToTransform(predicted);
  // stepSimulation's end.
  b.clearForces();
}

}  // namespace docksim
