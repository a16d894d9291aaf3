#include "physics/capsule_triangle.h"

#include <algorithm>
#include <cmath>

#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionShapes/btTriangleShape.h>

namespace docksim {

namespace {

// Ericson 5.1.5: the point of triangle abc closest to p.
btVector3 closest_on_triangle(const btVector3& p, const btVector3& a, const btVector3& b, const btVector3& c) {
  const btVector3 ab = b - a, ac = c - a, ap = p - a;
  const btScalar d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const btVector3 bp = p - b;
  const btScalar d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const btScalar vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const btVector3 cp = p - c;
  const btScalar d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const btScalar vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const btScalar va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const btScalar denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// Ericson 5.1.9: closest points s on [p1, q1] and t on [p2, q2].
void closest_segments(const btVector3& p1, const btVector3& q1, const btVector3& p2, const btVector3& q2, btVector3& s,
                      btVector3& t) {
  const btVector3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const btScalar a = d1.length2(), e = d2.length2(), f = d2.dot(r);
  btScalar u, v;
  if (a <= SIMD_EPSILON && e <= SIMD_EPSILON) {
    u = v = 0;
  } else if (a <= SIMD_EPSILON) {
    u = 0;
    v = btClamped(f / e, btScalar(0), btScalar(1));
  } else {
    const btScalar c = d1.dot(r);
    if (e <= SIMD_EPSILON) {
      v = 0;
      u = btClamped(-c / a, btScalar(0), btScalar(1));
    } else {
      const btScalar b = d1.dot(d2), denom = a * e - b * b;
      u = denom != 0 ? btClamped((b * f - c * e) / denom, btScalar(0), btScalar(1)) : 0;
      v = (b * u + f) / e;
      if (v < 0) {
        v = 0;
        u = btClamped(-c / a, btScalar(0), btScalar(1));
      } else if (v > 1) {
        v = 1;
        u = btClamped((b - c) / a, btScalar(0), btScalar(1));
      }
    }
  }
  s = p1 + d1 * u;
  t = p2 + d2 * v;
}

// Closest points of segment [p0, p1] and triangle abc; returns the squared distance (0 when the
// segment crosses the triangle, with s = t the crossing point).
btScalar segment_triangle(const btVector3& p0, const btVector3& p1, const btVector3& a, const btVector3& b,
                          const btVector3& c, btVector3& s, btVector3& t) {
  const btVector3 n = (b - a).cross(c - a);
  const btScalar d0 = n.dot(p0 - a), d1 = n.dot(p1 - a);
  if ((d0 <= 0 && d1 >= 0) || (d0 >= 0 && d1 <= 0)) {
    if (d0 != d1) {
      const btVector3 x = p0 + (p1 - p0) * (d0 / (d0 - d1));
      if ((closest_on_triangle(x, a, b, c) - x).length2() <= SIMD_EPSILON * SIMD_EPSILON) {
        s = t = x;
        return 0;
      }
    }
  }
  btScalar best = BT_LARGE_FLOAT;
  auto consider = [&](const btVector3& ps, const btVector3& pt) {
    const btScalar d = (ps - pt).length2();
    if (d < best) {
      best = d;
      s = ps;
      t = pt;
    }
  };
  consider(p0, closest_on_triangle(p0, a, b, c));
  consider(p1, closest_on_triangle(p1, a, b, c));
  const btVector3* v[3] = {&a, &b, &c};
  for (int i = 0; i < 3; ++i) {
    btVector3 ps, pt;
    closest_segments(p0, p1, *v[i], *v[(i + 1) % 3], ps, pt);
    consider(ps, pt);
  }
  return best;
}

}  // namespace

namespace {

// Contacts of one capsule (axis p0-p1, reach = radius + triangle margin) with the triangles the
// mesh reports, into the result's current manifold.
class CapsuleContacts : public btTriangleCallback {
 public:
  CapsuleContacts(const btVector3& p0, const btVector3& p1, btScalar radius, btScalar margin, btScalar threshold,
                  const btTransform& X_mesh, bool swapped, btManifoldResult* result)
      : p0_(p0), p1_(p1), margin_(margin), reach_(radius + margin), threshold_(threshold), X_(X_mesh),
        swapped_(swapped), result_(result) {}

  void processTriangle(btVector3* tri, int, int) override {
    const btVector3 a = X_ * tri[0], b = X_ * tri[1], c = X_ * tri[2];
    const btScalar far = reach_ + threshold_;
    // Early out: both ends of the axis far on the same side of the triangle's plane.
    btVector3 n = (b - a).cross(c - a);
    const btScalar n2 = n.length2();
    if (n2 <= SIMD_EPSILON * SIMD_EPSILON) return;
    n /= btSqrt(n2);
    const btScalar e0 = n.dot(p0_ - a), e1 = n.dot(p1_ - a);
    if ((e0 > far && e1 > far) || (e0 < -far && e1 < -far)) return;
    btVector3 s, t;
    const btScalar d2 = segment_triangle(p0_, p1_, a, b, c, s, t);
    if (d2 > far * far) return;
    if (d2 > SIMD_EPSILON * SIMD_EPSILON) {
      const btScalar d = btSqrt(d2);
      report((s - t) / d, t, d - reach_);
    } else {  // the axis passes through the triangle: push towards the side of the farther end
      const btScalar tip = std::fabs(e0) < std::fabs(e1) ? e0 : e1;
      report(tip > 0 ? -n : n, s, -(std::fabs(tip) + reach_));
    }
    for (const btVector3* p : {&p0_, &p1_}) {  // the axis's ends: a line of support along a wall
      const btVector3 q = closest_on_triangle(*p, a, b, c);
      const btScalar e2 = (*p - q).length2();
      if (e2 <= SIMD_EPSILON * SIMD_EPSILON || e2 > far * far || (q - t).length2() < btScalar(1e-6)) continue;
      const btScalar e = btSqrt(e2);
      report((*p - q) / e, q, e - reach_);
    }
  }

 private:
  // Normal from the triangle (the mesh) to the capsule and the point on the mesh's surface.
  void report(const btVector3& normal, const btVector3& on_triangle, btScalar depth) {
    const btVector3 on_surface = on_triangle + normal * margin_;
    if (swapped_) result_->addContactPoint(-normal, on_surface + normal * depth, depth);
    else result_->addContactPoint(normal, on_surface, depth);
  }

  btVector3 p0_, p1_;
  btScalar margin_, reach_, threshold_;
  const btTransform& X_;
  bool swapped_;
  btManifoldResult* result_;
};

}  // namespace

HullMeshAlgorithm::HullMeshAlgorithm(const btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* body0,
                                     const btCollisionObjectWrapper* body1, bool swapped)
    : btActivatingCollisionAlgorithm(ci, body0, body1), swapped_(swapped) {}

HullMeshAlgorithm::~HullMeshAlgorithm() {
  for (btPersistentManifold* m : manifolds_)
    if (m) m_dispatcher->releaseManifold(m);
}

void HullMeshAlgorithm::processCollision(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                                         const btDispatcherInfo& info, btManifoldResult* result) {
  const btCollisionObjectWrapper* hull_wrap = swapped_ ? body1 : body0;
  const btCollisionObjectWrapper* mesh_wrap = swapped_ ? body0 : body1;
  const auto* hull = static_cast<const btCompoundShape*>(hull_wrap->getCollisionShape());
  const auto* mesh = static_cast<const btConcaveShape*>(mesh_wrap->getCollisionShape());
  const btCollisionObject* hull_obj = hull_wrap->getCollisionObject();
  const btRigidBody* body = btRigidBody::upcast(hull_obj);
  const btTransform& X_hull = hull_wrap->getWorldTransform();
  const btTransform& X_mesh = mesh_wrap->getWorldTransform();
  const btTransform X_mesh_inv = X_mesh.inverse();
  const btScalar h = info.m_timeStep > 0 ? info.m_timeStep : btScalar(0);
  const btVector3 v = body ? body->getLinearVelocity() : btVector3(0, 0, 0);
  const btVector3 w = body ? body->getAngularVelocity() : btVector3(0, 0, 0);
  const btVector3 c_W = X_hull.getOrigin();
  const btScalar margin = mesh->getMargin();
  if (manifolds_.size() != static_cast<std::size_t>(hull->getNumChildShapes()))
    manifolds_.assign(static_cast<std::size_t>(hull->getNumChildShapes()), nullptr);
  for (int i = 0; i < hull->getNumChildShapes(); ++i) {
    const btCollisionShape* child = hull->getChildShape(i);
    if (child->getShapeType() != CAPSULE_SHAPE_PROXYTYPE) continue;  // docksim's hull is capsules only
    const auto* capsule = static_cast<const btCapsuleShape*>(child);
    const btTransform X_c = X_hull * hull->getChildTransform(i);
    btVector3 half(0, 0, 0);
    half[capsule->getUpAxis()] = capsule->getHalfHeight();
    const btVector3 p0 = X_c * -half, p1 = X_c * half;
    // How far the capsule's ends can move in the substep: the speculative part of the threshold.
    const btScalar travel = h * btMax((v + w.cross(p0 - c_W)).length(), (v + w.cross(p1 - c_W)).length());
    btPersistentManifold*& mf = manifolds_[static_cast<std::size_t>(i)];
    if (!mf) mf = m_dispatcher->getNewManifold(body0->getCollisionObject(), body1->getCollisionObject());
    const btScalar base = gContactBreakingThreshold + result->m_closestPointDistanceThreshold;
    const btScalar threshold = base + travel;
    mf->setContactBreakingThreshold(threshold);
    // The query box in the mesh's frame: the capsule now and where it would be, grown.
    const btScalar grow = capsule->getRadius() + margin + threshold;
    btVector3 lo = X_mesh_inv * p0, hi = lo;
    for (const btVector3& p : {p1, p0 + v * h, p1 + v * h}) {
      const btVector3 q = X_mesh_inv * p;
      lo.setMin(q);
      hi.setMax(q);
    }
    lo -= btVector3(grow, grow, grow);
    hi += btVector3(grow, grow, grow);
    result->setPersistentManifold(mf);
    CapsuleContacts contacts(p0, p1, capsule->getRadius(), margin, threshold, X_mesh, swapped_, result);
    mesh->processAllTriangles(&contacts, lo, hi);
    result->refreshContactPoints();
  }
}

btCollisionAlgorithm* HullMeshAlgorithm::CreateFunc::CreateCollisionAlgorithm(
    btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1) {
  void* mem = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(HullMeshAlgorithm));
  return new (mem) HullMeshAlgorithm(ci, body0, body1, m_swapped);
}

}  // namespace docksim
