#pragma once
#include <ompl/geometric/PathGeometric.h>
#include <memory>
#include <string>
#include <vector>

#include "ompl_deform/arm/ArmGeometry.h"
#include "ompl_deform/planning/PathEvaluator.h"
#include "ompl_deform/planning/SceneSetup.h"

namespace ompl_deform::cli {

/** \brief A SceneSetup of \p scene: with its arm::ArmSceneRobot for a urdf scene. */
std::unique_ptr<planning::SceneSetup> makeSceneSetup(const planning::Scene& scene,
                                                     const planning::SetupOptions& options);

/** \brief The arm of \p setup, nullptr unless it plans a urdf scene. */
arm::ArmGeometryConstPtr armOf(const planning::SceneSetup& setup);

/** \brief Costs of \p path of \p setup (SceneSetup::evaluator(): Eq. 6.3 for arms), simulated
    too if \p simulate; if the simulation fails, the predicted costs alone and \p note (if
    given) says why. */
planning::PathCost pathCost(const planning::SceneSetup& setup,
                            const ompl::geometric::PathGeometric& path, bool simulate,
                            std::string* note = nullptr);

/** \brief Joint values along \p path, its segments cut into pieces of at most \p step of
    joint-space distance (both ends included). */
std::vector<std::vector<double>> denseConfigurations(const arm::ArmGeometry& arm,
                                                     const ompl::geometric::PathGeometric& path,
                                                     double step = 0.02);

}  // namespace ompl_deform::cli
