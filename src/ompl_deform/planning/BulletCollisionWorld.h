#pragma once
#include <memory>
#include <string>

#include "ompl_deform/planning/CollisionWorld.h"

namespace ompl_deform::planning {

/** \brief Collision world on Bullet (the default backend): boxes, spheres and cylinders as
    btBoxShape, btSphereShape and btCylinderShapeZ (collision margins 0, so shapes are exact),
    meshes as btBvhTriangleMeshShape (static triangle surfaces: correct for open and closed
    meshes; the solid inside of a closed mesh is added by a winding-number test of the robot
    centre, see CollisionWorld). Collisions: btCollisionWorld::contactTest with contacts of
    negative distance; clearance: the support gap (ConvexSeparation, in double precision) along
    the closest-point direction of btGjkEpaSolver2::Distance (GJK) against each convex obstacle
    and each mesh triangle near the robot (found with the mesh's BVH). Bullet's GJK alone only
    bounds the distance from above (single precision, with 1e-4 accuracy and
    duplicate-support tolerances), so the gap makes clearance a lower
    bound of the distance that is exact up to the direction's error.

    Bullet is built in single precision: collision answers are exact up to about 1e-5 m for
    scenes of a few metres. */
class BulletCollisionWorld : public CollisionWorld {
 public:
  /** \brief World of the rigid obstacles of \p scene (deformables ignored). */
  explicit BulletCollisionWorld(const Scene& scene);
  /** \brief As above with the robot shape \p robot instead of the scene's (e.g. one link of
      an arm). */
  BulletCollisionWorld(const Scene& scene, const RobotShape& robot);
  ~BulletCollisionWorld() override;
  /** \brief See CollisionWorld::inCollision(). */
  bool inCollision(const Eigen::Isometry3d& robotPose) const override;
  /** \brief See CollisionWorld::clearance(); minus the deepest contact's penetration when
      colliding (0 for a robot inside a closed mesh without surface contact). */
  double clearance(const Eigen::Isometry3d& robotPose) const override;
  /** \brief "bullet". */
  std::string name() const override { return "bullet"; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ompl_deform::planning
