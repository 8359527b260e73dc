#include "ompl_deform/navigation/GridValidityChecker.h"

#include <ompl/base/SpaceInformation.h>

#include "ompl_deform/navigation/NavigationError.h"

namespace ompl_deform::navigation {

GridValidityChecker::GridValidityChecker(const ompl::base::SpaceInformationPtr& si,
                                         OccupancyGridConstPtr grid)
    : ompl::base::StateValidityChecker(si), grid_(std::move(grid)) {
  if (!grid_) throw NavigationError("GridValidityChecker: no grid");
  try {
    geometry_ = std::make_shared<planning::StateGeometry>(si->getStateSpace().get());
  } catch (const std::exception& e) {
    throw NavigationError(std::string("GridValidityChecker: ") + e.what());
  }
  if (geometry_->dimension() != 2)
    throw NavigationError("GridValidityChecker: R^2 or SE(2) states only");
  distance_ = grid_->distanceToObstacles();
  specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::APPROXIMATE;
}

bool GridValidityChecker::isValid(const ompl::base::State* state) const {
  return grid_->isFreeAt(geometry_->position(state).head<2>());
}

double GridValidityChecker::clearance(const ompl::base::State* state) const {
  long ix = 0, iy = 0;
  if (!grid_->cellOf(geometry_->position(state).head<2>(), ix, iy)) return 0;
  return distance_[grid_->index(static_cast<unsigned>(ix), static_cast<unsigned>(iy))];
}

}  // namespace ompl_deform::navigation
