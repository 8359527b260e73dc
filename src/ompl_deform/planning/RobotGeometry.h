#pragma once
#include <ompl/base/State.h>
#include <Eigen/Geometry>
#include <memory>

#include "ompl_deform/cost/MovingBody.h"

namespace ompl_deform::planning {

/** \brief How a state places a robot in the world: the poses of its rigid collision bodies and
    a set of body points, the points whose workspace motion the deformation cost is evaluated
    for (thesis Eq. 6.3; a robot with one body point is costed by Eq. 6.2 alone).

    Implementations are immutable after construction; all methods are thread safe and write
    only into the caller's arrays. */
class RobotGeometry {
 public:
  virtual ~RobotGeometry() = default;
  /** \brief Number of rigid collision bodies. */
  virtual int numBodies() const = 0;
  /** \brief World poses of the numBodies() bodies in state \p s, written to \p poses. */
  virtual void bodyPoses(const ompl::base::State* s, Eigen::Isometry3d* poses) const = 0;
  /** \brief Number of body points (at least 1). */
  virtual int numBodyPoints() const = 0;
  /** \brief World positions of the numBodyPoints() body points in state \p s, written to
      \p points; point 0 is the reference point (end effector). */
  virtual void bodyPoints(const ompl::base::State* s, Eigen::Vector3d* points) const = 0;
  /** \brief True if the robot touches itself in state \p s (never for a single body). */
  virtual bool selfCollides(const ompl::base::State* s) const { return false; }
  /** \brief The rigid body the contact simulation moves for this robot: shapes fixed to the
      bodies (cost::MovingBody::body() indexes bodyPoses()). nullptr (the default, point, disc
      and box robots): the robot is the simulator's own RobotShape translating with body
      point 0. */
  virtual cost::MovingBodyConstPtr contactBody() const { return nullptr; }
};

/** \brief Shared pointer to an immutable robot geometry. */
using RobotGeometryConstPtr = std::shared_ptr<const RobotGeometry>;

}  // namespace ompl_deform::planning
