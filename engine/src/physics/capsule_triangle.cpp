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

CapsuleTriangleAlgorithm::CapsuleTriangleAlgorithm(btPersistentManifold* mf, const btCollisionAlgorithmConstructionInfo& ci,
                                                   const btCollisionObjectWrapper* body0,
                                                   const btCollisionObjectWrapper* body1, bool swapped)
    : btActivatingCollisionAlgorithm(ci, body0, body1), manifold_(mf), swapped_(swapped) {
  if (!manifold_) {
    manifold_ = m_dispatcher->getNewManifold(body0->getCollisionObject(), body1->getCollisionObject());
    own_manifold_ = true;
  }
}

CapsuleTriangleAlgorithm::~CapsuleTriangleAlgorithm() {
  if (own_manifold_ && manifold_) m_dispatcher->releaseManifold(manifold_);
}

void CapsuleTriangleAlgorithm::processCollision(const btCollisionObjectWrapper* body0,
                                                const btCollisionObjectWrapper* body1, const btDispatcherInfo&,
                                                btManifoldResult* result) {
  if (!manifold_) return;
  const btCollisionObjectWrapper* cap_wrap = swapped_ ? body1 : body0;
  const btCollisionObjectWrapper* tri_wrap = swapped_ ? body0 : body1;
  const auto* capsule = static_cast<const btCapsuleShape*>(cap_wrap->getCollisionShape());
  const auto* triangle = static_cast<const btTriangleShape*>(tri_wrap->getCollisionShape());
  result->setPersistentManifold(manifold_);

  const btTransform& X_c = cap_wrap->getWorldTransform();
  const btTransform& X_t = tri_wrap->getWorldTransform();
  const int up = capsule->getUpAxis();
  btVector3 half(0, 0, 0);
  half[up] = capsule->getHalfHeight();
  const btVector3 p0 = X_c * -half, p1 = X_c * half;
  const btVector3 a = X_t * triangle->m_vertices1[0], b = X_t * triangle->m_vertices1[1], c = X_t * triangle->m_vertices1[2];
  const btScalar reach = capsule->getRadius() + triangle->getMargin();
  const btScalar threshold = manifold_->getContactBreakingThreshold() + result->m_closestPointDistanceThreshold;

  // Reports a contact: normal from the triangle (B) to the capsule (A) and the point on B's
  // surface, in the order the manifold expects.
  auto report = [&](const btVector3& normal, const btVector3& on_triangle, btScalar depth) {
    const btVector3 on_surface = on_triangle + normal * triangle->getMargin();
    if (swapped_) result->addContactPoint(-normal, on_surface + normal * depth, depth);
    else result->addContactPoint(normal, on_surface, depth);
  };

  btVector3 s, t;
  const btScalar d2 = segment_triangle(p0, p1, a, b, c, s, t);
  if (d2 > (reach + threshold) * (reach + threshold)) return;
  if (d2 > SIMD_EPSILON * SIMD_EPSILON) {
    const btScalar d = btSqrt(d2);
    report((s - t) / d, t, d - reach);
  } else {
    // The axis passes through the triangle: push towards the side of the farther end.
    btVector3 n = (b - a).cross(c - a);
    n.normalize();
    const btScalar e0 = n.dot(p0 - a), e1 = n.dot(p1 - a);
    const btScalar tip = std::fabs(e0) < std::fabs(e1) ? e0 : e1;  // the end that went through
    if (tip > 0) n = -n;
    report(n, s, -(std::fabs(tip) + reach));
  }
  // The axis's ends too, for a line of support along a wall.
  for (const btVector3* p : {&p0, &p1}) {
    const btVector3 q = closest_on_triangle(*p, a, b, c);
    const btScalar e2 = (*p - q).length2();
    if (e2 <= SIMD_EPSILON * SIMD_EPSILON || e2 > (reach + threshold) * (reach + threshold)) continue;
    if ((q - t).length2() < btScalar(1e-6)) continue;  // the closest point already
    const btScalar e = btSqrt(e2);
    report((*p - q) / e, q, e - reach);
  }
  if (own_manifold_) result->refreshContactPoints();
}

btCollisionAlgorithm* CapsuleTriangleAlgorithm::CreateFunc::CreateCollisionAlgorithm(
    btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1) {
  void* mem = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(CapsuleTriangleAlgorithm));
  return new (mem) CapsuleTriangleAlgorithm(ci.m_manifold, ci, body0, body1, m_swapped);
}

}  // namespace docksim
