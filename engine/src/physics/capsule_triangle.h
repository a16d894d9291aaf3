// docksim — Bullet collision algorithm for a capsule against one triangle of a mesh (private to
// physics/), replacing Bullet's generic GJK/EPA pair for the hull's capsules against the
// station, obstacle and seabed triangles.
//
// Exact geometry: the closest points of the capsule's axis segment and the triangle (Ericson,
// Real-Time Collision Detection, 5.1), the contact where the capsule's surface (radius r) and
// the triangle's (its collision margin) are closer than the manifold's contact breaking
// threshold: normal from the closest point of the triangle towards the axis, depth = distance -
// r - margin (negative: overlap). The axis's end points are added as contacts too when they lie
// within that distance, so a capsule lying along a wall gets a line of support, not one point.
// An axis that passes through the triangle gets the triangle's normal, pointing to the side of
// the axis's end nearer the plane's other side, with depth -(that end's distance + r + margin).
// 10-30 times cheaper than GJK for this pair, which dominates a docking step.
#pragma once

#include <btBulletDynamicsCommon.h>
#include <BulletCollision/CollisionDispatch/btActivatingCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btCollisionCreateFunc.h>

namespace docksim {

class CapsuleTriangleAlgorithm : public btActivatingCollisionAlgorithm {
 public:
  CapsuleTriangleAlgorithm(btPersistentManifold* mf, const btCollisionAlgorithmConstructionInfo& ci,
                           const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1, bool swapped);
  ~CapsuleTriangleAlgorithm() override;

  void processCollision(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                        const btDispatcherInfo& info, btManifoldResult* result) override;
  btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&,
                                 btManifoldResult*) override {
    return 1;
  }
  void getAllContactManifolds(btManifoldArray& out) override {
    if (manifold_ && own_manifold_) out.push_back(manifold_);
  }

  struct CreateFunc : public btCollisionAlgorithmCreateFunc {
    btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                   const btCollisionObjectWrapper* body0,
                                                   const btCollisionObjectWrapper* body1) override;
  };

 private:
  bool own_manifold_ = false;
  btPersistentManifold* manifold_ = nullptr;
  bool swapped_ = false;  // body0 is the triangle
};

}  // namespace docksim
