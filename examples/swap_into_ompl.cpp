// Example: our classes swapped into a plain OMPL SimpleSetup over R^2: the validity
// checker, deformation objective (GP curtain model from argv[1]) and DeformationPRMstar. Exit 0
// only for an exact solution.
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <iostream>
#include <memory>

#include <ompl_deform/planning/ClearanceMotionValidator.h>
#include <ompl_deform/planning/CollisionWorld.h>
#include <ompl_deform/planning/DeformableStateValidityChecker.h>
#include <ompl_deform/planning/DeformationCostObjective.h>
#include <ompl_deform/planning/DeformationPRMstar.h>
#include <ompl_deform/planning/GpDeformationCost.h>
#include <ompl_deform/planning/Scene.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace odp = ompl_deform::planning;

// A wall across a 4 m x 3 m room with a 2.2 m opening (the curtain corridor's walls).
const char* kScene = R"(dimension: 2
bounds: {min: [0, 0], max: [4, 3]}
robot: {type: sphere, radius: 0.15, height: 0.1}
obstacles:
  - {name: wall_left, type: box, position: [0.45, 1.5], size: [0.9, 0.1]}
  - {name: wall_right, type: box, position: [3.55, 1.5], size: [0.9, 0.1]}
start: [1.4, 0.4]
goal: [1.4, 2.6]
)";

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: swap_into_ompl CURTAIN_MODEL.gpm\n";
    return 2;
  }
  try {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(1);
    const odp::Scene scene = odp::Scene::parse(kScene, "downstream.yaml");
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    ob::RealVectorBounds bounds(2);
    for (int i = 0; i < 2; ++i) {
      bounds.setLow(i, scene.boundsMin[i]);
      bounds.setHigh(i, scene.boundsMax[i]);
    }
    space->setBounds(bounds);
    og::SimpleSetup ss(space);
    const ob::SpaceInformationPtr& si = ss.getSpaceInformation();
    const odp::CollisionWorldConstPtr world = odp::makeCollisionWorld(scene, "bullet");
    auto checker =
        std::make_shared<odp::DeformableStateValidityChecker>(si, world, scene.planeHeight);
    ss.setStateValidityChecker(checker);
    si->setStateValidityCheckingResolution(0.005);
    // Motions certified by the clearance: no corner cut between sampled states.
    si->setMotionValidator(
        std::make_shared<odp::ClearanceMotionValidator>(si, world, checker->geometry()));

    // Two curtains side by side in the opening (as demos/scenes/curtain_corridor_2d.yaml).
    std::vector<odp::DeformationCostFunctionPtr> curtains;
    for (double x : {1.4, 2.6}) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.translation() = Eigen::Vector3d(x, 1.5, 0);
      curtains.push_back(odp::GpDeformationCost::read(argv[1], "curtain", pose));
    }
    auto objective = std::make_shared<odp::DeformationCostObjective>(si, curtains, 0.5);
    for (std::size_t i = 0; i < curtains.size(); ++i) objective->setObjectWeight(i, 0.001);
    ss.setOptimizationObjective(objective);

    ob::ScopedState<> start(space), goal(space);
    for (int i = 0; i < 2; ++i) {
      start[i] = scene.start[i];
      goal[i] = scene.goal[i];
    }
    ss.setStartAndGoalStates(start, goal, 0.05);
    auto planner = std::make_shared<odp::DeformationPRMstar>(si);
    ss.setPlanner(planner);
    ss.setup();
    planner->growRoadmap(500);
    // The roadmap is built: answer the query at once (its first solution is the roadmap's optimum).
    const ob::PlannerStatus status = ss.solve(ob::plannerOrTerminationCondition(
        ob::timedPlannerTerminationCondition(10.0),
        ob::exactSolnPlannerTerminationCondition(ss.getProblemDefinition())));
    if (status != ob::PlannerStatus::EXACT_SOLUTION || !ss.haveExactSolutionPath()) {
      std::cout << "swap_into_ompl: no exact solution (" << status.asString() << ")\n";
      return 1;
    }
    const og::PathGeometric& path = ss.getSolutionPath();
    double travel = 0, deformation = 0;
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i) {
      travel += objective->travelCost(path.getState(i), path.getState(i + 1));
      deformation += objective->deformationCost(path.getState(i), path.getState(i + 1));
    }
    std::cout << "swap_into_ompl: exact solution, " << path.getStateCount() << " states, travel "
              << travel << " m, weighted deformation " << deformation << ", "
              << planner->milestoneCount() << " milestones\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "swap_into_ompl: " << e.what() << "\n";
    return 1;
  }
}
