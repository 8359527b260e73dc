#pragma once
#include <Eigen/Geometry>
#include <vector>

#include "ompl_deform/cost/RobotShape.h"

namespace ompl_deform::cost {

/** \brief Poses of a moving body's shapes along a motion, cut into steps (internal to
    ContactSimulator).

    Waypoints w = 0..n-1 give one pose per shape. Between waypoints translations are
    interpolated linearly and rotations by slerp (a rotation equal at both ends is kept as
    is). The motion is parametrised by its length: per waypoint interval the largest distance
    any point of a shape can move, |translation| plus rotation angle times the shape's bounding
    radius, maximised over the shapes; for one translating shape that is the reference point's
    arc length, so a polyline path keeps exactly its arithmetic. The length is cut into
    ceil(length / stepLength) equal steps, so no point of a shape moves more than stepLength
    in a step.

    A step's energy is weighted by the distance the body travels in it: step() times, for the
    interval holding the step's middle, the travel of the fastest shape's reference point
    divided by the interval's length (1 for translating shapes). So a rotating body's cost is
    the integral of its energy over its fastest shape's path, as a translating shape's is over
    its own; an interval that only turns shapes in place is weighted by its length. */
class PoseTrack {
 public:
  /** \brief Poses of one shape per waypoint. */
  using Poses = std::vector<Eigen::Isometry3d>;
  /** \brief Track through \p waypoints (>= 2, each with shapes.size() poses) of \p shapes. */
  PoseTrack(std::vector<Poses> waypoints, const std::vector<RobotShape>& shapes, double stepLength);
  /** \brief Track of one translating shape through \p points (identity rotations). */
  static std::vector<Poses> translations(const std::vector<Eigen::Vector3d>& points);
  /** \brief Number of steps. */
  int steps() const { return steps_; }
  /** \brief Length of one step. */
  double step() const { return step_; }
  /** \brief Distance travelled in step \p k (see the class comment). */
  double travel(int k) const;
  /** \brief True for two waypoints (one straight interval). */
  bool straight() const { return waypoints_.size() == 2; }
  /** \brief Waypoint \p j. */
  const Poses& waypoint(std::size_t j) const { return waypoints_[j]; }
  /** \brief Number of waypoints. */
  std::size_t numWaypoints() const { return waypoints_.size(); }
  /** \brief Interval j with cum[j] <= t < cum[j + 1] (the last interval at the end). */
  std::size_t segmentAt(double t) const;
  /** \brief Poses after \p k steps into \p out. */
  void stepPoses(int k, Poses& out) const;
  /** \brief Poses at fraction \p s / \p substeps of step \p k into \p out, \p p0 and \p p1
      being stepPoses(k) and stepPoses(k + 1). */
  void subStepPoses(int k, int s, int substeps, const Poses& p0, const Poses& p1, Poses& out) const;

 private:
  void at(double t, Poses& out) const;
  static void interpolate(const Poses& a, const Poses& b, double f, Poses& out);
  std::vector<Poses> waypoints_;
  std::vector<double> cum_;    // length at each waypoint
  std::vector<double> ratio_;  // per interval: fastest reference point's travel / length
  int steps_ = 1;
  double step_ = 0;
};

}  // namespace ompl_deform::cost
