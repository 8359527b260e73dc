#pragma once
#include <ompl/base/StateValidityChecker.h>
#include <memory>

#include "ompl_deform_plugins/ParameterMap.h"

namespace ompl_deform_plugins {

/** \brief Base class of state validity checker plugins (pluginlib base class
    "ompl_deform_plugins::ValidityCheckerFactory"). */
class ValidityCheckerFactory {
 public:
  virtual ~ValidityCheckerFactory() = default;
  /** \brief A new checker over \p si configured by \p params (it may also install a motion
      validator on \p si); throws PluginError for missing, unknown or invalid parameters. */
  virtual ompl::base::StateValidityCheckerPtr create(const ompl::base::SpaceInformationPtr& si,
                                                     const ParameterMap& params) const = 0;
};

/** \brief Shared pointer to a validity checker factory. */
using ValidityCheckerFactoryPtr = std::shared_ptr<ValidityCheckerFactory>;

}  // namespace ompl_deform_plugins
