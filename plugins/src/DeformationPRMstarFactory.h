#pragma once
#include "ompl_deform_plugins/PlannerFactory.h"

namespace ompl_deform_plugins {

/** \brief Planner plugin "ompl_deform_plugins/DeformationPRMstar": a DeformationPlanner from
    allocateDeformationPlanner (parameters: scene, alpha, risk_factor, max_nearest_neighbors,
    threads, name). */
class DeformationPRMstarFactory : public PlannerFactory {
 public:
  /** \brief allocateDeformationPlanner(si, params["name"] or "DeformationPRMstar", rest). */
  ompl::base::PlannerPtr create(const ompl::base::SpaceInformationPtr& si,
                                const ParameterMap& params) const override;
};

}  // namespace ompl_deform_plugins
