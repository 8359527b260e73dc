#include "ompl_deform/cli/ArmPlanReport.h"

#include <ompl/base/ScopedState.h>
#include <cmath>

#include "ompl_deform/arm/ArmSceneRobot.h"

namespace ob = ompl::base;

namespace ompl_deform::cli {

std::unique_ptr<planning::SceneSetup> makeSceneSetup(const planning::Scene& scene,
                                                     const planning::SetupOptions& options) {
  if (scene.robot.kind == planning::RobotKind::Urdf)
    return std::make_unique<planning::SceneSetup>(scene, options,
                                                  std::make_shared<arm::ArmSceneRobot>(scene));
  return std::make_unique<planning::SceneSetup>(scene, options);
}

arm::ArmGeometryConstPtr armOf(const planning::SceneSetup& setup) {
  const auto* robot = dynamic_cast<const arm::ArmSceneRobot*>(setup.space().robot().get());
  return robot ? robot->arm() : nullptr;
}

planning::PathCost pathCost(const planning::SceneSetup& setup,
                            const ompl::geometric::PathGeometric& path, bool simulate,
                            std::string* note) {
  if (!simulate) return setup.evaluator(false).evaluate(path);
  try {
    return setup.evaluator(true).evaluate(path);
  } catch (const std::exception& e) {
    if (note) *note = e.what();
    return setup.evaluator(false).evaluate(path);
  }
}

std::vector<std::vector<double>> denseConfigurations(const arm::ArmGeometry& arm,
                                                     const ompl::geometric::PathGeometric& path,
                                                     double step) {
  const ob::SpaceInformationPtr& si = path.getSpaceInformation();
  std::vector<std::vector<double>> out;
  std::vector<double> q(arm.model().numVariables());
  ob::ScopedState<> t(si->getStateSpace());
  auto add = [&](const ob::State* s) {
    arm.configuration(s, q.data());
    out.push_back(q);
  };
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    if (i > 0) {
      const ob::State *a = path.getState(i - 1), *b = path.getState(i);
      const int n = std::max(1, static_cast<int>(std::ceil(si->distance(a, b) / step)));
      for (int k = 1; k < n; ++k) {
        si->getStateSpace()->interpolate(a, b, static_cast<double>(k) / n, t.get());
        add(t.get());
      }
    }
    add(path.getState(i));
  }
  return out;
}

}  // namespace ompl_deform::cli
