#include "ompl_deform/navigation/NavigationSetup.h"

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

#include <sstream>

#include "ompl_deform/navigation/GridValidityChecker.h"
#include "ompl_deform/navigation/NavigationError.h"
#include "ompl_deform/planning/GpDeformationCost.h"
#include "ompl_deform/planning/PlanningError.h"

namespace ob = ompl::base;

namespace ompl_deform::navigation {
namespace {

std::string point(const Eigen::Vector2d& p) {
  std::ostringstream s;
  s << "[" << p.x() << ", " << p.y() << "]";
  return s.str();
}

}  // namespace

NavigationSetup::NavigationSetup(const planning::Scene& scene, double alpha, unsigned connectivity)
    : scene_(scene) {
  const std::string& file = scene_.source;
  if (scene_.map.empty()) throw NavigationError(file + ": missing field 'map' (a map_server map)");
  if (scene_.dimension != 2) throw NavigationError(file + ": 'dimension' must be 2 with a map");
  if (scene_.robot.kind == planning::RobotKind::RigidBody)
    throw NavigationError(file + ": 'robot.type' must be point, sphere or disc with a map");
  if (!scene_.obstacles.empty())
    throw NavigationError(file + ": 'obstacles' must be empty with a map (the map is the " +
                          "static world)");
  map_ = std::make_shared<OccupancyGrid>(OccupancyGrid::read(scene_.map));
  inflated_ = std::make_shared<OccupancyGrid>(map_->inflated(scene_.robot.radius));
  for (std::size_t i = 0; i < scene_.deformables.size(); ++i) {
    const auto& d = scene_.deformables[i];
    const std::string field = "deformables[" + std::to_string(i) + "]";
    long ix = 0, iy = 0;
    if (!map_->cellOf(d.pose.translation().head<2>(), ix, iy))
      throw NavigationError(file + ": '" + field + ".position' " +
                            point(d.pose.translation().head<2>()) + " lies outside the map '" +
                            scene_.map + "'");
    if (d.modelFile.empty())
      throw NavigationError(file + ": '" + field + ".model' is required with a map");
  }
  space_ = std::make_shared<planning::SceneSpace>(scene_);
  const std::pair<const char*, const std::vector<double>*> queries[] = {{"start", &scene_.start},
                                                                        {"goal", &scene_.goal}};
  for (const auto& [field, values] : queries) {
    const Eigen::Vector2d p((*values)[0], (*values)[1]);
    long ix = 0, iy = 0;
    if (!map_->cellOf(p, ix, iy))
      throw NavigationError(file + ": '" + field + "' " + point(p) + " lies outside the map '" +
                            scene_.map + "'");
    if (!inflated_->isFree(ix, iy))
      throw NavigationError(file + ": '" + field + "' " + point(p) + " lies in cell (" +
                            std::to_string(ix) + ", " + std::to_string(iy) +
                            "), which is occupied or unknown in the map or within the robot " +
                            "radius of an occupied cell");
  }
  for (const auto& d : scene_.deformables) {
    try {
      costs_.push_back(planning::GpDeformationCost::read(d.modelFile, d.name, d.pose));
    } catch (const std::exception& e) {
      throw NavigationError(file + ": deformable '" + d.name + "': " + e.what());
    }
    if (costs_.back()->dimension() != 2)
      throw NavigationError(file + ": deformable '" + d.name + "': '" + d.modelFile +
                            "' is not a 2D model");
  }
  connectivity_ = connectivity;
  setup_ = build(map_, inflated_, space_->start(), alpha, &planner_);
  objective_ = std::dynamic_pointer_cast<planning::DeformationCostObjective>(
      setup_->getOptimizationObjective());
}

ompl::geometric::SimpleSetupPtr NavigationSetup::build(const OccupancyGridConstPtr& map,
                                                       const OccupancyGridConstPtr& inflated,
                                                       const ob::ScopedState<>& start, double alpha,
                                                       GridPlannerPtr* planner) const {
  auto setup = std::make_shared<ompl::geometric::SimpleSetup>(space_->space());
  const ob::SpaceInformationPtr& si = setup->getSpaceInformation();
  setup->setStateValidityChecker(std::make_shared<GridValidityChecker>(si, inflated));
  // Motions between neighboring cells are checked at a quarter cell.
  si->setStateValidityCheckingResolution(map->resolution() / 4 /
                                         space_->space()->getMaximumExtent());
  if (!costs_.empty()) {
    auto objective =
        std::make_shared<planning::DeformationCostObjective>(si, costs_, alpha, space_->geometry());
    for (std::size_t i = 0; i < costs_.size(); ++i)
      objective->setObjectWeight(i, scene_.deformables[i].costWeight);
    setup->setOptimizationObjective(objective);
  } else {
    setup->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
  }
  setup->setStartAndGoalStates(start, space_->goal(), scene_.goalTolerance);
  auto gp = std::make_shared<GridPlanner>(si, map, scene_.robot.radius);
  gp->setConnectivity(connectivity_);
  setup->setPlanner(gp);
  if (planner) *planner = gp;
  return setup;
}

ompl::geometric::SimpleSetupPtr NavigationSetup::makeSetup(OccupancyGridConstPtr map,
                                                           const Eigen::Vector3d& start,
                                                           double alpha,
                                                           GridPlannerPtr* planner) const {
  if (!map) throw NavigationError("navigation setup: null map");
  auto inflated = std::make_shared<const OccupancyGrid>(map->inflated(scene_.robot.radius));
  ob::ScopedState<> s(space_->space());
  space_->geometry()->setPosition(s.get(), {start.x(), start.y(), scene_.planeHeight}, start.z());
  return build(map, inflated, s, alpha, planner);
}

std::shared_ptr<NavigationSetup> NavigationSetup::read(const std::string& path, double alpha,
                                                       unsigned connectivity) {
  planning::Scene scene;
  try {
    scene = planning::Scene::read(path);
  } catch (const planning::PlanningError& e) {
    throw NavigationError(e.what());
  }
  return std::make_shared<NavigationSetup>(scene, alpha, connectivity);
}

}  // namespace ompl_deform::navigation
