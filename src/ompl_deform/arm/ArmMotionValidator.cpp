#include "ompl_deform/arm/ArmMotionValidator.h"

#include <ompl/base/SpaceInformation.h>

#include <algorithm>
#include <cmath>

#include "ompl_deform/arm/ArmError.h"

namespace ob = ompl::base;

namespace ompl_deform::arm {

double ArmMotionValidator::sweepBound(const RobotModel& model) {
  // reach[j]: a bound of the distance from joint j's origin to any point of the links after it.
  const auto& joints = model.joints();
  double shapes = 0;  // farthest shape point from its link origin, over all links after joint j
  double chain = 0;   // sum of the joint offsets (and prismatic strokes) after joint j
  double sum = 0;
  for (int j = static_cast<int>(joints.size()) - 1; j >= 0; --j) {
    for (const CollisionShape& s : model.collisionShapes(j + 1))
      shapes = std::max(shapes, s.origin.translation().norm() + s.boundingRadius());
    const KinematicJoint& k = joints[j];
    const double lever = k.type == KinematicJoint::Type::Prismatic ? 1.0 : chain + shapes;
    if (k.variable >= 0) sum += lever * lever;
    chain += k.origin.translation().norm();
    if (k.type == KinematicJoint::Type::Prismatic)
      chain += std::max(std::abs(k.lower), std::abs(k.upper));
  }
  return std::sqrt(sum);
}

ArmMotionValidator::ArmMotionValidator(const ob::SpaceInformationPtr& si,
                                       std::shared_ptr<const ArmValidityChecker> inflated,
                                       unsigned minChecks)
    : ob::MotionValidator(si), checker_(std::move(inflated)), minChecks_(minChecks) {
  if (!checker_ || !(checker_->margin() > 0))
    throw ArmError("ArmMotionValidator: needs a checker with a positive margin");
  sweep_ = sweepBound(checker_->arm().model());
  step_ = sweep_ > 0 ? 2 * checker_->margin() / sweep_ : si->getMaximumExtent();
}

bool ArmMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  std::pair<ob::State*, double> unused(nullptr, 0.0);
  return checkMotion(s1, s2, unused);
}

bool ArmMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                     std::pair<ob::State*, double>& lastValid) const {
  const double d = si_->distance(s1, s2);
  const int n =
      std::max({1, static_cast<int>(std::ceil(d / step_)), static_cast<int>(minChecks_) - 1});
  ob::State* t = si_->allocState();
  bool ok = true;
  for (int k = 0; k <= n && ok; ++k) {
    const double f = static_cast<double>(k) / n;
    si_->getStateSpace()->interpolate(s1, s2, f, t);
    if (checker_->isValid(t)) {
      if (lastValid.first) si_->copyState(lastValid.first, t);
      lastValid.second = f;
    } else {
      ok = false;
      if (k == 0) lastValid.second = 0;
    }
  }
  si_->freeState(t);
  ok ? ++valid_ : ++invalid_;
  return ok;
}

}  // namespace ompl_deform::arm
