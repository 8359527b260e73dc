#pragma once
#include <ompl/geometric/SimpleSetup.h>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "ompl_deform/cost/ContactSimulator.h"
#include "ompl_deform/planning/CollisionWorld.h"
#include "ompl_deform/planning/DeformationCostObjective.h"
#include "ompl_deform/planning/DeformationPathSimplifier.h"
#include "ompl_deform/planning/GpDeformationCost.h"
#include "ompl_deform/planning/PathEvaluator.h"
#include "ompl_deform/planning/Scene.h"
#include "ompl_deform/planning/SceneSpace.h"

namespace ompl_deform::planning {

/** \brief How a planner sees the deformable objects (the thesis's planner and its baselines).
 */
enum class PlanningView {
  Aware,   ///< C_free + C_def valid, GP deformation costs (Eq. 6.1): ours
  Ignore,  ///< deformables invisible: shortest path
  Rigid,   ///< deformables are rigid obstacles: fails when they block the way
  Online   ///< as Aware with costs simulated at query time: the accuracy reference
};

/** \brief Name of \p view: aware, ignore, rigid, online. */
std::string viewName(PlanningView view);
/** \brief View of name \p name; throws PlanningError listing the names. */
PlanningView viewFromName(const std::string& name);

/** \brief Options of a SceneSetup. */
struct SetupOptions {
  /** \brief The view of the deformables. */
  PlanningView view = PlanningView::Aware;
  /** \brief Rigid collision backend: bullet or fcl. */
  std::string collision = "bullet";
  /** \brief alpha of Eq. 6.1 (Aware, Online). */
  double alpha = 0.5;
  /** \brief k of mean + k stddev (Aware). */
  double riskFactor = 0;
  /** \brief OMPL state validity checking resolution, as a fraction of the space's extent
      (OMPL subdivides paths with it, e.g. PathGeometric::interpolate; motions are checked by
      a ClearanceMotionValidator, which needs no resolution). */
  double validityResolution = 0.005;
  /** \brief Contact simulation settings of the Online view and of simulated path costs. */
  cost::ContactSettings contact;
};

/** \brief Builds an OMPL SimpleSetup for a scene and a view: the robot's state space with the
    scene's bounds, a DeformableStateValidityChecker over the rigid obstacles (plus, for the
    Rigid view, the deformables as meshes) with a ClearanceMotionValidator over the same
    obstacles (no motion penetrates them at any resolution), the objective (DeformationCostObjective
   with GP costs for Aware, simulated costs for Online; path length for Ignore and Rigid), start and
    goal. It also keeps the GP predictors and the contact simulators of all deformables, so that
    every plan, from any view, can be costed as predicted and as simulated (evaluator()). */
class SceneSetup {
 public:
  /** \brief Setup of \p scene under \p options; loads every deformable's model file (errors
      name the scene and instance). */
  SceneSetup(const Scene& scene, const SetupOptions& options);
  /** \brief As above with the externally defined robot \p robot (required for, and only
      used with, a `robot: {type: urdf}` scene): its space, geometry and collision checking;
      the objective costs its body points by Eq. 6.3 with robot->edgePieces() pieces. */
  SceneSetup(const Scene& scene, const SetupOptions& options, SceneRobotConstPtr robot);
  /** \brief The OMPL setup (set a planner on it, or use setPlanner). */
  const ompl::geometric::SimpleSetupPtr& simpleSetup() const { return setup_; }
  /** \brief Use planner \p name (PlannerFactory) with parameters \p params. */
  ompl::base::PlannerPtr setPlanner(const std::string& name,
                                    const std::map<std::string, std::string>& params = {});
  /** \brief The scene. */
  const Scene& scene() const { return scene_; }
  /** \brief The options. */
  const SetupOptions& options() const { return options_; }
  /** \brief The state space and start/goal. */
  const SceneSpace& space() const { return *space_; }
  /** \brief The deformation objective (Aware, Online), else nullptr. */
  const DeformationCostObjectivePtr& deformationObjective() const { return deformation_; }
  /** \brief GP predictors, one per deformable with a model file. */
  const std::vector<DeformationCostFunctionPtr>& predictors() const { return predictors_; }
  /** \brief Contact simulators, one per deformable (built on first use; thread safe). */
  const std::vector<SimulatedDeformationCostPtr>& simulators() const;
  /** \brief A new simplifier for the setup's objective: use it instead of
      simpleSetup()->simplifySolution(), whose og::PathSimplifier accepts every valid shortcut
      and so undoes deformation-aware detours. */
  DeformationPathSimplifierPtr simplifier() const;
  /** \brief Simplify the solution path of simpleSetup() in place with simplifier() for at
      most \p maxTime s; returns true if its cost improved (false without a solution). */
  bool simplifySolution(double maxTime = 1.0);
  /** \brief Evaluator of paths with the GP predictors and (if \p simulate) the simulators,
      pricing deformation with the scene's cost weights and the options' risk factor. */
  PathEvaluator evaluator(bool simulate = true) const;
  /** \brief Simulation robot of the scene's robot for \p object: a vertical cylinder over the
      object's height in dimension 2 (as DataSetGenerator::defaultRobot), else a sphere or
      box. */
  static cost::RobotShape simulationRobot(const Scene& scene, const cost::DeformableObject& object);
  /** \brief GP predictors of the deformables of \p scene that have a model file, in scene
      order (errors name the scene, instance and file). */
  static std::vector<DeformationCostFunctionPtr> readPredictors(const Scene& scene);
  /** \brief Deformation objective over \p si with \p costs (one per deformable of \p scene,
      else PlanningError), \p alpha, \p riskFactor and the scene's cost weights; \p geometry
      as in DeformationCostObjective. */
  static DeformationCostObjectivePtr makeObjective(
      const ompl::base::SpaceInformationPtr& si, const Scene& scene,
      const std::vector<DeformationCostFunctionPtr>& costs, double alpha, double riskFactor,
      const RobotGeometryConstPtr& geometry = nullptr);
  /** \brief Deformable object of instance \p d (ObjectLibrary name or mesh file). */
  static cost::DeformableObjectConstPtr readObject(const Scene& scene, const DeformableInstance& d);

 private:
  Scene scene_;
  SetupOptions options_;
  std::shared_ptr<SceneSpace> space_;
  ompl::geometric::SimpleSetupPtr setup_;
  CollisionWorldConstPtr world_;
  std::vector<DeformationCostFunctionPtr> predictors_;
  mutable std::mutex simulatorsMutex_;
  mutable std::vector<SimulatedDeformationCostPtr> simulators_;
  DeformationCostObjectivePtr deformation_;
};

/** \brief Shared pointer to a scene setup. */
using SceneSetupPtr = std::shared_ptr<SceneSetup>;

}  // namespace ompl_deform::planning
