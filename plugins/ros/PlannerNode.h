#pragma once
#include <nav_msgs/GetPlan.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>

#include <memory>
#include <string>

#include "ompl_deform_plugins/RoadmapPlanner.h"

namespace ompl_deform_plugins {

/** \brief The ompl_deform_planner ROS node: a RoadmapPlanner built from private parameters
    (~scene, ~alpha, ~risk_factor, ~milestones, ~collision, ~time_limit, ~frame_id, ~seed) that
    serves nav_msgs/GetPlan on ~make_plan and publishes each answer on ~plan (nav_msgs/Path),
    ~deformation_cost (std_msgs/Float64, predicted J) and ~status (std_msgs/String, the
    message of the last request), all latched. ~alpha and ~risk_factor are read from the
    parameter server at every request: changing them re-weights the roadmap's cached edge
    costs, never rebuilds it (~roadmap_builds counts the builds). A bad request gets an empty
    path, a ROS_WARN and its reason on ~status. A nav_msgs/OccupancyGrid on ~map (in
    ~frame_id) adds its occupied cells to the scene file's obstacles and rebuilds the roadmap;
    a bad map (data size not width * height, bad resolution, origin or values, other frame)
    is rejected with a ROS_WARN and its reason on ~status, keeping the current map. */
class PlannerNode {
 public:
  /** \brief Node on the private handle \p nh; throws PluginError for missing or bad
      parameters and PlanningError for a bad scene. */
  explicit PlannerNode(ros::NodeHandle& nh);

 private:
  bool makePlan(nav_msgs::GetPlan::Request& request, nav_msgs::GetPlan::Response& response);
  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& map);
  void publishStatus(const std::string& status);
  double numberParam(const std::string& key, double fallback) const;

  ros::NodeHandle& nh_;
  std::string frameId_;
  std::unique_ptr<RoadmapPlanner> planner_;
  ros::ServiceServer service_;
  ros::Subscriber mapSub_;
  ros::Publisher pathPub_, costPub_, statusPub_;
};

}  // namespace ompl_deform_plugins
