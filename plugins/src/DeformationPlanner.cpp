#include "ompl_deform_plugins/DeformationPlanner.h"

#include <ompl/base/ProblemDefinition.h>

#include "ompl_deform_plugins/PluginError.h"

namespace ompl_deform_plugins {

DeformationPlanner::DeformationPlanner(const ompl::base::SpaceInformationPtr& si,
                                       ompl_deform::planning::DeformationCostObjectivePtr objective)
    : DeformationPRMstar(si), objective_(std::move(objective)) {
  if (!objective_) throw PluginError("DeformationPlanner: null objective");
}

void DeformationPlanner::setProblemDefinition(const ompl::base::ProblemDefinitionPtr& pdef) {
  if (pdef && pdef->getOptimizationObjective() != objective_)
    pdef->setOptimizationObjective(objective_);
  DeformationPRMstar::setProblemDefinition(pdef);
}

}  // namespace ompl_deform_plugins
