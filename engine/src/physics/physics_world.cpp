#include "physics/physics_world.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

#include <btBulletDynamicsCommon.h>

#include "physics/capsule_triangle.h"
#include "physics/free_motion.h"

static_assert(sizeof(btScalar) == 8, "docksim links Bullet's float64 build (pkg-config bullet-float64)");

namespace docksim {

namespace {

btVector3 to_bt(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

Vec3 from_bt(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

// Bullet's default pools hold 4096 contact manifolds and 4096 collision algorithms (about 5 MB,
// zeroed, per world); one hull against a few static bodies needs tens. Beyond a pool Bullet
// allocates from the heap, so this changes memory and set-up time only, never a result.
btDefaultCollisionConstructionInfo small_pools() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = 256;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 256;
  return info;
}

}  // namespace

struct PhysicsWorld::Impl {
  // The hull against mesh triangles: docksim's exact, speculative pair test (capsule_triangle.h),
  // registered in the dispatcher below (declared first: the dispatcher keeps pointers to them).
  HullMeshAlgorithm::CreateFunc hull_mesh, mesh_hull;
  btDefaultCollisionConfiguration config{small_pools()};
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  // The hull capsule as a chain of shorter capsules along body x whose union is exactly the
  // capsule: Bullet tests every station triangle inside a child's bounding box, and a 3 m
  // capsule lying diagonally has a box far larger than itself.
  std::vector<std::unique_ptr<btCapsuleShapeX>> hull_segments;
  btCompoundShape hull_shape;
  std::unique_ptr<btRigidBody> body;
  // Static collision geometry (the station), one triangle-mesh body per Model::static_meshes.
  std::vector<std::unique_ptr<btTriangleMesh>> tri_meshes;
  std::vector<std::unique_ptr<btBvhTriangleMeshShape>> tri_shapes;
  std::vector<std::unique_ptr<std::vector<TrianglePlanes>>> tri_planes;  // per shape, by triangle index
  std::vector<std::unique_ptr<btRigidBody>> statics;
  std::vector<Eigen::AlignedBox3d> static_boxes;  // bounds of their cells, margins included [m]
  SubstepHandler* handler = nullptr;

  explicit Impl(const Model& m)
      : hull_shape(/*enableDynamicAabbTree=*/true) {
    mesh_hull.m_swapped = true;
    dispatcher.registerCollisionCreateFunc(COMPOUND_SHAPE_PROXYTYPE, TRIANGLE_MESH_SHAPE_PROXYTYPE, &hull_mesh);
    dispatcher.registerCollisionCreateFunc(TRIANGLE_MESH_SHAPE_PROXYTYPE, COMPOUND_SHAPE_PROXYTYPE, &mesh_hull);
    world.setGravity(btVector3(0, 0, 0));  // weight and buoyancy are in g(eta)
    world.setForceUpdateAllAabbs(false);   // the station never moves: do not refresh its AABBs every substep
    btContactSolverInfo& solver_info = world.getSolverInfo();
    solver_info.m_numIterations = 100;     // wedged in a funnel, or pressed on a wall by a strong current,
                                           // fewer leave cm-deep overlaps (30: 22 mm at 10 m/s, 100: 14 mm)
    solver_info.m_splitImpulse = 1;
    solver_info.m_splitImpulsePenetrationThreshold = -0.002;
    solver_info.m_erp2 = 0.8;
    const double radius = 0.5 * m.vehicle.hull.diameter;
    const double cylinder = std::max(0.0, m.vehicle.hull.length - m.vehicle.hull.diameter);
    const int n = std::max(1, static_cast<int>(std::ceil(cylinder / (2.0 * m.vehicle.hull.diameter))));
    for (int i = 0; i < n; ++i) {
      hull_segments.push_back(std::make_unique<btCapsuleShapeX>(radius, cylinder / n));
      btTransform X;
      X.setIdentity();
      X.setOrigin(to_bt(m.vehicle.hull.center_B + Vec3(-0.5 * cylinder + (i + 0.5) * cylinder / n, 0, 0)));
      hull_shape.addChildShape(X, hull_segments.back().get());
    }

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
    // Fast vehicles must not tunnel through thin walls: swept-sphere CCD beyond 1/4 radius.
    body->setCcdMotionThreshold(0.25 * m.vehicle.hull.diameter * 0.5);
    body->setCcdSweptSphereRadius(0.4 * m.vehicle.hull.diameter);
    world.addRigidBody(body.get());
    for (std::size_t i = 0; i < m.static_meshes.size(); ++i) add_static_mesh(m.static_meshes[i], static_cast<int>(i));
    world.setInternalTickCallback(&Impl::pre_tick, this, /*isPreTick=*/true);
  }

  ~Impl() {
    for (auto& st : statics) world.removeRigidBody(st.get());
    world.removeRigidBody(body.get());
  }

  // One static body per mesh. The hull's contacts with it are made per capsule of the hull, each
  // with its own manifold of up to 4 points (capsule_triangle.h), so the hull lying in a tube is
  // held along its whole length. For the free-water test the mesh's triangles are also binned
  // into cells of kCell metres, whose bounds follow the mesh more closely than its own.
  static constexpr double kCell = 0.3;  // [m]

  void add_static_mesh(const TriangleMesh& mesh, int index) {
    auto tm = std::make_unique<btTriangleMesh>(/*use32bitIndices=*/true, /*use4componentVertices=*/false);
    std::map<std::array<long, 3>, Eigen::AlignedBox3d> cells;
    for (const auto& t : mesh.triangles) {
      const Vec3& a = mesh.vertices[static_cast<std::size_t>(t.x())];
      const Vec3& b = mesh.vertices[static_cast<std::size_t>(t.y())];
      const Vec3& c = mesh.vertices[static_cast<std::size_t>(t.z())];
      tm->addTriangle(to_bt(a), to_bt(b), to_bt(c), /*removeDuplicateVertices=*/false);
      const Vec3 g = (a + b + c) / 3.0;
      Eigen::AlignedBox3d& cell = cells[{std::lround(std::floor(g.x() / kCell)), std::lround(std::floor(g.y() / kCell)),
                                         std::lround(std::floor(g.z() / kCell))}];
      cell.extend(a).extend(b).extend(c);
    }
    auto shape = std::make_unique<btBvhTriangleMeshShape>(tm.get(), /*useQuantizedAabbCompression=*/true);
    shape->setMargin(kMeshMargin);
    tri_planes.push_back(std::make_unique<std::vector<TrianglePlanes>>(triangle_planes(*tm)));
    shape->setUserPointer(tri_planes.back().get());  // HullMeshAlgorithm's early out
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape.get(), btVector3(0, 0, 0));
    info.m_friction = 0.2;
    info.m_restitution = 0.0;
    auto rb = std::make_unique<btRigidBody>(info);
    rb->setUserIndex(index);  // which Model::static_meshes entry a contact is with
    world.addRigidBody(rb.get());
    for (const auto& [key, box] : cells)
      static_boxes.emplace_back(box.min() - Vec3::Constant(kMeshMargin), box.max() + Vec3::Constant(kMeshMargin));
    tri_meshes.push_back(std::move(tm));
    tri_shapes.push_back(std::move(shape));
    statics.push_back(std::move(rb));
  }
  static constexpr double kMeshMargin = 0.002;  // [m] Bullet's collision margin of the meshes

  static void pre_tick(btDynamicsWorld* w, btScalar) {
    auto* self = static_cast<Impl*>(w->getWorldUserInfo());
    btRigidBody& b = *self->body;
    b.clearForces();
    apply_forces(b, self->handler->forces(bullet_kinematics(b)));  // as free_substep() does
  }
};

PhysicsWorld::PhysicsWorld(const Model& model) : impl_(std::make_unique<Impl>(model)) {}
PhysicsWorld::~PhysicsWorld() = default;

void PhysicsWorld::set_body_mass(double mass, const Vec3& inertia) {
  impl_->body->setMassProps(mass, to_bt(inertia));  // (keeps the planar linear factor: m_invMass = factor / mass)
  impl_->body->updateInertiaTensor();
}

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

ContactSummary PhysicsWorld::contacts() const {
  ContactSummary c;
  btDispatcher& d = impl_->dispatcher;
  const btCollisionObject* vehicle = impl_->body.get();
  double best = -1.0;
  for (int i = 0; i < d.getNumManifolds(); ++i) {
    const btPersistentManifold* mf = d.getManifoldByIndexInternal(i);
    const bool a_is_vehicle = mf->getBody0() == vehicle;
    if (!a_is_vehicle && mf->getBody1() != vehicle) continue;
    for (int j = 0; j < mf->getNumContacts(); ++j) {
      const btManifoldPoint& pt = mf->getContactPoint(j);
      // A point counts if it pushed this substep or overlaps (cached points within the margin
      // that did neither are not contacts).
      if (pt.getAppliedImpulse() <= 0.0 && pt.getDistance() > 0.0) continue;
      c.touching = true;
      c.impulse += pt.getAppliedImpulse();
      c.penetration = std::max(c.penetration, -static_cast<double>(pt.getDistance()));
      if (pt.getAppliedImpulse() > best) {
        best = pt.getAppliedImpulse();
        // m_normalWorldOnB points from B towards A.
        const btVector3 n = a_is_vehicle ? pt.m_normalWorldOnB : -pt.m_normalWorldOnB;
        c.normal_W = from_bt(n);
        c.point_W = from_bt(a_is_vehicle ? pt.getPositionWorldOnB() : pt.getPositionWorldOnA());
        c.static_index = (a_is_vehicle ? mf->getBody1() : mf->getBody0())->getUserIndex();
      }
    }
  }
  return c;
}

void PhysicsWorld::clear_contacts() {
  btOverlappingPairCache* cache = impl_->world.getBroadphase()->getOverlappingPairCache();
  cache->cleanProxyFromPairs(impl_->body->getBroadphaseHandle(), &impl_->dispatcher);
}

void PhysicsWorld::free_substep(double h, SubstepHandler& handler) { docksim::free_substep(*impl_->body, h, handler); }

bool PhysicsWorld::clear_of_statics(const Eigen::AlignedBox3d& box) const {
  for (const auto& b : impl_->static_boxes)
    if (b.intersects(box)) return false;
  return true;
}

bool PhysicsWorld::has_statics() const { return !impl_->static_boxes.empty(); }

void PhysicsWorld::substep(double h, SubstepHandler& handler) {
  impl_->handler = &handler;
  // maxSubSteps = 0: exactly one internal step of h (no fixed-step accumulator, no interpolation).
  impl_->world.stepSimulation(h, 0);
  impl_->handler = nullptr;
}

}  // namespace docksim
