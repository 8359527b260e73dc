// ompl_deform_planner: the deformation-aware roadmap planner as a ROS 1 node (PlannerNode).
#include <ros/ros.h>

#include "PlannerNode.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "ompl_deform_planner");
  ros::NodeHandle nh("~");
  try {
    ompl_deform_plugins::PlannerNode node(nh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("ompl_deform_planner: %s", e.what());
    return 1;
  }
  return 0;
}
