#include "ompl_deform/planning/ClearanceMotionValidator.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "ompl_deform/planning/PlanningError.h"

namespace ob = ompl::base;

namespace ompl_deform::planning {
namespace {

thread_local unsigned tlsSteps = 0;

/** Rotation angle in [0, pi] between two orientations (atan2-based: accurate near 0). */
double rotationAngle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::Quaterniond(a).angularDistance(Eigen::Quaterniond(b));
}

/** OMPL's SO(3) interpolation keeps the first orientation for rotations below
    2 acos(1 - 1e-9) (MAX_QUATERNION_NORM_ERROR), about 9e-5 rad. */
constexpr double kSo3CopyAngle = 1e-4;

}  // namespace

ClearanceMotionValidator::ClearanceMotionValidator(const ob::SpaceInformationPtr& si,
                                                   CollisionWorldConstPtr world,
                                                   StateGeometryConstPtr geometry)
    : ob::MotionValidator(si), world_(std::move(world)), geometry_(std::move(geometry)) {
  if (!si) throw PlanningError("ClearanceMotionValidator: null space information");
  if (!world_) throw PlanningError("ClearanceMotionValidator: null collision world");
  if (!geometry_) throw PlanningError("ClearanceMotionValidator: null state geometry");
  const CollisionWorld::RobotShape& shape = world_->robot();
  using Kind = CollisionWorld::RobotShape::Kind;
  const bool invariant =
      shape.kind == Kind::Sphere ||
      (shape.kind == Kind::Cylinder && geometry_->kind() != SpaceKind::SE3);  // yaw about its axis
  lever_ = invariant ? 0.0 : CollisionWorld::boundingRadius(shape);
}

void ClearanceMotionValidator::setMinClearance(double c) {
  if (!(c > 0) || !std::isfinite(c))
    throw PlanningError(
        "ClearanceMotionValidator: min clearance must be positive and finite, got " +
        std::to_string(c));
  minClearance_ = c;
}

void ClearanceMotionValidator::setMaxSteps(unsigned n) {
  if (n == 0) throw PlanningError("ClearanceMotionValidator: max steps must be positive");
  maxSteps_ = n;
}

unsigned ClearanceMotionValidator::lastSteps() { return tlsSteps; }

double ClearanceMotionValidator::motionBound(const ob::State* s1, const ob::State* s2) const {
  const Eigen::Isometry3d a = geometry_->pose(s1), b = geometry_->pose(s2);
  double bound = (b.translation() - a.translation()).norm();
  if (lever_ > 0) bound += lever_ * rotationAngle(a.linear(), b.linear());
  return bound * (1 + 1e-9) + 1e-12;  // covers the rounding of the pose computations
}

bool ClearanceMotionValidator::walk(const ob::State* s1, const ob::State* s2, double& lastT,
                                    double& walkedT) const {
  const double bound = motionBound(s1, s2);
  // Where OMPL's interpolation keeps s1's orientation, the walked poses are up to `slack` away
  // from the rotating motion they stand for.
  double slack = 0;
  if (lever_ > 0 && geometry_->kind() == SpaceKind::SE3) {
    const double angle = rotationAngle(geometry_->pose(s1).linear(), geometry_->pose(s2).linear());
    if (angle < kSo3CopyAngle) slack = lever_ * angle;
  }
  const ob::StateSpacePtr& space = si_->getStateSpace();
  ob::State* state = si_->allocState();
  lastT = walkedT = 0;
  double t = 0;
  bool ok = false;
  unsigned steps = 0;
  while (steps < maxSteps_) {
    if (t > 0) space->interpolate(s1, s2, t, state);
    const double c = world_->clearance(geometry_->pose(t > 0 ? state : s1)) - slack;
    ++steps;
    if (!(c > minClearance_)) break;
    walkedT = t;
    if (!(bound > 0)) {  // no point of the robot moves
      ok = true;
      break;
    }
    // Over [t, t + c / bound] no point of the robot moves farther than c: the motion up to
    // lastT keeps at least lastValidClearance().
    lastT = std::min(1.0, t + std::max(0.0, c - lastValidClearance()) / bound);
    if ((t += c / bound) >= 1) {
      ok = true;
      break;
    }
  }
  si_->freeState(state);
  tlsSteps = steps;
  return ok;
}

void ClearanceMotionValidator::count(bool valid) const {
  const std::lock_guard<std::mutex> lock(countMutex_);
  if (valid)
    ++valid_;
  else
    ++invalid_;
}

bool ClearanceMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  double lastT = 0, walkedT = 0;
  tlsSteps = 0;
  const bool ok = si_->isValid(s2) && walk(s1, s2, lastT, walkedT);
  count(ok);
  return ok;
}

bool ClearanceMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                           std::pair<ob::State*, double>& lastValid) const {
  double lastT = 0, walkedT = 0;
  const bool walked = walk(s1, s2, lastT, walkedT);
  const bool ok = walked && si_->isValid(s2);
  if (walked && !ok) lastT = walkedT;  // s2 fails a test other than the clearance
  if (!ok) {
    lastValid.second = lastT;
    if (lastValid.first != nullptr)
      si_->getStateSpace()->interpolate(s1, s2, lastT, lastValid.first);
  }
  count(ok);
  return ok;
}

}  // namespace ompl_deform::planning
