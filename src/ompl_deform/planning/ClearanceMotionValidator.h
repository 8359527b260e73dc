#pragma once
#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

#include <algorithm>
#include <memory>
#include <mutex>
#include <utility>

#include "ompl_deform/planning/CollisionWorld.h"
#include "ompl_deform/planning/StateGeometry.h"

namespace ompl_deform::planning {

/** \brief Motion validation that cannot miss a rigid obstacle between samples (conservative
    advancement): it walks the motion s1 -> s2 in the space's interpolation parameter t,
    computes the robot's clearance c (CollisionWorld::clearance(), a lower bound of the
    distance) at each state and advances t by c / L, where L bounds how far any point of the
    robot moves per unit of t: the translation |p2 - p1| plus the rotation angle between the
    two orientations times the robot's bounding radius (OMPL interpolates positions linearly
    and orientations along the shortest arc at constant rate, so both move linearly in t).
    Rotations that leave the shape unchanged (any rotation of a sphere, yaw of the planar
    cylinder) do not count. Between two walked states the robot can close at most c of its
    clearance, so no point of the motion penetrates an obstacle. (OMPL's SO(3) interpolation
    keeps the first orientation for rotations below about 1e-4 rad; the walk then subtracts
    the pose error this causes from each clearance.) A motion is refused when a
    walked state's clearance is at most minClearance() or after maxSteps() states.

    States are otherwise checked by the space information's validity checker: s2 must be
    valid (the walk covers the rigid obstacles of \p world only; bounds are convex, so the
    motion between valid states stays within them). Thread safe once configured; the setters
    are not. */
class ClearanceMotionValidator : public ompl::base::MotionValidator {
 public:
  /** \brief Default minClearance() in m: about the collision backends' accuracy. */
  static constexpr double kDefaultMinClearance = 1e-5;
  /** \brief Default maxSteps(). */
  static constexpr unsigned kDefaultMaxSteps = 10000;

  /** \brief Validator over \p si with the rigid obstacles \p world (whose robot shape gives
      the bounding radius) and the state-to-pose map \p geometry; throws PlanningError for
      null arguments. */
  ClearanceMotionValidator(const ompl::base::SpaceInformationPtr& si, CollisionWorldConstPtr world,
                           StateGeometryConstPtr geometry);
  /** \brief True if the motion from \p s1 to \p s2 is certified free of rigid obstacles and
      \p s2 is valid (s1 is assumed valid, as OMPL does, but its clearance is checked too). */
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  /** \brief As above; when false, \p lastValid gets the fraction t up to which the motion is
      certified to keep at least lastValidClearance() from the obstacles (0 if s1's clearance
      is too small; where s2 fails another validity test, the last walked state's) and, unless
      lastValid.first is null, that state. */
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;
  /** \brief Bound on the distance any point of the robot moves over the whole motion s1 ->
      s2 (the L of the class comment). */
  double motionBound(const ompl::base::State* s1, const ompl::base::State* s2) const;
  /** \brief Lever arm of rotations: the robot's bounding radius, or 0 if the space's
      rotations leave its shape unchanged. */
  double rotationLever() const { return lever_; }
  /** \brief Clearance in m at or below which a walked state stops the walk (> 0). */
  double minClearance() const { return minClearance_; }
  /** \brief Set minClearance(); throws PlanningError unless \p c > 0 and finite. */
  void setMinClearance(double c);
  /** \brief Distance the last valid state of a refused motion keeps from the obstacles: the
      larger of 2 minClearance() and 0.1 mm (Bullet's single-precision contact test may report
      contact closer than about 1e-5 m). */
  double lastValidClearance() const { return std::max(2 * minClearance_, 1e-4); }
  /** \brief Most states walked per motion before it is refused. */
  unsigned maxSteps() const { return maxSteps_; }
  /** \brief Set maxSteps(); throws PlanningError for 0. */
  void setMaxSteps(unsigned n);
  /** \brief Clearance queries of the last checkMotion call in this thread (for tests and
      benchmarks). */
  static unsigned lastSteps();

 private:
  /** Walk s1 -> s2; true if it reached t = 1; \p lastT gets the fraction up to which the
      motion keeps lastValidClearance(), \p walkedT the last walked state's. */
  bool walk(const ompl::base::State* s1, const ompl::base::State* s2, double& lastT,
            double& walkedT) const;
  void count(bool valid) const;

  CollisionWorldConstPtr world_;
  StateGeometryConstPtr geometry_;
  double lever_ = 0;
  double minClearance_ = kDefaultMinClearance;
  unsigned maxSteps_ = kDefaultMaxSteps;
  mutable std::mutex countMutex_;
};

/** \brief Shared pointer to a clearance motion validator. */
using ClearanceMotionValidatorPtr = std::shared_ptr<ClearanceMotionValidator>;

}  // namespace ompl_deform::planning
