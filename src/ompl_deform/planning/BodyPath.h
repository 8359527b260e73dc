#pragma once
#include <ompl/base/State.h>
#include <ompl/base/StateSpace.h>
#include <Eigen/Geometry>
#include <vector>

#include "ompl_deform/planning/RobotGeometry.h"

namespace ompl_deform::planning {

/** \brief The motion of a robot's contact body (RobotGeometry::contactBody()) along a path of
    states, as the contact simulation takes it (cost::ContactSimulator::simulateBody). */
class BodyPath {
 public:
  /** \brief World poses of the contact body's shapes at configurations along the path through
      \p states: every segment is cut into ceil(distance / \p resolution) pieces (at least 1,
      distance in \p space, configurations by space.interpolate()), entry [w][i] being shape i
      at configuration w. Between these the simulation interpolates each shape's pose, so
      \p resolution bounds how far the simulated body departs from the robot's true motion.
      Throws PlanningError if \p geometry has no contact body, for fewer than 2 states or a
      resolution that is not > 0. */
  static std::vector<std::vector<Eigen::Isometry3d>> shapePoses(
      const RobotGeometry& geometry, const ompl::base::StateSpace& space,
      const std::vector<const ompl::base::State*>& states, double resolution);
};

}  // namespace ompl_deform::planning
