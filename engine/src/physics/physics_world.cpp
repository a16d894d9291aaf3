#include "physics/physics_world.h"

#include <btBulletDynamicsCommon.h>

static_assert(sizeof(btScalar) == 8, "docksim links Bullet's float64 build (pkg-config bullet-float64)");

namespace docksim {

namespace {

btVector3 to_bt(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
Vec3 from_bt(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

struct PhysicsWorld::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  btCapsuleShapeX hull_capsule;
  btCompoundShape hull_shape;
  std::unique_ptr<btRigidBody> body;
  SubstepHandler* handler = nullptr;

  explicit Impl(const Model& m)
      : hull_capsule(0.5 * m.vehicle.hull.diameter,
                     std::max(0.0, m.vehicle.hull.length - m.vehicle.hull.diameter)),
        hull_shape(/*enableDynamicAabbTree=*/false) {
    world.setGravity(btVector3(0, 0, 0));  // weight and buoyancy are in g(eta)
    btTransform hull_in_body;
    hull_in_body.setIdentity();
    hull_in_body.setOrigin(to_bt(m.vehicle.hull.center_B));
    hull_shape.addChildShape(hull_in_body, &hull_capsule);

    btRigidBody::btRigidBodyConstructionInfo info(m.bullet_mass, nullptr, &hull_shape,
                                                  to_bt(m.bullet_inertia));
    info.m_linearDamping = 0.0;
    info.m_angularDamping = 0.0;
    info.m_friction = 0.5;
    info.m_restitution = 0.0;
    body = std::make_unique<btRigidBody>(info);
    body->setActivationState(DISABLE_DEACTIVATION);
    body->setFlags(body->getFlags() & ~BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY &
                   ~BT_ENABLE_GYROSCOPIC_FORCE_EXPLICIT & ~BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_WORLD);
    if (m.sim.mode == Mode::kPlanar) {
      body->setLinearFactor(btVector3(1, 1, 0));
      body->setAngularFactor(btVector3(0, 0, 1));
    }
    world.addRigidBody(body.get());
    world.setInternalTickCallback(&Impl::pre_tick, this, /*isPreTick=*/true);
  }

  ~Impl() { world.removeRigidBody(body.get()); }

  static void pre_tick(btDynamicsWorld* w, btScalar) {
    auto* self = static_cast<Impl*>(w->getWorldUserInfo());
    btRigidBody& b = *self->body;
    b.clearForces();
    const btTransform& X = b.getWorldTransform();
    const btQuaternion q = X.getRotation();
    BodyKinematics k{from_bt(X.getOrigin()), Quat(q.w(), q.x(), q.y(), q.z()),
                     from_bt(b.getLinearVelocity()), from_bt(b.getAngularVelocity())};
    const BodyForces f = self->handler->forces(k);
    b.applyCentralForce(to_bt(f.force_W));
    b.applyTorque(to_bt(f.torque_W));
  }
};

PhysicsWorld::PhysicsWorld(const Model& model) : impl_(std::make_unique<Impl>(model)) {}
PhysicsWorld::~PhysicsWorld() = default;

void PhysicsWorld::load(const BodyState& s) {
  btRigidBody& b = *impl_->body;
  btTransform X;
  X.setOrigin(to_bt(s.p_W));
  X.setRotation(btQuaternion(s.q_WB.x(), s.q_WB.y(), s.q_WB.z(), s.q_WB.w()));
  b.setWorldTransform(X);
  b.setInterpolationWorldTransform(X);
  b.setLinearVelocity(to_bt(s.v_half_W));
  b.setAngularVelocity(to_bt(s.w_half_W));
  b.setInterpolationLinearVelocity(to_bt(s.v_half_W));
  b.setInterpolationAngularVelocity(to_bt(s.w_half_W));
  b.updateInertiaTensor();
  b.clearForces();
}

void PhysicsWorld::store(BodyState& s) const {
  const btRigidBody& b = *impl_->body;
  const btTransform& X = b.getWorldTransform();
  const btQuaternion q = X.getRotation();
  s.p_W = from_bt(X.getOrigin());
  s.q_WB = Quat(q.w(), q.x(), q.y(), q.z());
  s.v_half_W = from_bt(b.getLinearVelocity());
  s.w_half_W = from_bt(b.getAngularVelocity());
}

void PhysicsWorld::substep(double h, SubstepHandler& handler) {
  impl_->handler = &handler;
  // maxSubSteps = 0: exactly one internal step of h (no fixed-step accumulator, no interpolation).
  impl_->world.stepSimulation(h, 0);
  impl_->handler = nullptr;
}

}  // namespace docksim
