// Shared helpers of the plugin tests: the curtain corridor scene and an OMPL setup over its
// space built from the planning module directly (not through the code under test).
#pragma once
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>

#include <memory>
#include <string>

#include <ompl_deform/planning/Scene.h>
#include <ompl_deform/planning/SceneSpace.h>

namespace ompl_deform_plugins::test {

/** The curtain corridor scene of the main demo. */
inline std::string corridorScene() {
  return std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos/scenes/curtain_corridor_2d.yaml";
}

/** A SimpleSetup over the corridor's space with its start and goal (no checker yet). */
inline ompl::geometric::SimpleSetupPtr corridorSetup() {
  const auto scene = ompl_deform::planning::Scene::read(corridorScene());
  const ompl_deform::planning::SceneSpace space(scene);
  auto ss = std::make_shared<ompl::geometric::SimpleSetup>(space.space());
  ss->setStartAndGoalStates(space.start(), space.goal(), scene.goalTolerance);
  return ss;
}

/** True if every state and every motion of \p path is valid for \p si. */
inline bool pathValid(const ompl::base::SpaceInformation& si,
                      const ompl::geometric::PathGeometric& path) {
  for (std::size_t i = 0; i < path.getStateCount(); ++i)
    if (!si.isValid(path.getState(i))) return false;
  for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    if (!si.checkMotion(path.getState(i), path.getState(i + 1))) return false;
  return true;
}

}  // namespace ompl_deform_plugins::test
