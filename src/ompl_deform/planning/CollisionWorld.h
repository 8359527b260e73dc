#pragma once
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "ompl_deform/planning/Scene.h"

namespace ompl_deform::planning {

/** \brief Collision checks of a scene's robot against its rigid obstacles (thesis 6.1: the
    rigid part of the validity check; deformables are never part of a collision world).

    The robot's collision shape comes from Scene::robot (see robotShape()). Mesh obstacles are
    triangle surfaces; a closed mesh (every edge shared by two triangles) is treated as a
    solid, so a robot entirely inside it collides, an open mesh only collides with the
    surface. Implementations are immutable after construction and inCollision() and
    clearance() are thread safe.

    clearance() is a certified lower bound of the true distance (up to double rounding): the
    backends' GJK distances only bound the distance from above until they converge, so both
    backends return the gap between the robot and each obstacle (or mesh triangle) along a
    separating direction, evaluated in double precision with the exact support functions of the
    shapes (ConvexSeparation). ClearanceMotionValidator relies on this bound. */
class CollisionWorld {
 public:
  /** \brief The robot's collision shape, centred at the robot pose. */
  struct RobotShape {
    /** \brief Shape kinds. */
    enum class Kind { Sphere, Cylinder, Box };
    /** \brief Kind: Sphere (3D point and sphere robots), Cylinder along the pose's z (all
        robots of dimension 2) or Box (rigid bodies). */
    Kind kind = Kind::Sphere;
    /** \brief Radius of a sphere or cylinder (kPointRadius for point robots). */
    double radius = 0;
    /** \brief Full height of a cylinder. */
    double height = 0;
    /** \brief Full side lengths of a box. */
    Eigen::Vector3d size = Eigen::Vector3d::Zero();
  };

  /** \brief Radius in m of the tiny sphere / cylinder standing for a point robot. */
  static constexpr double kPointRadius = 1e-4;

  virtual ~CollisionWorld() = default;
  /** \brief The robot's collision shape. */
  const RobotShape& robot() const { return robot_; }
  /** \brief True if the robot at world pose \p robotPose touches a rigid obstacle. Thread
      safe. */
  virtual bool inCollision(const Eigen::Isometry3d& robotPose) const = 0;
  /** \brief Distance in m from the robot at \p robotPose to the nearest rigid obstacle, never
      more than the true distance (see the class comment): positive exactly when inCollision()
      is false (the smallest positive double where the bound rounds to <= 0), <= 0 (minus a
      penetration depth where the backend knows it) when it is true, +infinity without
      obstacles. Thread safe. */
  virtual double clearance(const Eigen::Isometry3d& robotPose) const = 0;
  /** \brief Backend name ("bullet", "fcl"). */
  virtual std::string name() const = 0;

  /** \brief The collision shape of the robot of \p scene: dimension 2 -> vertical cylinder of
      RobotSpec::height (radius kPointRadius for a point), dimension 3 -> sphere (point: radius
      kPointRadius) or box (rigid body). Throws PlanningError for an invalid robot. */
  static RobotShape robotShape(const Scene& scene);
  /** \brief Radius of the smallest sphere about the pose's origin that holds \p shape. */
  static double boundingRadius(const RobotShape& shape);
  /** \brief Throw PlanningError naming \p o if its data are invalid (non-positive sizes,
      non-finite values, mesh indices out of range, empty mesh). */
  static void checkObstacle(const RigidObstacle& o);
  /** \brief True if the triangles of mesh obstacle \p o form a closed surface (no edge is used
      by just one triangle, orientation ignored). */
  static bool isClosedMesh(const RigidObstacle& o);
  /** \brief True if point \p local (in the mesh's frame) is inside the mesh of \p o by its
      generalised winding number (|w| > 1/2; O(triangles), robust to orientation and small
      holes). */
  static bool meshContains(const RigidObstacle& o, const Eigen::Vector3d& local);
  /** \brief Names of the backends, default first: {"bullet", "fcl"}. */
  static std::vector<std::string> backends();

 protected:
  /** \brief World of a robot of shape \p robot. */
  explicit CollisionWorld(const RobotShape& robot) : robot_(robot) {}

 private:
  RobotShape robot_;
};

/** \brief Shared pointer to an immutable collision world. */
using CollisionWorldConstPtr = std::shared_ptr<const CollisionWorld>;

/** \brief The collision world of \p scene's rigid obstacles (its deformables are ignored; use
    Scene::rigidView() to include them as rigid meshes) with backend \p backend: "bullet"
    (default) or "fcl". Throws PlanningError for an unknown backend name, listing the valid
    ones, or for invalid obstacles. */
CollisionWorldConstPtr makeCollisionWorld(const Scene& scene,
                                          const std::string& backend = "bullet");

/** \brief As above with the robot shape \p robot instead of the scene's (a Cylinder along the
    pose's z in 3D too; sizes must be positive and finite, else PlanningError). */
CollisionWorldConstPtr makeCollisionWorld(const Scene& scene,
                                          const CollisionWorld::RobotShape& robot,
                                          const std::string& backend);

}  // namespace ompl_deform::planning
