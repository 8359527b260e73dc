#pragma once
#include <ompl/base/StateSpace.h>
#include <Eigen/Geometry>
#include <memory>

#include "ompl_deform/planning/RobotGeometry.h"

namespace ompl_deform::planning {

/** \brief The state spaces the planning classes understand. */
enum class SpaceKind { R2, R3, SE2, SE3 };

/** \brief Maps OMPL states of R^2, R^3, SE(2) or SE(3) to the robot's world pose: the
    position of its reference point (the point whose straight motions the deformation cost
    models were trained on) and its orientation. Planar spaces place the robot in the plane
    z = planeHeight. Immutable after construction, so all methods are thread safe. As a
    RobotGeometry it is one body at pose() with one body point at position(). */
class StateGeometry : public RobotGeometry {
 public:
  /** \brief Geometry of \p space (RealVectorStateSpace of dimension 2 or 3, SE2StateSpace or
      SE3StateSpace); throws PlanningError for any other space. */
  explicit StateGeometry(const ompl::base::StateSpace* space, double planeHeight = 0.0);
  /** \brief Kind of the space. */
  SpaceKind kind() const { return kind_; }
  /** \brief 2 for R2 and SE2, 3 for R3 and SE3. */
  int dimension() const { return kind_ == SpaceKind::R2 || kind_ == SpaceKind::SE2 ? 2 : 3; }
  /** \brief Height of the plane of planar spaces. */
  double planeHeight() const { return planeHeight_; }
  /** \brief World position of the robot in state \p s. */
  Eigen::Vector3d position(const ompl::base::State* s) const;
  /** \brief World pose of the robot in state \p s (yaw about z for SE2). */
  Eigen::Isometry3d pose(const ompl::base::State* s) const;
  /** \brief Write position \p p (and for SE2/SE3 keep the orientation given by \p yaw or
      identity) into state \p s; a helper for tests and scene start/goal states. */
  void setPosition(ompl::base::State* s, const Eigen::Vector3d& p, double yaw = 0.0) const;

  /** \brief 1: the robot is one rigid body. */
  int numBodies() const override { return 1; }
  /** \brief poses[0] = pose(s). */
  void bodyPoses(const ompl::base::State* s, Eigen::Isometry3d* poses) const override {
    poses[0] = pose(s);
  }
  /** \brief 1: the reference point. */
  int numBodyPoints() const override { return 1; }
  /** \brief points[0] = position(s). */
  void bodyPoints(const ompl::base::State* s, Eigen::Vector3d* points) const override {
    points[0] = position(s);
  }

 private:
  SpaceKind kind_ = SpaceKind::R2;
  double planeHeight_ = 0;
};

/** \brief Shared pointer to a state geometry. */
using StateGeometryConstPtr = std::shared_ptr<const StateGeometry>;

}  // namespace ompl_deform::planning
