#include "ompl_deform_plugins/RoadmapPlanner.h"

#include <ompl/geometric/PathGeometric.h>
#include <cmath>
#include <sstream>
#include <tuple>

#include <ompl_deform/planning/DeformationPRMstar.h>

#include "ompl_deform_plugins/PluginError.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace odp = ompl_deform::planning;

namespace ompl_deform_plugins {

RoadmapPlanner::RoadmapPlanner(const RoadmapPlannerOptions& options) : options_(options) {
  if (!(options.timeLimit > 0) || !std::isfinite(options.timeLimit))
    throw PluginError("time limit must be finite and > 0");
  if (options.milestones == 0) throw PluginError("the roadmap needs at least one milestone");
  scene_ = odp::Scene::read(options.scene);
  build(scene_);
}

void RoadmapPlanner::build(const odp::Scene& scene) {
  odp::SetupOptions o;
  o.view = odp::PlanningView::Aware;
  o.alpha = options_.alpha;
  o.riskFactor = options_.riskFactor;
  o.collision = options_.collision;
  auto setup = std::make_unique<odp::SceneSetup>(scene, o);
  ob::PlannerPtr planner = setup->setPlanner("deformation_prmstar");
  setup->simpleSetup()->setup();
  static_cast<odp::DeformationPRMstar&>(*planner).growRoadmap(options_.milestones);
  setup_ = std::move(setup);
  planner_ = planner;
  ++roadmapBuilds_;
}

void RoadmapPlanner::setMap(const OccupancyGrid& grid) { build(sceneWithGrid(scene_, grid)); }

std::size_t RoadmapPlanner::milestoneCount() const {
  return static_cast<const odp::DeformationPRMstar&>(*planner_).milestoneCount();
}

std::vector<double> RoadmapPlanner::stateValues(const Eigen::Isometry3d& pose,
                                                const std::string& what) const {
  if (!pose.matrix().allFinite()) throw PluginError(what + " pose is not finite (NaN or inf)");
  const Eigen::Vector3d p = pose.translation();
  const Eigen::Quaterniond q(pose.rotation());
  switch (setup_->space().kind()) {
    case odp::SpaceKind::R2:
      return {p.x(), p.y()};
    case odp::SpaceKind::SE2: {
      const Eigen::Vector3d x = pose.rotation().col(0);
      return {p.x(), p.y(), std::atan2(x.y(), x.x())};
    }
    case odp::SpaceKind::R3:
      return {p.x(), p.y(), p.z()};
    case odp::SpaceKind::SE3:
      return {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()};
  }
  throw PluginError("unsupported state space");
}

RoadmapPlan RoadmapPlanner::plan(const Eigen::Isometry3d& start, const Eigen::Isometry3d& goal,
                                 double alpha, double riskFactor) {
  RoadmapPlan result;
  og::SimpleSetup& ss = *setup_->simpleSetup();
  try {
    if (!(alpha >= 0 && alpha <= 1))
      throw PluginError("alpha must be in [0, 1], got " + std::to_string(alpha));
    if (!(riskFactor >= 0) || !std::isfinite(riskFactor))
      throw PluginError("risk factor must be finite and >= 0, got " + std::to_string(riskFactor));
    const odp::SceneSpace& space = setup_->space();
    ob::ScopedState<> s = space.state(stateValues(start, "start"), "start");
    ob::ScopedState<> g = space.state(stateValues(goal, "goal"), "goal");
    const ob::SpaceInformationPtr& si = ss.getSpaceInformation();
    const Eigen::Vector3d sp = start.translation(), gp = goal.translation();
    for (const auto& [state, what, p] : {std::tuple(&s, "start", sp), std::tuple(&g, "goal", gp)})
      if (!si->isValid(state->get())) {
        std::ostringstream m;
        m << what << " (" << p.x() << ", " << p.y() << ", " << p.z()
          << ") is in collision with a rigid obstacle";
        throw PluginError(m.str());
      }
    planner_->params().setParam("alpha", std::to_string(alpha));
    planner_->params().setParam("risk_factor", std::to_string(riskFactor));
    ss.getProblemDefinition()->clearSolutionPaths();
    ss.setStartAndGoalStates(s, g, setup_->scene().goalTolerance);
    planner_->clearQuery();
    const ob::PlannerStatus status = ss.solve(ob::plannerOrTerminationCondition(
        ob::timedPlannerTerminationCondition(options_.timeLimit),
        ob::exactSolnPlannerTerminationCondition(ss.getProblemDefinition())));
    if (status != ob::PlannerStatus::EXACT_SOLUTION || !ss.haveExactSolutionPath())
      throw PluginError("no path from start to goal within " + std::to_string(options_.timeLimit) +
                        " s (" + status.asString() + ")");
  } catch (const std::exception& e) {
    result.message = e.what();
    return result;
  }
  const og::PathGeometric& path = ss.getSolutionPath();
  const odp::PathCost cost = setup_->evaluator(false).evaluate(path);
  for (std::size_t i = 0; i < path.getStateCount(); ++i)
    result.poses.push_back(setup_->space().geometry()->pose(path.getState(i)));
  result.success = true;
  result.predictedDeformation = cost.predicted.mean;
  result.length = cost.workspaceLength;
  std::ostringstream m;
  m << "path of " << path.getStateCount() << " states, " << result.length << " m, predicted "
    << result.predictedDeformation << " J";
  result.message = m.str();
  return result;
}

}  // namespace ompl_deform_plugins
