#pragma once
#include "ompl_deform_plugins/ValidityCheckerFactory.h"

namespace ompl_deform_plugins {

/** \brief Validity checker plugin "ompl_deform_plugins/DeformableStateValidityChecker": the
    rigid obstacles of a scene file (deformables are passable). Parameters: scene, collision
    (bullet or fcl, default bullet), motion_validator (clearance, the default, installs a
    ClearanceMotionValidator over the same obstacles on si; discrete leaves si's). */
class DeformableStateValidityCheckerFactory : public ValidityCheckerFactory {
 public:
  /** \brief The checker of params["scene"]; unknown parameters are a PluginError. */
  ompl::base::StateValidityCheckerPtr create(const ompl::base::SpaceInformationPtr& si,
                                             const ParameterMap& params) const override;
};

}  // namespace ompl_deform_plugins
