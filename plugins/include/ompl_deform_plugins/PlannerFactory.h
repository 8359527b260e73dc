#pragma once
#include <ompl/base/Planner.h>
#include <memory>
#include <string>

#include "ompl_deform_plugins/ParameterMap.h"

namespace ompl_deform_plugins {

/** \brief Base class of planner plugins (pluginlib base class
    "ompl_deform_plugins::PlannerFactory"): makes a configured planner over a given space
    information. Plugins are default-constructible; all configuration is in the parameters. */
class PlannerFactory {
 public:
  virtual ~PlannerFactory() = default;
  /** \brief A new planner over \p si configured by \p params; throws PluginError (or the
      planning module's PlanningError) for missing, unknown or invalid parameters. */
  virtual ompl::base::PlannerPtr create(const ompl::base::SpaceInformationPtr& si,
                                        const ParameterMap& params) const = 0;
};

/** \brief Shared pointer to a planner factory. */
using PlannerFactoryPtr = std::shared_ptr<PlannerFactory>;

}  // namespace ompl_deform_plugins
