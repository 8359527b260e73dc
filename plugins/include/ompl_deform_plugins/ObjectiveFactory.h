#pragma once
#include <ompl/base/OptimizationObjective.h>
#include <memory>

#include "ompl_deform_plugins/ParameterMap.h"

namespace ompl_deform_plugins {

/** \brief Base class of objective plugins (pluginlib base class
    "ompl_deform_plugins::ObjectiveFactory"): makes an optimisation objective over a given
    space information. */
class ObjectiveFactory {
 public:
  virtual ~ObjectiveFactory() = default;
  /** \brief A new objective over \p si configured by \p params; throws PluginError for
      missing, unknown or invalid parameters. */
  virtual ompl::base::OptimizationObjectivePtr create(const ompl::base::SpaceInformationPtr& si,
                                                      const ParameterMap& params) const = 0;
};

/** \brief Shared pointer to an objective factory. */
using ObjectiveFactoryPtr = std::shared_ptr<ObjectiveFactory>;

}  // namespace ompl_deform_plugins
