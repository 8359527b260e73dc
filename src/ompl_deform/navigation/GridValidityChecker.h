#pragma once
#include <ompl/base/StateValidityChecker.h>

#include <memory>
#include <vector>

#include "ompl_deform/navigation/OccupancyGrid.h"
#include "ompl_deform/planning/StateGeometry.h"

namespace ompl_deform::navigation {

/** \brief Validity on a grid map for R^2 and SE(2) states: a state is valid iff its position
    lies in a Free cell of the (inflated) grid it is given. clearance() is the distance from
    the position to the nearest centre of a non-free cell (the map's distance transform at
    the position's cell). */
class GridValidityChecker : public ompl::base::StateValidityChecker {
 public:
  /** \brief Checker over \p si on \p grid (usually OccupancyGrid::inflated of the map);
      throws NavigationError for a null grid or a space that is not R^2 or SE(2). */
  GridValidityChecker(const ompl::base::SpaceInformationPtr& si, OccupancyGridConstPtr grid);
  /** \brief True iff the state's position lies in a Free cell. */
  bool isValid(const ompl::base::State* state) const override;
  /** \brief Distance in m to the nearest non-free cell centre (0 outside the map). */
  double clearance(const ompl::base::State* state) const override;
  /** \brief The grid. */
  const OccupancyGrid& grid() const { return *grid_; }

 private:
  OccupancyGridConstPtr grid_;
  planning::StateGeometryConstPtr geometry_;
  std::vector<double> distance_;
};

}  // namespace ompl_deform::navigation
