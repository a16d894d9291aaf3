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

// Closest points of segment [p0, p1] and triangle abc; returns the squared distance (0 when
// the segment crosses the triangle, with s = t the crossing point). e0, e1: the ends' signed
// distances to the triangle's plane. q0, q1: the triangle's points closest to the ends.
btScalar segment_triangle(const btVector3& p0, const btVector3& p1, const btVector3& a, const btVector3& b,
                          const btVector3& c, btScalar e0, btScalar e1, btVector3& s, btVector3& t, btVector3& q0,
                          btVector3& q1) {
  q0 = closest_on_triangle(p0, a, b, c);
  q1 = closest_on_triangle(p1, a, b, c);
  if (((e0 <= 0 && e1 >= 0) || (e0 >= 0 && e1 <= 0)) && e0 != e1) {
    const btVector3 x = p0 + (p1 - p0) * (e0 / (e0 - e1));
    if ((closest_on_triangle(x, a, b, c) - x).length2() <= SIMD_EPSILON * SIMD_EPSILON) {
      s = t = x;
      return 0;
    }
  }
  btScalar best = (p0 - q0).length2();
  s = p0;
  t = q0;
  auto consider = [&](const btVector3& ps, const btVector3& pt) {
    const btScalar d = (ps - pt).length2();
    if (d < best) {
      best = d;
      s = ps;
      t = pt;
    }
  };
  consider(p1, q1);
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
// mesh reports, into the result's current manifold. planes: the mesh's triangle planes (unit
// normal, offset) in its own frame by triangle index, when the mesh carries them.
class CapsuleContacts : public btTriangleCallback {
 public:
  CapsuleContacts(const btVector3& p0, const btVector3& p1, btScalar radius, btScalar margin, btScalar threshold,
                  const btTransform& X_mesh, const std::vector<TrianglePlanes>* planes, bool swapped,
                  btManifoldResult* result)
      : p0_(p0), p1_(p1), margin_(margin), reach_(radius + margin), threshold_(threshold), X_(X_mesh),
        p0_local_(X_mesh.invXform(p0)), p1_local_(X_mesh.invXform(p1)), planes_(planes), swapped_(swapped),
        result_(result) {}

  void processTriangle(btVector3* tri, int, int index) override {
    const btScalar far = reach_ + threshold_;
    // Early out, in the mesh's frame: both ends of the axis far on the same side of the plane.
    btVector3 n_local;
    btScalar offset;
    const TrianglePlanes* planes = planes_ ? &(*planes_)[static_cast<std::size_t>(index)] : nullptr;
    if (planes) {
      const btVector4& pl = planes->face;
      n_local.setValue(pl.x(), pl.y(), pl.z());
      offset = pl.w();
    } else {
      n_local = (tri[1] - tri[0]).cross(tri[2] - tri[0]);
      const btScalar n2 = n_local.length2();
      if (n2 <= SIMD_EPSILON * SIMD_EPSILON) return;
      n_local /= btSqrt(n2);
      offset = -n_local.dot(tri[0]);
    }
    const btScalar e0 = n_local.dot(p0_local_) + offset, e1 = n_local.dot(p1_local_) + offset;
    if ((e0 > far && e1 > far) || (e0 < -far && e1 < -far)) return;
    if (planes) {
      // A lower bound of the axis's distance to the triangle: off its plane by at least
      // `normal` (both ends on one side) and, in the plane, beyond an edge by at least
      // `outside` (both ends beyond it); the two are orthogonal, so the distance is at least
      // their hypotenuse. Past the reach (with room for rounding, so a triangle the exact test
      // would keep is never skipped) the triangle is skipped.
      const btScalar normal = (e0 > 0) == (e1 > 0) ? btMin(std::fabs(e0), std::fabs(e1)) : btScalar(0);
      btScalar outside = 0;
      for (const btVector4& pl : planes->edge) {
        const btVector3 m(pl.x(), pl.y(), pl.z());
        outside = btMax(outside, btMin(m.dot(p0_local_) + pl.w(), m.dot(p1_local_) + pl.w()));
      }
      const btScalar beyond = far + btScalar(1e-9);
      if (normal * normal + outside * outside > beyond * beyond) return;
    }
    const btVector3 a = X_ * tri[0], b = X_ * tri[1], c = X_ * tri[2];
    const btVector3 n = X_.getBasis() * n_local;
    btVector3 s, t, q0, q1;
    const btScalar d2 = segment_triangle(p0_, p1_, a, b, c, e0, e1, s, t, q0, q1);
    if (d2 > far * far) return;
    if (d2 > SIMD_EPSILON * SIMD_EPSILON) {
      const btScalar d = btSqrt(d2);
      report((s - t) / d, t, d - reach_, s);
    } else {  // the axis passes through the triangle: push towards the side of the farther end
      const btScalar tip = std::fabs(e0) < std::fabs(e1) ? e0 : e1;
      report(tip > 0 ? -n : n, s, -(std::fabs(tip) + reach_), s);
    }
    const btVector3* ends[2] = {&p0_, &p1_};
    const btVector3* nearest[2] = {&q0, &q1};
    for (int k = 0; k < 2; ++k) {  // the axis's ends: a line of support along a wall
      const btVector3& p = *ends[k];
      const btVector3& q = *nearest[k];
      const btScalar e2 = (p - q).length2();
      if (e2 <= SIMD_EPSILON * SIMD_EPSILON || e2 > far * far || (q - t).length2() < btScalar(1e-6)) continue;
      const btScalar e = btSqrt(e2);
      report((p - q) / e, q, e - reach_, p);
    }
  }

 // The contacts to keep, into the manifold: the deepest; the deepest near each end of the axis
  // (a line of support); the deepest on another side (a wedge). At most 4, as Bullet's manifold.
  void finish() {
    if (found_.empty()) return;
    int picked[4] = {-1, -1, -1, -1};
    auto deepest = [&](auto pred) {
      int best = -1;
      for (int i = 0; i < static_cast<int>(found_.size()); ++i)
        if (pred(found_[static_cast<std::size_t>(i)]) && (best < 0 || found_[static_cast<std::size_t>(i)].depth < found_[static_cast<std::size_t>(best)].depth))
          best = i;
      return best;
    };
    picked[0] = deepest([](const Found&) { return true; });
    const btVector3 n0 = found_[static_cast<std::size_t>(picked[0])].normal;
    picked[1] = deepest([](const Found& f) { return f.u < btScalar(0.34); });
    picked[2] = deepest([](const Found& f) { return f.u > btScalar(0.66); });
    picked[3] = deepest([&](const Found& f) { return f.normal.dot(n0) < btScalar(0.7); });
    for (int k = 0; k < 4; ++k) {
      if (picked[k] < 0) continue;
      bool again = false;
      for (int j = 0; j < k; ++j)
        again = again || (picked[j] >= 0 && (found_[static_cast<std::size_t>(picked[j])].on_surface -
                                             found_[static_cast<std::size_t>(picked[k])].on_surface).length2() < btScalar(1e-4));
      if (again) continue;
      const Found& f = found_[static_cast<std::size_t>(picked[k])];
      if (swapped_) result_->addContactPoint(-f.normal, f.on_surface + f.normal * f.depth, f.depth);
      else result_->addContactPoint(f.normal, f.on_surface, f.depth);
    }
  }

 private:
  struct Found {
    btVector3 normal, on_surface;  // from the mesh to the capsule; on the mesh's surface
    btScalar depth, u;             // [m] (negative: overlap); where on the axis, 0..1
  };
  // Normal from the triangle (the mesh) to the capsule, the closest point of the triangle and
  // the point of the axis it is closest to.
  void report(const btVector3& normal, const btVector3& on_triangle, btScalar depth, const btVector3& on_axis) {
    const btVector3 axis = p1_ - p0_;
    const btScalar len2 = axis.length2();
    const btScalar u = len2 > 0 ? (on_axis - p0_).dot(axis) / len2 : btScalar(0.5);
    found_.push_back({normal, on_triangle + normal * margin_, depth, u});
  }

  std::vector<Found> found_;
  btVector3 p0_, p1_;
  btScalar margin_, reach_, threshold_;
  const btTransform& X_;
  btVector3 p0_local_, p1_local_;
  const std::vector<TrianglePlanes>* planes_;
  bool swapped_;
  btManifoldResult* result_;
};

}  // namespace

std::vector<TrianglePlanes> triangle_planes(const btStridingMeshInterface& mesh) {
  struct Collect : public btInternalTriangleIndexCallback {
    std::vector<TrianglePlanes> planes;
    void internalProcessTriangleIndex(btVector3* t, int, int index) override {
      btVector3 n = (t[1] - t[0]).cross(t[2] - t[0]);
      const btScalar len = n.length();
      n = len > 0 ? n / len : btVector3(0, 0, 0);
      if (planes.size() <= static_cast<std::size_t>(index)) planes.resize(static_cast<std::size_t>(index) + 1);
      TrianglePlanes& p = planes[static_cast<std::size_t>(index)];
      p.face = btVector4(n.x(), n.y(), n.z(), -n.dot(t[0]));
      for (int i = 0; i < 3; ++i) {  // (b - a) x n points out of the triangle across edge ab
        btVector3 m = (t[(i + 1) % 3] - t[i]).cross(n);
        const btScalar m_len = m.length();
        m = m_len > 0 ? m / m_len : btVector3(0, 0, 0);  // degenerate: never skips
        p.edge[i] = btVector4(m.x(), m.y(), m.z(), -m.dot(t[i]));
      }
    }
  } collect;
  const btVector3 big(BT_LARGE_FLOAT, BT_LARGE_FLOAT, BT_LARGE_FLOAT);
  mesh.InternalProcessAllTriangles(&collect, -big, big);
  return collect.planes;
}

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
    CapsuleContacts contacts(p0, p1, capsule->getRadius(), margin, threshold, X_mesh,
                             static_cast<const std::vector<TrianglePlanes>*>(mesh->getUserPointer()), swapped_, result);
    mesh->processAllTriangles(&contacts, lo, hi);
    contacts.finish();
    result->refreshContactPoints();
  }
}

btCollisionAlgorithm* HullMeshAlgorithm::CreateFunc::CreateCollisionAlgorithm(
    btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1) {
  void* mem = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(HullMeshAlgorithm));
  return new (mem) HullMeshAlgorithm(ci, body0, body1, m_swapped);
}

}  // namespace docksim
