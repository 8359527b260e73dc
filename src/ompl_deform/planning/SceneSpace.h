#pragma once
#include <ompl/base/ScopedState.h>
#include <ompl/base/StateSpace.h>

#include <string>
#include <vector>

#include "ompl_deform/planning/Scene.h"
#include "ompl_deform/planning/SceneRobot.h"
#include "ompl_deform/planning/StateGeometry.h"

namespace ompl_deform::planning {

/** \brief The OMPL state space of a scene's robot, with the scene's bounds, and its start and
    goal states: R^2 for point and sphere robots in dimension 2, SE(2) for disc robots, R^3 for
    point and sphere robots in dimension 3, SE(3) for rigid bodies. */
class SceneSpace {
 public:
  /** \brief Space of \p scene's robot; throws PlanningError for a robot the dimension does not
      allow or for invalid bounds. */
  explicit SceneSpace(const Scene& scene);
  /** \brief Space of an externally defined robot (a urdf scene's arm::ArmSceneRobot): its
      state space and geometry; start and goal from the scene's joint values. */
  SceneSpace(const Scene& scene, SceneRobotConstPtr robot);
  /** \brief Kind of space a scene's robot plans in. */
  static SpaceKind kindOf(const Scene& scene);
  /** \brief Number of values of a state of \p kind in Scene::start / goal (R2 2, SE2 3: x y
      theta, R3 3, SE3 7: x y z qx qy qz qw). */
  static size_t stateSize(SpaceKind kind);
  /** \brief The bounded state space. */
  const ompl::base::StateSpacePtr& space() const { return space_; }
  /** \brief Its kind (meaningless with an external robot()). */
  SpaceKind kind() const { return kind_; }
  /** \brief State-to-pose geometry of the space (plane height of the scene); nullptr with an
      external robot(). */
  const StateGeometryConstPtr& geometry() const { return geometry_; }
  /** \brief Body points and link poses of states: geometry() or the external robot's. */
  RobotGeometryConstPtr robotGeometry() const;
  /** \brief The external robot, nullptr for the built-in ones. */
  const SceneRobotConstPtr& robot() const { return robot_; }
  /** \brief Start state from Scene::start. */
  ompl::base::ScopedState<> start() const;
  /** \brief Goal state from Scene::goal. */
  ompl::base::ScopedState<> goal() const;
  /** \brief State from \p values (layout of stateSize()); throws PlanningError naming \p what
      for a wrong length, non-finite values, a zero quaternion or a position outside the
      bounds. SE(2) angles are wrapped to [-pi, pi), quaternions normalised. */
  ompl::base::ScopedState<> state(const std::vector<double>& values, const std::string& what) const;

 private:
  std::string source_;
  SpaceKind kind_ = SpaceKind::R2;
  ompl::base::StateSpacePtr space_;
  StateGeometryConstPtr geometry_;
  SceneRobotConstPtr robot_;
  std::vector<double> start_, goal_;
};

}  // namespace ompl_deform::planning
