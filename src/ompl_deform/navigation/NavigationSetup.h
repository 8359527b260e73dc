#pragma once
#include <ompl/geometric/SimpleSetup.h>

#include <memory>
#include <string>
#include <vector>

#include "ompl_deform/navigation/GridPlanner.h"
#include "ompl_deform/navigation/OccupancyGrid.h"
#include "ompl_deform/planning/DeformationCostObjective.h"
#include "ompl_deform/planning/Scene.h"
#include "ompl_deform/planning/SceneSpace.h"

namespace ompl_deform::navigation {

/** \brief A navigation scene (docs/navigation-scene.md): a planning scene file (dimension 2,
    a disc, sphere or point robot, no rigid obstacles) whose `map` key names a ROS map_server
    map, the static world, with the deformable objects placed on it. Builds the OMPL setup of
    the grid planner: the robot's R^2 / SE(2) space with the scene's bounds, a
    GridValidityChecker on the map inflated by the robot radius, the
    planning::DeformationCostObjective with the deformables' GP models and cost weights (or
    path length when there are none), start and goal, and a GridPlanner. */
class NavigationSetup {
 public:
  /** \brief Setup of \p scene (its `map` must be set) with \p alpha and grid
      \p connectivity (4 or 8). Errors (NavigationError) name the scene file and the field:
      no map, dimension 3, a rigid body robot, rigid obstacles, a deformable without a model
      or placed outside the map, a start or goal outside the free cells of the inflated
      map; map errors name the map file and field. */
  NavigationSetup(const planning::Scene& scene, double alpha = 0.5, unsigned connectivity = 4);
  /** \brief Setup of the scene file \p path. */
  static std::shared_ptr<NavigationSetup> read(const std::string& path, double alpha = 0.5,
                                               unsigned connectivity = 4);

  /** \brief The scene. */
  const planning::Scene& scene() const { return scene_; }
  /** \brief The map. */
  const OccupancyGridConstPtr& map() const { return map_; }
  /** \brief The map inflated by the robot radius. */
  const OccupancyGridConstPtr& inflatedMap() const { return inflated_; }
  /** \brief The state space, start and goal. */
  const planning::SceneSpace& space() const { return *space_; }
  /** \brief The OMPL setup (GridPlanner set). */
  const ompl::geometric::SimpleSetupPtr& simpleSetup() const { return setup_; }
  /** \brief The grid planner. */
  const GridPlannerPtr& planner() const { return planner_; }
  /** \brief The deformation objective (nullptr without deformables). */
  const planning::DeformationCostObjectivePtr& objective() const { return objective_; }
  /** \brief The deformables' GP cost functions, in scene order. */
  const std::vector<planning::DeformationCostFunctionPtr>& costs() const { return costs_; }
  /** \brief Robot radius in m (0 for a point robot). */
  double robotRadius() const { return scene_.robot.radius; }
  /** \brief A new OMPL setup like simpleSetup() but on \p map (e.g. the map with inserted
      obstacles, inflated here by the robot radius) from world (x, y, yaw) \p start to the
      scene's goal, with its own objective (alpha \p alpha, the scene's weights) and its own
      GridPlanner (returned in \p planner if not null) of this setup's connectivity. */
  ompl::geometric::SimpleSetupPtr makeSetup(OccupancyGridConstPtr map, const Eigen::Vector3d& start,
                                            double alpha, GridPlannerPtr* planner = nullptr) const;

 private:
  ompl::geometric::SimpleSetupPtr build(const OccupancyGridConstPtr& map,
                                        const OccupancyGridConstPtr& inflated,
                                        const ompl::base::ScopedState<>& start, double alpha,
                                        GridPlannerPtr* planner) const;
  planning::Scene scene_;
  OccupancyGridConstPtr map_, inflated_;
  std::shared_ptr<planning::SceneSpace> space_;
  ompl::geometric::SimpleSetupPtr setup_;
  unsigned connectivity_ = 4;
  GridPlannerPtr planner_;
  planning::DeformationCostObjectivePtr objective_;
  std::vector<planning::DeformationCostFunctionPtr> costs_;
};

/** \brief Shared pointer to a navigation setup. */
using NavigationSetupPtr = std::shared_ptr<NavigationSetup>;

}  // namespace ompl_deform::navigation
