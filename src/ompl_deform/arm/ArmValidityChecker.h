#pragma once
#include <ompl/base/StateValidityChecker.h>
#include <string>
#include <vector>

#include "ompl_deform/arm/ArmGeometry.h"
#include "ompl_deform/planning/CollisionWorld.h"
#include "ompl_deform/planning/Scene.h"

namespace ompl_deform::arm {

/** \brief Validity of arm states (thesis 6.1 for an arm): within the joint limits, free of
    self-collision and with no link collision shape touching a rigid obstacle of the scene
    (deformables are not obstacles; use Scene::rigidView() for the rigid baseline).

    Each collision shape is checked in a planning::CollisionWorld of its own shape (boxes,
    spheres and cylinders exactly; a mesh shape by its bounding box, a conservative stand-in).
    Immutable after construction; isValid() is thread safe. */
class ArmValidityChecker : public ompl::base::StateValidityChecker {
 public:
  /** \brief Checker over \p si (whose space \p arm maps) against the rigid obstacles of
      \p scene, with collision backend \p backend ("bullet" or "fcl"); with \p margin > 0
      every shape is grown by margin m (CollisionShape::inflated()), for obstacles and for
      self-collision. */
  ArmValidityChecker(const ompl::base::SpaceInformationPtr& si, ArmGeometryConstPtr arm,
                     const planning::Scene& scene, const std::string& backend = "bullet",
                     double margin = 0);
  /** \brief In bounds, no self-collision, no obstacle contact. */
  bool isValid(const ompl::base::State* state) const override;
  /** \brief True if a link shape touches a rigid obstacle in \p state. */
  bool touchesObstacle(const ompl::base::State* state) const;
  /** \brief True if two tested links touch in \p state (with the margin). */
  bool selfCollides(const ompl::base::State* state) const;
  /** \brief Growth of the shapes in m. */
  double margin() const { return margin_; }
  /** \brief The arm. */
  const ArmGeometry& arm() const { return *arm_; }

 private:
  ArmGeometryConstPtr arm_;
  double margin_ = 0;
  SelfCollisionChecker self_;
  std::vector<planning::CollisionWorldConstPtr> worlds_;  // one per body
  std::vector<Eigen::Isometry3d> offsets_;                // body frame -> world shape frame
};

}  // namespace ompl_deform::arm
