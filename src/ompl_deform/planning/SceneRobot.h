#pragma once
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/State.h>
#include <ompl/base/StateSpace.h>
#include <memory>
#include <string>
#include <vector>

#include "ompl_deform/planning/RobotGeometry.h"
#include "ompl_deform/planning/Scene.h"

namespace ompl_deform::planning {

/** \brief A scene robot defined by a module above planning (arm::ArmSceneRobot for
    `robot: {type: urdf}`): its state space, RobotGeometry, start/goal states and collision
    checking. SceneSpace and SceneSetup plan with it in place of their built-in robots.
    Implementations are immutable after construction and thread safe. */
class SceneRobot {
 public:
  virtual ~SceneRobot() = default;
  /** \brief The robot's bounded state space (set up). */
  virtual const ompl::base::StateSpacePtr& stateSpace() const = 0;
  /** \brief States to link poses and body points. */
  virtual RobotGeometryConstPtr geometry() const = 0;
  /** \brief Write the state of \p values into \p state; throws PlanningError starting with
      \p what (e.g. "scene.yaml: start") for a wrong count, non-finite or out-of-bounds
      values. */
  virtual void setState(const std::vector<double>& values, const std::string& what,
                        ompl::base::State* state) const = 0;
  /** \brief Install the state validity checker and the motion validator on \p si, checking
      the robot against the rigid obstacles of \p collisionScene with collision backend
      \p backend ("bullet" or "fcl"). */
  virtual void attachCollisionChecking(const ompl::base::SpaceInformationPtr& si,
                                       const Scene& collisionScene,
                                       const std::string& backend) const = 0;
  /** \brief Polyline pieces per body point of an edge in Eq. 6.3 (1: the chord). */
  virtual int edgePieces() const = 0;
};

/** \brief Shared pointer to an immutable scene robot. */
using SceneRobotConstPtr = std::shared_ptr<const SceneRobot>;

}  // namespace ompl_deform::planning
