#pragma once
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "ompl_deform/cost/RobotShape.h"

namespace ompl_deform::cost {

/** \brief A rigid robot made of several shapes (for example capsules around an arm's links)
    that moves and rotates through a deformable object (ContactSimulator::simulateBody).

    Each shape is fixed to one of the robot's bodies (an arm link) at an offset pose: its pose
    is the body's pose times the offset, and the shape's geometry (RobotShape, relative to its
    reference point) is taken in that frame. Immutable once built; all const methods are
    thread safe. */
class MovingBody {
 public:
  /** \brief Add \p shape fixed to body \p body at \p offset (the shape's pose in the body's
      frame). Throws CostError for a negative body index or a non-finite offset. */
  void add(const RobotShape& shape, int body = 0,
           const Eigen::Isometry3d& offset = Eigen::Isometry3d::Identity());
  /** \brief Number of shapes. */
  int numShapes() const { return static_cast<int>(shapes_.size()); }
  /** \brief Shape \p i. */
  const RobotShape& shape(int i) const { return shapes_.at(i); }
  /** \brief The body shape \p i is fixed to. */
  int body(int i) const { return bodies_.at(i); }
  /** \brief Pose of shape \p i in its body's frame. */
  const Eigen::Isometry3d& offset(int i) const { return offsets_.at(i); }
  /** \brief The shapes. */
  const std::vector<RobotShape>& shapes() const { return shapes_; }
  /** \brief Number of bodies the shapes need (largest body index + 1, 0 if empty). */
  int numBodies() const { return numBodies_; }
  /** \brief Poses of all shapes (numShapes()) from the poses \p bodyPoses of the numBodies()
      bodies, all in one frame. */
  std::vector<Eigen::Isometry3d> place(const Eigen::Isometry3d* bodyPoses) const;

 private:
  std::vector<RobotShape> shapes_;
  std::vector<int> bodies_;
  std::vector<Eigen::Isometry3d> offsets_;
  int numBodies_ = 0;
};

/** \brief Shared pointer to an immutable moving body. */
using MovingBodyConstPtr = std::shared_ptr<const MovingBody>;

}  // namespace ompl_deform::cost
