#pragma once
#include <ompl/base/SpaceInformation.h>
#include <string>

#include <ompl_deform/planning/DeformationCostObjective.h>
#include <ompl_deform/planning/Scene.h>

#include "ompl_deform_plugins/ParameterMap.h"

namespace ompl_deform_plugins {

/** \brief Reads `scene` (a scene file), `alpha` and `risk_factor` from \p reader and builds
    the deformation objective of the scene's deformables over \p si (errors name \p reader's
    owner and the scene). */
ompl_deform::planning::DeformationCostObjectivePtr sceneObjective(
    const ompl::base::SpaceInformationPtr& si, ParameterReader& reader);

/** \brief The scene file of parameter `scene`, with errors naming \p owner. */
ompl_deform::planning::Scene loadScene(ParameterReader& reader);

}  // namespace ompl_deform_plugins
