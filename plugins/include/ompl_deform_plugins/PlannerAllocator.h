#pragma once
#include <ompl/base/Planner.h>
#include <string>

#include "ompl_deform_plugins/ParameterMap.h"

namespace ompl_deform_plugins {

/** \brief MoveIt-shaped planner allocator: the signature of MoveIt's
    ompl_interface::ConfiguredPlannerAllocator, (si, new_name, spec), with spec.config_ (the
    planner's entry of ompl_planning.yaml as strings) passed as \p config. Returns a
    DeformationPlanner named \p name over \p si with the deformation objective of the scene
    file config["scene"] installed (its deformables' model files, poses and cost weights).
    Keys: scene (required), alpha, risk_factor, type (MoveIt's planner type, ignored), and the
    planner's own parameters (max_nearest_neighbors, threads). Any other key, a missing scene
    or a bad value is a PluginError naming the key and listing the known ones. */
ompl::base::PlannerPtr allocateDeformationPlanner(const ompl::base::SpaceInformationPtr& si,
                                                  const std::string& name,
                                                  const ParameterMap& config);

}  // namespace ompl_deform_plugins
