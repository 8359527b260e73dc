#include "ompl_deform/planning/SceneSetup.h"

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

#include "ompl_deform/cost/DataSetGenerator.h"
#include "ompl_deform/cost/ObjectLibrary.h"
#include "ompl_deform/planning/ClearanceMotionValidator.h"
#include "ompl_deform/planning/DeformableStateValidityChecker.h"
#include "ompl_deform/planning/PlannerFactory.h"
#include "ompl_deform/planning/PlanningError.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_deform::planning {

std::string viewName(PlanningView view) {
  switch (view) {
    case PlanningView::Aware:
      return "aware";
    case PlanningView::Ignore:
      return "ignore";
    case PlanningView::Rigid:
      return "rigid";
    case PlanningView::Online:
      return "online";
  }
  return "aware";
}

PlanningView viewFromName(const std::string& name) {
  for (PlanningView v :
       {PlanningView::Aware, PlanningView::Ignore, PlanningView::Rigid, PlanningView::Online})
    if (viewName(v) == name) return v;
  throw PlanningError("unknown view '" + name + "' (known: aware, ignore, rigid, online)");
}

cost::RobotShape SceneSetup::simulationRobot(const Scene& scene,
                                             const cost::DeformableObject& object) {
  const double r = std::max(scene.robot.radius, CollisionWorld::kPointRadius);
  if (scene.dimension == 2) {
    const auto [lo, hi] = object.mesh.bounds();
    return cost::RobotShape::cylinder(r, lo.z() - r, hi.z() + r);
  }
  if (scene.robot.kind == RobotKind::RigidBody)
    return cost::RobotShape::box(scene.robot.boxSize / 2);
  return cost::RobotShape::sphere(r);
}

cost::DeformableObjectConstPtr SceneSetup::readObject(const Scene& scene,
                                                      const DeformableInstance& d) {
  if (cost::ObjectLibrary::has(d.object))
    return std::make_shared<const cost::DeformableObject>(cost::ObjectLibrary::make(d.object));
  throw PlanningError(scene.source + ": deformable '" + d.name + "': object '" + d.object +
                      "' is not a built-in object; mesh files need a material: train the model "
                      "with `ompl-deform generate` and use a built-in object for simulation");
}

std::vector<DeformationCostFunctionPtr> SceneSetup::readPredictors(const Scene& scene) {
  std::vector<DeformationCostFunctionPtr> predictors;
  for (const auto& d : scene.deformables) {
    if (d.modelFile.empty()) continue;
    try {
      predictors.push_back(GpDeformationCost::read(scene.resolve(d.modelFile), d.name, d.pose));
      if (predictors.back()->dimension() != scene.dimension)
        throw PlanningError("model file '" + d.modelFile + "' is a dim " +
                            std::to_string(predictors.back()->dimension()) +
                            " model, the scene has dimension " + std::to_string(scene.dimension));
    } catch (const std::exception& e) {
      throw PlanningError(scene.source + ": deformable '" + d.name + "': " + e.what());
    }
  }
  return predictors;
}

DeformationCostObjectivePtr SceneSetup::makeObjective(
    const ob::SpaceInformationPtr& si, const Scene& scene,
    const std::vector<DeformationCostFunctionPtr>& costs, double alpha, double riskFactor,
    const RobotGeometryConstPtr& geometry) {
  if (costs.size() != scene.deformables.size())
    throw PlanningError(scene.source + ": " + std::to_string(costs.size()) +
                        " cost functions for " + std::to_string(scene.deformables.size()) +
                        " deformables");
  auto objective = std::make_shared<DeformationCostObjective>(si, costs, alpha, geometry);
  objective->setRiskFactor(riskFactor);
  for (std::size_t i = 0; i < scene.deformables.size(); ++i)
    objective->setObjectWeight(i, scene.deformables[i].costWeight);
  return objective;
}

SceneSetup::SceneSetup(const Scene& scene, const SetupOptions& options)
    : SceneSetup(scene, options, nullptr) {}

SceneSetup::SceneSetup(const Scene& scene, const SetupOptions& options, SceneRobotConstPtr robot)
    : scene_(scene), options_(options) {
  if (!scene_.map.empty())
    throw PlanningError(scene_.source + ": the scene names a map ('" + scene_.map +
                        "'): plan it on the grid with `ompl-deform navigate-plan`");
  const bool urdf = scene_.robot.kind == RobotKind::Urdf;
  if (urdf != (robot != nullptr))
    throw PlanningError(scene_.source + (urdf ? ": a urdf robot needs its arm::ArmSceneRobot"
                                              : ": an external robot needs a urdf scene"));
  space_ =
      robot ? std::make_shared<SceneSpace>(scene_, robot) : std::make_shared<SceneSpace>(scene_);
  setup_ = std::make_shared<og::SimpleSetup>(space_->space());
  const ob::SpaceInformationPtr& si = setup_->getSpaceInformation();

  const Scene collisionScene = options_.view == PlanningView::Rigid ? scene_.rigidView() : scene_;
  si->setStateValidityCheckingResolution(options_.validityResolution);
  if (robot) {
    robot->attachCollisionChecking(si, collisionScene, options_.collision);
  } else {
    world_ = makeCollisionWorld(collisionScene, options_.collision);
    setup_->setStateValidityChecker(
        std::make_shared<DeformableStateValidityChecker>(si, world_, space_->geometry()));
    si->setMotionValidator(
        std::make_shared<ClearanceMotionValidator>(si, world_, space_->geometry()));
  }

  predictors_ = readPredictors(scene_);

  ob::OptimizationObjectivePtr objective;
  if (options_.view == PlanningView::Aware || options_.view == PlanningView::Online) {
    std::vector<DeformationCostFunctionPtr> costs;
    if (options_.view == PlanningView::Aware) {
      if (predictors_.size() != scene_.deformables.size())
        throw PlanningError(scene_.source +
                            ": the aware view needs a model file for every deformable");
      costs = predictors_;
    } else {
      for (const auto& s : simulators()) costs.push_back(s);
    }
    deformation_ = makeObjective(si, scene_, costs, options_.alpha, options_.riskFactor,
                                 space_->robotGeometry());
    if (robot) deformation_->setEdgePieces(robot->edgePieces());
    objective = deformation_;
  } else {
    objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  }
  setup_->setOptimizationObjective(objective);
  setup_->setStartAndGoalStates(space_->start(), space_->goal(), scene_.goalTolerance);
}

ob::PlannerPtr SceneSetup::setPlanner(const std::string& name,
                                      const std::map<std::string, std::string>& params) {
  ob::PlannerPtr planner = PlannerFactory::make(name, setup_->getSpaceInformation());
  PlannerFactory::setParams(*planner, params);
  setup_->setPlanner(planner);
  return planner;
}

const std::vector<SimulatedDeformationCostPtr>& SceneSetup::simulators() const {
  const std::lock_guard<std::mutex> lock(simulatorsMutex_);
  if (simulators_.empty() && !scene_.deformables.empty()) {
    std::vector<SimulatedDeformationCostPtr> sims;
    for (std::size_t i = 0; i < scene_.deformables.size(); ++i) {
      const auto& d = scene_.deformables[i];
      const auto object = readObject(scene_, d);
      const cost::RobotShape robot = simulationRobot(scene_, *object);
      const auto* gpCost = i < predictors_.size()
                               ? dynamic_cast<const GpDeformationCost*>(predictors_[i].get())
                               : nullptr;
      if (gpCost != nullptr) {
        sims.push_back(SimulatedDeformationCost::forModel(gpCost->model(), object, robot,
                                                          options_.contact, d.name, d.pose));
      } else {
        const double radius =
            cost::DataSetGenerator::defaultRadius(*object, robot, scene_.dimension);
        sims.push_back(SimulatedDeformationCost::create(object, robot, options_.contact,
                                                        scene_.dimension, radius, d.name, d.pose));
      }
    }
    simulators_ = std::move(sims);
  }
  return simulators_;
}

DeformationPathSimplifierPtr SceneSetup::simplifier() const {
  return std::make_shared<DeformationPathSimplifier>(setup_->getSpaceInformation(),
                                                     setup_->getOptimizationObjective());
}

bool SceneSetup::simplifySolution(double maxTime) {
  const ob::ProblemDefinitionPtr& pdef = setup_->getProblemDefinition();
  if (!pdef->hasSolution()) return false;
  auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  return simplifier()->simplify(*path, maxTime);
}

PathEvaluator SceneSetup::evaluator(bool simulate) const {
  std::vector<DeformationCostFunctionPtr> objects = predictors_;
  std::vector<SimulatedDeformationCostPtr> sims;
  if (simulate && predictors_.size() == scene_.deformables.size()) sims = simulators();
  PathPricing pricing;
  if (predictors_.size() == scene_.deformables.size())
    for (const auto& d : scene_.deformables) pricing.weights.push_back(d.costWeight);
  pricing.riskFactor = options_.riskFactor;
  if (space_->robot()) pricing.edgePieces = space_->robot()->edgePieces();
  return PathEvaluator(space_->robotGeometry(), objects, sims, pricing);
}

}  // namespace ompl_deform::planning
