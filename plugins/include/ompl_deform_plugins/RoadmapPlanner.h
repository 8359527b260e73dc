#pragma once
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include <ompl_deform/planning/SceneSetup.h>

#include "ompl_deform_plugins/OccupancyGrid.h"

namespace ompl_deform_plugins {

/** \brief Options of a RoadmapPlanner. */
struct RoadmapPlannerOptions {
  /** \brief Scene file (rigid obstacles, deformables with model files, bounds, robot). */
  std::string scene;
  /** \brief Initial alpha of Eq. 6.1. */
  double alpha = 0.5;
  /** \brief Initial risk factor k (mean + k sd). */
  double riskFactor = 0;
  /** \brief Milestones of the roadmap built once at construction. */
  unsigned milestones = 1500;
  /** \brief Rigid collision backend: bullet or fcl. */
  std::string collision = "bullet";
  /** \brief Time limit in s of one query (the roadmap answers at once when connected). */
  double timeLimit = 5;
};

/** \brief Outcome of one RoadmapPlanner query. */
struct RoadmapPlan {
  /** \brief True if a collision-free path was found. */
  bool success = false;
  /** \brief Why not (bad request or no path), or a summary of the path. */
  std::string message;
  /** \brief World poses of the path's states (empty on failure). */
  std::vector<Eigen::Isometry3d> poses;
  /** \brief Predicted deformation of the path: the GP means summed over segments and objects,
      in J (Eq. 6.2). */
  double predictedDeformation = 0;
  /** \brief Length of the robot reference point's polyline in m. */
  double length = 0;
};

/** \brief The planner behind the ROS node, free of ROS: a deformation-aware SceneSetup whose
    DeformationPRMstar roadmap is built once, then answers queries between world poses; alpha
    and the risk factor change per query without rebuilding the roadmap (cached edge costs are
    re-combined). Bad requests (non-finite poses, poses outside the bounds, in collision, bad
    alpha or risk factor) give a failed RoadmapPlan with a message, never an exception. */
class RoadmapPlanner {
 public:
  /** \brief Load the scene and its models and build the roadmap; throws PlanningError or
      PluginError for a bad scene or options. */
  explicit RoadmapPlanner(const RoadmapPlannerOptions& options);
  /** \brief Path from \p start to \p goal (world poses; planar scenes use x, y and the yaw)
      under \p alpha and \p riskFactor. */
  RoadmapPlan plan(const Eigen::Isometry3d& start, const Eigen::Isometry3d& goal, double alpha,
                   double riskFactor);
  /** \brief Replace the map: the scene file's obstacles plus the occupied cells of \p grid
      (sceneWithGrid), and build a new roadmap on it. Throws PluginError for a bad grid and
      then keeps the current map and roadmap. */
  void setMap(const OccupancyGrid& grid);
  /** \brief The scene setup (its space information checks states and motions). */
  const ompl_deform::planning::SceneSetup& setup() const { return *setup_; }
  /** \brief Milestones in the roadmap (query milestones included). */
  std::size_t milestoneCount() const;
  /** \brief How many times the roadmap was built (1: queries do not rebuild it). */
  unsigned roadmapBuilds() const { return roadmapBuilds_; }

 private:
  /** \brief State values of \p pose in the layout of SceneSpace::stateSize; throws
      PluginError for a non-finite pose or an invalid quaternion. */
  std::vector<double> stateValues(const Eigen::Isometry3d& pose, const std::string& what) const;
  /** \brief Set up \p scene and build its roadmap. */
  void build(const ompl_deform::planning::Scene& scene);

  RoadmapPlannerOptions options_;
  ompl_deform::planning::Scene scene_;

  std::unique_ptr<ompl_deform::planning::SceneSetup> setup_;
  ompl::base::PlannerPtr planner_;
  unsigned roadmapBuilds_ = 0;
};

}  // namespace ompl_deform_plugins
