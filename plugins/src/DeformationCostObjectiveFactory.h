#pragma once
#include "ompl_deform_plugins/ObjectiveFactory.h"

namespace ompl_deform_plugins {

/** \brief Objective plugin "ompl_deform_plugins/DeformationCostObjective": thesis Eq. 6.1 over
    the deformables of a scene file (parameters: scene, alpha, risk_factor). */
class DeformationCostObjectiveFactory : public ObjectiveFactory {
 public:
  /** \brief The objective of params["scene"]; unknown parameters are a PluginError. */
  ompl::base::OptimizationObjectivePtr create(const ompl::base::SpaceInformationPtr& si,
                                              const ParameterMap& params) const override;
};

}  // namespace ompl_deform_plugins
