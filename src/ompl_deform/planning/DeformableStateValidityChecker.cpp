#include "ompl_deform/planning/DeformableStateValidityChecker.h"

#include "ompl_deform/planning/PlanningError.h"

namespace ob = ompl::base;

namespace ompl_deform::planning {

DeformableStateValidityChecker::DeformableStateValidityChecker(const ob::SpaceInformationPtr& si,
                                                               CollisionWorldConstPtr world,
                                                               StateGeometryConstPtr geometry)
    : ob::StateValidityChecker(si), world_(std::move(world)), geometry_(std::move(geometry)) {
  if (!world_) throw PlanningError("DeformableStateValidityChecker: null collision world");
  if (!geometry_) throw PlanningError("DeformableStateValidityChecker: null state geometry");
  // Bullet's and FCL's GJK distances are exact up to solver tolerances.
  specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
  specs_.hasValidDirectionComputation = false;
}

DeformableStateValidityChecker::DeformableStateValidityChecker(const ob::SpaceInformationPtr& si,
                                                               CollisionWorldConstPtr world,
                                                               double planeHeight)
    : DeformableStateValidityChecker(si, std::move(world),
                                     std::make_shared<const StateGeometry>(
                                         si ? si->getStateSpace().get() : nullptr, planeHeight)) {}

bool DeformableStateValidityChecker::isValid(const ob::State* state) const {
  return si_->satisfiesBounds(state) && !world_->inCollision(geometry_->pose(state));
}

bool DeformableStateValidityChecker::isValid(const ob::State* state, double& dist) const {
  // CollisionWorld::clearance() is positive exactly when the robot is collision free.
  dist = clearance(state);
  return dist > 0 && si_->satisfiesBounds(state);
}

double DeformableStateValidityChecker::clearance(const ob::State* state) const {
  return world_->clearance(geometry_->pose(state));
}

}  // namespace ompl_deform::planning
