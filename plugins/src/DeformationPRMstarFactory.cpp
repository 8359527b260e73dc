#include "DeformationPRMstarFactory.h"

#include "ompl_deform_plugins/PlannerAllocator.h"

namespace ompl_deform_plugins {

ompl::base::PlannerPtr DeformationPRMstarFactory::create(const ompl::base::SpaceInformationPtr& si,
                                                         const ParameterMap& params) const {
  ParameterMap rest = params;
  const auto it = rest.find("name");
  const std::string name = it == rest.end() ? "DeformationPRMstar" : it->second;
  if (it != rest.end()) rest.erase(it);
  return allocateDeformationPlanner(si, name, rest);
}

}  // namespace ompl_deform_plugins
