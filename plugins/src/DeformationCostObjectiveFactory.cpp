#include "DeformationCostObjectiveFactory.h"

#include "SceneObjective.h"

namespace ompl_deform_plugins {

ompl::base::OptimizationObjectivePtr DeformationCostObjectiveFactory::create(
    const ompl::base::SpaceInformationPtr& si, const ParameterMap& params) const {
  ParameterReader reader(params, "DeformationCostObjective");
  auto objective = sceneObjective(si, reader);
  reader.rejectUnused("scene, alpha, risk_factor");
  return objective;
}

}  // namespace ompl_deform_plugins
