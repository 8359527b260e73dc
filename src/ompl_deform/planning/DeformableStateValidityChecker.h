#pragma once
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include <memory>

#include "ompl_deform/planning/CollisionWorld.h"
#include "ompl_deform/planning/StateGeometry.h"

namespace ompl_deform::planning {

/** \brief State validity for planning through deformable objects (thesis 6.1): a state is
    valid if it is within the space's bounds and the robot touches no rigid obstacle. States
    inside deformable objects (C_def) are valid; their cost is the optimisation objective's
    business. Thread safe (the collision world is). */
class DeformableStateValidityChecker : public ompl::base::StateValidityChecker {
 public:
  /** \brief Checker over \p si's space with rigid obstacles \p world and the state-to-pose map
      \p geometry; throws PlanningError for null arguments. */
  DeformableStateValidityChecker(const ompl::base::SpaceInformationPtr& si,
                                 CollisionWorldConstPtr world, StateGeometryConstPtr geometry);
  /** \brief As above with a StateGeometry of \p si's space at plane height \p planeHeight. */
  DeformableStateValidityChecker(const ompl::base::SpaceInformationPtr& si,
                                 CollisionWorldConstPtr world, double planeHeight = 0.0);
  /** \brief Within bounds and free of rigid obstacles. */
  bool isValid(const ompl::base::State* state) const override;
  /** \brief isValid(state), with \p dist set to clearance(state). */
  bool isValid(const ompl::base::State* state, double& dist) const override;
  /** \brief Distance to the nearest rigid obstacle (<= 0 when colliding, +infinity without
      obstacles); bounds are not considered. */
  double clearance(const ompl::base::State* state) const override;
  /** \brief The collision world. */
  const CollisionWorldConstPtr& world() const { return world_; }
  /** \brief The state-to-pose map. */
  const StateGeometryConstPtr& geometry() const { return geometry_; }

 private:
  CollisionWorldConstPtr world_;
  StateGeometryConstPtr geometry_;
};

/** \brief Shared pointer to a validity checker. */
using DeformableStateValidityCheckerPtr = std::shared_ptr<DeformableStateValidityChecker>;

}  // namespace ompl_deform::planning
