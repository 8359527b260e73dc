#include "ompl_deform_plugins/PlannerAllocator.h"

#include <ompl_deform/planning/PlannerFactory.h>

#include "SceneObjective.h"
#include "ompl_deform_plugins/DeformationPlanner.h"
#include "ompl_deform_plugins/PluginError.h"

namespace ompl_deform_plugins {

ompl::base::PlannerPtr allocateDeformationPlanner(const ompl::base::SpaceInformationPtr& si,
                                                  const std::string& name,
                                                  const ParameterMap& config) {
  ParameterReader reader(config, "planner " + name);
  reader.has("type");  // MoveIt's planner type: the allocator is registered under it
  auto objective = sceneObjective(si, reader);
  auto planner = std::make_shared<DeformationPlanner>(si, objective);
  planner->setName(name);
  ParameterMap plannerParams = reader.unused();
  // alpha and risk_factor are also the planner's parameters: keep both in step.
  for (const char* key : {"alpha", "risk_factor"})
    if (config.count(key)) plannerParams[key] = config.at(key);
  try {
    ompl_deform::planning::PlannerFactory::setParams(*planner, plannerParams);
  } catch (const std::exception& e) {
    throw PluginError(std::string(e.what()) + "; the allocator also takes: scene, type");
  }
  return planner;
}

}  // namespace ompl_deform_plugins
