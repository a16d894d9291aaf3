// docksim — Bullet collision algorithm for the vehicle's hull (a compound of capsules along
// body x) against a static triangle mesh (a station cell, an obstacle, the seabed); private to
// physics/. It replaces Bullet's compound -> convex-concave -> GJK/EPA chain for this pair.
//
// Per capsule of the hull, with its own persistent manifold (Bullet keeps 4 points a manifold):
//   1. the query box: the capsule's bounds now and after the coming substep at its current
//      velocity (v + w x r at its ends), grown by the contact threshold; the mesh's BVH gives
//      the triangles in it;
//   2. each triangle: first its plane and its edges' planes (precomputed per mesh,
//      triangle_planes() below, found through the shape's user pointer): both ends of the axis
//      farther than the reach on one side of its plane, or beyond one edge's plane (the plane
//      through the edge, perpendicular to the triangle), and it is skipped — it is farther than
//      the reach, so this only saves the exact test; then, exactly: the closest points of the capsule's axis segment and the triangle
//      (Ericson, Real-Time Collision Detection, 5.1); a contact where the capsule's surface
//      (radius r) and the triangle's (its collision margin) are closer than the threshold:
//      normal from the triangle towards the axis, depth = distance - r - margin (negative:
//      overlap); the axis's end points too when they lie that close. An axis through the
//      triangle gets the triangle's normal towards the side of its end nearer the plane's other
//      side, depth -(that end's distance + r + margin). Of all these, the capsule's manifold
//      gets the deepest, the deepest near each end of the axis (a capsule lying along a wall
//      is held along its length) and the deepest on another side (wedged): at most 4;
//   3. speculative contacts: the threshold is Bullet's contact breaking threshold plus the
//      distance the capsule can travel in the substep, so a fast hull meets a thin wall before
//      it passes it (Bullet's solver lets a contact at positive distance close only that gap):
//      continuous collision for the compound hull, which Bullet's own CCD does not sweep.
#pragma once

#include <vector>

#include <btBulletDynamicsCommon.h>
#include <BulletCollision/CollisionDispatch/btActivatingCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btCollisionCreateFunc.h>

namespace docksim {

// A triangle's plane (unit normal, offset: n . p + offset = 0) and its edges' planes (unit
// normal in the triangle's plane pointing out of it, offset), in the mesh's frame.
struct TrianglePlanes {
  btVector4 face;
  btVector4 edge[3];
};

// The planes of a mesh's triangles by index; a btConcaveShape's user pointer may point at them.
std::vector<TrianglePlanes> triangle_planes(const btStridingMeshInterface& mesh);

class HullMeshAlgorithm : public btActivatingCollisionAlgorithm {
 public:
  HullMeshAlgorithm(const btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* body0,
                    const btCollisionObjectWrapper* body1, bool swapped);
  ~HullMeshAlgorithm() override;

  void processCollision(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                        const btDispatcherInfo& info, btManifoldResult* result) override;
  btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&,
                                 btManifoldResult*) override {
    return 1;
  }
  void getAllContactManifolds(btManifoldArray& out) override {
    for (btPersistentManifold* m : manifolds_)
      if (m) out.push_back(m);
  }

  struct CreateFunc : public btCollisionAlgorithmCreateFunc {
    btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                   const btCollisionObjectWrapper* body0,
                                                   const btCollisionObjectWrapper* body1) override;
  };

 private:
  std::vector<btPersistentManifold*> manifolds_;  // one per capsule of the hull
  bool swapped_ = false;                          // body0 is the mesh
};

}  // namespace docksim
