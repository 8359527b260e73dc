#pragma once
#include <memory>
#include <string>
#include <vector>

#include "ompl_deform/arm/ArmGeometry.h"
#include "ompl_deform/planning/Scene.h"
#include "ompl_deform/planning/SceneRobot.h"

namespace ompl_deform::arm {

/** \brief The arm of a `robot: {type: urdf}` scene (docs/scene-format.md) as a
    planning::SceneRobot: the URDF chain from `base` to `tip` at the scene's base pose, its
    joint space, body points (`body_points`) and self-collision (`disable_collisions`).
    States are checked exactly (ArmValidityChecker) and motions certified with shapes grown by
    kMotionMargin (ArmMotionValidator, at least `roadmap.edge_checks` configurations per
    motion). Immutable; thread safe. */
class ArmSceneRobot : public planning::SceneRobot {
 public:
  /** \brief Growth in m of the link shapes for certified motion checks. */
  static constexpr double kMotionMargin = 0.02;
  /** \brief Arm of \p scene (a urdf scene); throws PlanningError naming the scene file and
      the field (robot.file with the URDF's own message, robot.disable_collisions, ...). */
  explicit ArmSceneRobot(const planning::Scene& scene);
  /** \brief The joint space (named "scene_arm_<robot>", so saved roadmaps load again). */
  const ompl::base::StateSpacePtr& stateSpace() const override { return space_; }
  /** \brief The ArmGeometry. */
  planning::RobotGeometryConstPtr geometry() const override { return arm_; }
  /** \brief Joint values \p values (one per joint variable, within the limits) into \p state. */
  void setState(const std::vector<double>& values, const std::string& what,
                ompl::base::State* state) const override;
  /** \brief ArmValidityChecker (exact) and ArmMotionValidator (grown shapes) on \p si. */
  void attachCollisionChecking(const ompl::base::SpaceInformationPtr& si,
                               const planning::Scene& collisionScene,
                               const std::string& backend) const override;
  /** \brief body_points.pieces of the scene. */
  int edgePieces() const override { return pieces_; }
  /** \brief The arm geometry. */
  const ArmGeometryConstPtr& arm() const { return arm_; }

 private:
  std::string source_;
  ompl::base::StateSpacePtr space_;
  ArmGeometryConstPtr arm_;
  int pieces_ = 1;
  unsigned edgeChecks_ = 0;
};

/** \brief Shared pointer to an immutable arm scene robot. */
using ArmSceneRobotConstPtr = std::shared_ptr<const ArmSceneRobot>;

}  // namespace ompl_deform::arm
