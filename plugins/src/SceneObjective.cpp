#include "SceneObjective.h"

#include <ompl_deform/planning/SceneSetup.h>
#include <ompl_deform/planning/StateGeometry.h>

#include "ompl_deform_plugins/PluginError.h"

namespace odp = ompl_deform::planning;

namespace ompl_deform_plugins {

odp::Scene loadScene(ParameterReader& reader) {
  const std::string path = reader.string("scene");
  try {
    return odp::Scene::read(path);
  } catch (const std::exception& e) {
    throw PluginError(std::string("parameter 'scene': ") + e.what());
  }
}

odp::DeformationCostObjectivePtr sceneObjective(const ompl::base::SpaceInformationPtr& si,
                                                ParameterReader& reader) {
  const odp::Scene scene = loadScene(reader);
  const double alpha = reader.number("alpha", 0.5, 0, 1);
  const double risk = reader.number("risk_factor", 0, 0, 1e6);
  auto geometry =
      std::make_shared<odp::StateGeometry>(si->getStateSpace().get(), scene.planeHeight);
  if (geometry->dimension() != scene.dimension)
    throw PluginError(scene.source + ": a dimension " + std::to_string(scene.dimension) +
                      " scene for a state space of dimension " +
                      std::to_string(geometry->dimension()));
  return odp::SceneSetup::makeObjective(si, scene, odp::SceneSetup::readPredictors(scene), alpha,
                                        risk, geometry);
}

}  // namespace ompl_deform_plugins
