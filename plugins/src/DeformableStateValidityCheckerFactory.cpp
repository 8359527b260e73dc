#include "DeformableStateValidityCheckerFactory.h"

#include <ompl_deform/planning/ClearanceMotionValidator.h>
#include <ompl_deform/planning/CollisionWorld.h>
#include <ompl_deform/planning/DeformableStateValidityChecker.h>

#include "SceneObjective.h"
#include "ompl_deform_plugins/PluginError.h"

namespace odp = ompl_deform::planning;

namespace ompl_deform_plugins {

ompl::base::StateValidityCheckerPtr DeformableStateValidityCheckerFactory::create(
    const ompl::base::SpaceInformationPtr& si, const ParameterMap& params) const {
  ParameterReader reader(params, "DeformableStateValidityChecker");
  const odp::Scene scene = loadScene(reader);
  const std::string backend = reader.string("collision", "bullet");
  const std::string motion = reader.string("motion_validator", "clearance");
  reader.rejectUnused("scene, collision, motion_validator");
  if (motion != "clearance" && motion != "discrete")
    throw PluginError(
        "DeformableStateValidityChecker: parameter 'motion_validator' must be "
        "clearance or discrete, got '" +
        motion + "'");
  const odp::CollisionWorldConstPtr world = odp::makeCollisionWorld(scene, backend);
  auto checker =
      std::make_shared<odp::DeformableStateValidityChecker>(si, world, scene.planeHeight);
  if (motion == "clearance")
    si->setMotionValidator(
        std::make_shared<odp::ClearanceMotionValidator>(si, world, checker->geometry()));
  return checker;
}

}  // namespace ompl_deform_plugins
