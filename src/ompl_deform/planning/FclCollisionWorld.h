#pragma once
#include <memory>
#include <string>

#include "ompl_deform/planning/CollisionWorld.h"

namespace ompl_deform::planning {

/** \brief Collision world on FCL 0.7: boxes, spheres and cylinders as fcl::Boxd, Sphered and
    Cylinderd, meshes as fcl::BVHModel<OBBRSSd>; fcl::collide for collisions and fcl::distance
    (GJK solver GST_INDEP) for clearance, one obstacle at a time after an AABB test. As GJK
    only bounds the distance from above, clearance is the support gap (ConvexSeparation) along
    FCL's closest-point direction; for meshes the gap is taken per triangle (along FCL's
    direction, the centre's direction to the triangle, its normal, the separating axes of a
    box robot and the triangle's own GJK direction; a linear scan over the triangles whose
    bounding boxes are near enough to matter).

    Thread safety: the obstacle objects are built once and only read; each query makes its own
    robot fcl::CollisionObjectd (sharing the immutable robot geometry), requests and results. */
class FclCollisionWorld : public CollisionWorld {
 public:
  /** \brief World of the rigid obstacles of \p scene (deformables ignored). */
  explicit FclCollisionWorld(const Scene& scene);
  /** \brief As above with the robot shape \p robot instead of the scene's (e.g. one link of
      an arm). */
  FclCollisionWorld(const Scene& scene, const RobotShape& robot);
  ~FclCollisionWorld() override;
  /** \brief See CollisionWorld::inCollision(). */
  bool inCollision(const Eigen::Isometry3d& robotPose) const override;
  /** \brief See CollisionWorld::clearance(); 0 when colliding. */
  double clearance(const Eigen::Isometry3d& robotPose) const override;
  /** \brief "fcl". */
  std::string name() const override { return "fcl"; }

 private:
  struct Impl;
  std::unique_ptr<const Impl> impl_;
};

}  // namespace ompl_deform::planning
