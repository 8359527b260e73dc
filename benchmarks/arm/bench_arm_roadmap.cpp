// The thesis-sized roadmap of the foam-mat arm scene (demos/scenes/arm_foam_mat.yaml, thesis
// 6.5.1): roadmap construction (milestones, neighbours and edge checks from the scene), the
// Eq. 6.3 costs of all edges (the edges touching the mat's bounding sphere counted), and the
// query over random valid start/goal pairs including their connection to the roadmap,
// deformation-aware against path length (alpha 0) on the same roadmap. CPU seconds (all
// threads) and wall seconds. Usage: bench_arm_roadmap [QUERIES] [THREADS]
#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cstdio>
#include <string>

#include "common/Timing.h"
#include "ompl_deform/arm/ArmSceneRobot.h"
#include "ompl_deform/planning/DeformationPRMstar.h"
#include "ompl_deform/planning/SceneSetup.h"

using namespace ompl_deform;
namespace ob = ompl::base;

int main(int argc, char** argv) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(1);
  const int queries = argc > 1 ? std::max(1, std::atoi(argv[1])) : 10;
  const std::string threads = argc > 2 ? argv[2] : "2";
  const planning::Scene scene = planning::Scene::read(std::string(OMPL_DEFORM_SOURCE_DIR) +
                                                      "/demos/scenes/arm_foam_mat.yaml");
  planning::SetupOptions options;
  options.alpha = 0.9;
  planning::SceneSetup setup(scene, options, std::make_shared<arm::ArmSceneRobot>(scene));
  auto planner = setup.setPlanner(
      "deformation_prmstar",
      {{"threads", threads}, {"max_nearest_neighbors", std::to_string(scene.roadmap.neighbors)}});
  setup.simpleSetup()->setup();
  auto& prm = *dynamic_cast<planning::DeformationPRMstar*>(planner.get());
  const ob::SpaceInformationPtr& si = setup.simpleSetup()->getSpaceInformation();

  const auto w0 = bench::Clock::now();
  const double c0 = bench::cpuSeconds();
  prm.growRoadmap(scene.roadmap.milestones);
  const double buildCpu = bench::cpuSeconds() - c0;
  const double buildWall = bench::seconds(w0, bench::Clock::now());
  ob::PlannerData data(si);
  prm.getPlannerData(data);
  const auto& objective = *setup.deformationObjective();
  std::size_t touching = 0;
  for (unsigned i = 0; i < data.numVertices(); ++i) {
    std::vector<unsigned> out;
    data.getEdges(i, out);
    for (unsigned j : out)
      if (i < j)
        touching +=
            objective.affects(0, data.getVertex(i).getState(), data.getVertex(j).getState());
  }
  std::printf(
      "roadmap: %zu milestones, %zu edges (%zu touch the mat's bounding sphere), %s threads\n",
      prm.milestoneCount(), prm.edgeCount(), touching, threads.c_str());
  std::printf("construction: %.2f s CPU, %.2f s wall; of it edge costs %.2f s wall\n", buildCpu,
              buildWall, prm.edgeCostSeconds());

  const auto& pdef = setup.simpleSetup()->getProblemDefinition();
  std::vector<ob::ScopedState<>> pairs;  // start, goal, start, goal, ...: the same for both
  while (static_cast<int>(pairs.size()) < 2 * queries) {
    ob::ScopedState<> s(si->getStateSpace());
    s.random();
    if (si->isValid(s.get())) pairs.push_back(s);
  }
  for (double alpha : {0.9, 0.0}) {
    std::vector<double> cpu, wall;  // of the solved queries
    int solved = 0;
    for (int q = 0; q < queries; ++q) {
      const ob::ScopedState<>&start = pairs[2 * q], &goal = pairs[2 * q + 1];
      planner->clearQuery();
      pdef->clearSolutionPaths();
      pdef->clearStartStates();
      pdef->addStartState(start);
      pdef->setGoalState(goal);
      planner->params().setParam("alpha", std::to_string(alpha));
      const auto w = bench::Clock::now();
      const double c = bench::cpuSeconds();
      const bool ok =
          planner->solve(ob::plannerOrTerminationCondition(
              ob::exactSolnPlannerTerminationCondition(pdef),
              ob::timedPlannerTerminationCondition(30))) == ob::PlannerStatus::EXACT_SOLUTION;
      if (!ok) continue;  // a pair the roadmap does not connect runs to the 30 s cap
      ++solved;
      cpu.push_back(bench::cpuSeconds() - c);
      wall.push_back(bench::seconds(w, bench::Clock::now()));
    }
    std::printf("alpha %.1f%s: %d/%d solved; solved queries: median %.3f s CPU, %.3f s wall\n",
                alpha, alpha == 0 ? " (path length, same roadmap)" : "", solved, queries,
                bench::median(cpu), bench::median(wall));
  }
  return 0;
}
