#include "PlannerNode.h"

#include <nav_msgs/Path.h>
#include <std_msgs/Float64.h>
#include <std_msgs/String.h>

#include <ompl/util/RandomNumbers.h>

#include <cmath>

#include "ompl_deform_plugins/PluginError.h"

namespace ompl_deform_plugins {

namespace {

/** Pose of a message; throws PluginError for non-finite values or a zero quaternion. */
Eigen::Isometry3d toIsometry(const geometry_msgs::Pose& p, const std::string& what) {
  const Eigen::Vector3d t(p.position.x, p.position.y, p.position.z);
  Eigen::Quaterniond q(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z);
  if (!t.allFinite() || !q.coeffs().allFinite())
    throw PluginError(what + " pose is not finite (NaN or inf)");
  if (q.norm() < 1e-9) throw PluginError(what + " orientation is a zero quaternion");
  q.normalize();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = t;
  pose.linear() = q.toRotationMatrix();
  return pose;
}

geometry_msgs::PoseStamped toMessage(const Eigen::Isometry3d& pose, const std_msgs::Header& h) {
  geometry_msgs::PoseStamped m;
  m.header = h;
  m.pose.position.x = pose.translation().x();
  m.pose.position.y = pose.translation().y();
  m.pose.position.z = pose.translation().z();
  const Eigen::Quaterniond q(pose.rotation());
  m.pose.orientation.x = q.x();
  m.pose.orientation.y = q.y();
  m.pose.orientation.z = q.z();
  m.pose.orientation.w = q.w();
  return m;
}

}  // namespace

double PlannerNode::numberParam(const std::string& key, double fallback) const {
  double v = fallback;
  if (nh_.hasParam(key) && !nh_.getParam(key, v))
    throw PluginError("parameter ~" + key + " is not a number");
  return v;
}

PlannerNode::PlannerNode(ros::NodeHandle& nh) : nh_(nh) {
  RoadmapPlannerOptions o;
  if (!nh_.getParam("scene", o.scene) || o.scene.empty())
    throw PluginError("missing parameter ~scene (path of a scene file)");
  o.alpha = numberParam("alpha", o.alpha);
  o.riskFactor = numberParam("risk_factor", o.riskFactor);
  const double milestones = numberParam("milestones", o.milestones);
  if (!(milestones >= 1 && milestones <= 1e7))
    throw PluginError("parameter ~milestones must be in [1, 1e7]");
  o.milestones = static_cast<unsigned>(milestones);
  o.timeLimit = numberParam("time_limit", o.timeLimit);
  nh_.param<std::string>("collision", o.collision, o.collision);
  nh_.param<std::string>("frame_id", frameId_, "map");
  int seed = 0;
  if (nh_.hasParam("seed") && (!nh_.getParam("seed", seed) || seed < 0))
    throw PluginError("parameter ~seed must be an integer >= 0");
  if (seed > 0) ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
  ROS_INFO("ompl_deform_planner: building a roadmap of %u milestones on %s", o.milestones,
           o.scene.c_str());
  planner_ = std::make_unique<RoadmapPlanner>(o);
  nh_.setParam("roadmap_builds", static_cast<int>(planner_->roadmapBuilds()));
  pathPub_ = nh_.advertise<nav_msgs::Path>("plan", 1, true);
  costPub_ = nh_.advertise<std_msgs::Float64>("deformation_cost", 1, true);
  statusPub_ = nh_.advertise<std_msgs::String>("status", 1, true);
  service_ = nh_.advertiseService("make_plan", &PlannerNode::makePlan, this);
  mapSub_ = nh_.subscribe("map", 1, &PlannerNode::onMap, this);
  ROS_INFO("ompl_deform_planner: ready, %zu milestones", planner_->milestoneCount());
}

void PlannerNode::publishStatus(const std::string& status) {
  std_msgs::String m;
  m.data = status;
  statusPub_.publish(m);
}

void PlannerNode::onMap(const nav_msgs::OccupancyGrid::ConstPtr& map) {
  try {
    if (!map->header.frame_id.empty() && map->header.frame_id != frameId_)
      throw PluginError("map: unknown frame '" + map->header.frame_id +
                        "' (the planner plans in '" + frameId_ + "')");
    OccupancyGrid grid;
    grid.width = map->info.width;
    grid.height = map->info.height;
    grid.resolution = map->info.resolution;
    grid.origin = toIsometry(map->info.origin, "map origin");
    grid.data = map->data;
    planner_->setMap(grid);
    nh_.setParam("roadmap_builds", static_cast<int>(planner_->roadmapBuilds()));
    ROS_INFO("ompl_deform_planner: map of %u x %u cells, roadmap rebuilt", grid.width, grid.height);
    publishStatus("ok: map of " + std::to_string(grid.width) + " x " + std::to_string(grid.height) +
                  " cells");
  } catch (const std::exception& e) {
    ROS_WARN("ompl_deform_planner: map rejected: %s", e.what());
    publishStatus(std::string("failed: ") + e.what());
  }
}

bool PlannerNode::makePlan(nav_msgs::GetPlan::Request& request,
                           nav_msgs::GetPlan::Response& response) {
  RoadmapPlan plan;
  try {
    for (const auto* p : {&request.start, &request.goal})
      if (!p->header.frame_id.empty() && p->header.frame_id != frameId_)
        throw PluginError("unknown frame '" + p->header.frame_id + "' (the planner plans in '" +
                          frameId_ + "')");
    plan = planner_->plan(toIsometry(request.start.pose, "start"),
                          toIsometry(request.goal.pose, "goal"), numberParam("alpha", 0.5),
                          numberParam("risk_factor", 0));
  } catch (const std::exception& e) {
    plan.success = false;
    plan.message = e.what();
  }
  response.plan.header.frame_id = frameId_;
  response.plan.header.stamp = ros::Time::now();
  for (const auto& pose : plan.poses)
    response.plan.poses.push_back(toMessage(pose, response.plan.header));
  if (plan.success)
    ROS_INFO("ompl_deform_planner: %s", plan.message.c_str());
  else
    ROS_WARN("ompl_deform_planner: request failed: %s", plan.message.c_str());
  std_msgs::Float64 cost;
  cost.data = plan.success ? plan.predictedDeformation : std::nan("");
  nh_.setParam("roadmap_builds", static_cast<int>(planner_->roadmapBuilds()));
  pathPub_.publish(response.plan);
  costPub_.publish(cost);
  publishStatus((plan.success ? "ok: " : "failed: ") + plan.message);
  return true;
}

}  // namespace ompl_deform_plugins
