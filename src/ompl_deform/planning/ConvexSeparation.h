#pragma once
#include <Eigen/Geometry>

#include "ompl_deform/planning/CollisionWorld.h"
#include "ompl_deform/planning/Scene.h"

namespace ompl_deform::planning {

/** \brief Certified lower bounds of the distance between the robot and an obstacle, from the
    support functions of the shapes: for any unit direction n, the gap
    min_{b in B} n.b - max_{a in A} n.a is at most the distance between A and B, and it equals
    the distance for the direction of the closest points. The collision worlds evaluate it in
    double precision along the direction their GJK solvers found, so their clearance never
    exceeds the true distance even where GJK stopped early (GJK's iterates bound the distance
    from above). All functions are pure. */
class ConvexSeparation {
 public:
  /** \brief max over the robot of shape \p robot at \p pose of n.x, \p n a unit vector. */
  static double support(const CollisionWorld::RobotShape& robot, const Eigen::Isometry3d& pose,
                        const Eigen::Vector3d& n);
  /** \brief max over convex obstacle \p o (box, sphere or cylinder) of n.x; +infinity for a
      mesh. */
  static double support(const RigidObstacle& o, const Eigen::Vector3d& n);
  /** \brief Gap between the robot and convex obstacle \p o along \p direction (robot towards
      obstacle, any length; -infinity if it is zero or not finite). */
  static double gap(const CollisionWorld::RobotShape& robot, const Eigen::Isometry3d& pose,
                    const RigidObstacle& o, const Eigen::Vector3d& direction);
  /** \brief Lower bound of the distance between the robot and convex obstacle \p o: the larger
      gap along \p hint, along the robot centre's direction to its closest point of \p o
      (exact for sphere robots, and for the planar cylinder against vertical prisms covering
      its height) and, for a box robot and a box, along the 15 separating axes (exact where
      faces or two edges are closest). */
  static double obstacleBound(const CollisionWorld::RobotShape& robot,
                              const Eigen::Isometry3d& pose, const RigidObstacle& o,
                              const Eigen::Vector3d& hint);
  /** \brief Closest point of convex obstacle \p o (box, sphere, cylinder) to \p p; \p p itself
      if it is inside. */
  static Eigen::Vector3d closestOnObstacle(const Eigen::Vector3d& p, const RigidObstacle& o);
  /** \brief Lower bound of the distance between the robot and triangle (a, b, c), all in one
      frame: the largest gap along \p hint (may be zero), along the robot centre's direction
      to its closest triangle point, along the triangle's normal and, for a box robot, along
      the separating axes of box and triangle. Never more than the distance, equal to it for
      sphere robots. */
  static double triangleBound(const CollisionWorld::RobotShape& robot,
                              const Eigen::Isometry3d& pose, const Eigen::Vector3d& a,
                              const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                              const Eigen::Vector3d& hint);
};

}  // namespace ompl_deform::planning
