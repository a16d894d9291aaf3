// docksim — one substep of the vehicle in free water without Bullet's world (private to physics/).
//
// Far from every collision object Bullet's step is, for docksim's one dynamic body: the pre-tick
// forces; damping (zero: a factor of exactly 1); the constraint solver's velocity update with no
// constraint, v' = v + F m^-1 h and w' = w + (T I_W^-1) h (its external impulses); the
// exponential-map transform update (btTransformUtil::integrateTransform) and the world inertia
// update; no CCD (the hull is a compound, which Bullet does not sweep). free_substep() does these
// same operations, in the same order and with the same types (Bullet's LinearMath), on the body,
// without the broadphase, narrowphase, islands and solver around them; this file is compiled
// without floating-point contraction (-ffp-contract=off), as Bullet's library is, so the result
// is bit-identical to Bullet's step (tests/test_free_motion.cpp).
#pragma once

#include <btBulletDynamicsCommon.h>

#include "physics/physics_world.h"

namespace docksim {

// One substep of h seconds for body b; calls handler.forces() exactly as the pre-tick callback.
void free_substep(btRigidBody& b, double h, SubstepHandler& handler);

// The pre-tick's part: Bullet's stored kinematics for the handler, and the forces applied.
BodyKinematics bullet_kinematics(const btRigidBody& b);
void apply_forces(btRigidBody& b, const BodyForces& f);

}  // namespace docksim
