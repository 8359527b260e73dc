// Grid planning on the corridor map (thesis 6.5.3: 800 edges costed in 3 s, queries in 0.3 s):
// CPU time of costing every edge of the 4-connected grid in both directions with the GP
// curtain models, of one A* query per alpha on the cached costs, and of plain A* (path length,
// no deformation costs) on the same grid in the same invocation.
// Usage: bench_grid [SCENE] [REPEATS]
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/util/Console.h>

#include <cstdio>
#include <string>
#include <vector>

#include "common/Timing.h"
#include "ompl_deform/navigation/NavigationSetup.h"

using namespace ompl_deform;

int main(int argc, char** argv) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const std::string scene =
      argc > 1 ? argv[1]
               : std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos/scenes/curtain_corridor_map.yaml";
  const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  std::vector<double> costing, query, plainQuery;
  std::size_t edges = 0, touching = 0;
  for (int r = 0; r < repeats; ++r) {
    auto setup = navigation::NavigationSetup::read(scene);
    auto& ss = *setup->simpleSetup();
    ss.setup();
    const double t0 = bench::cpuSeconds();
    ss.getProblemDefinition()->clearSolutionPaths();
    setup->planner()->setAlpha(0.2);
    ss.solve(60.0);  // costs every edge, then one query
    costing.push_back(bench::cpuSeconds() - t0 - setup->planner()->searchSeconds());
    edges = setup->planner()->edgeCount();
    touching = 0;
    for (const auto& e : setup->planner()->edges())
      touching += e.dir[0].mean != 0 || e.dir[1].mean != 0 || e.dir[0].stddev != 0;
    for (double alpha : {0.0, 0.2, 0.8}) {
      ss.getProblemDefinition()->clearSolutionPaths();
      setup->planner()->setAlpha(alpha);
      const double q0 = bench::cpuSeconds();
      ss.solve(60.0);
      query.push_back(bench::cpuSeconds() - q0);
    }
    // Plain A*: the same grid and planner with the path-length objective.
    ss.getProblemDefinition()->setOptimizationObjective(
        std::make_shared<ompl::base::PathLengthOptimizationObjective>(ss.getSpaceInformation()));
    ss.getProblemDefinition()->clearSolutionPaths();
    ss.solve(60.0);  // costs the lengths
    ss.getProblemDefinition()->clearSolutionPaths();
    const double p0 = bench::cpuSeconds();
    ss.solve(60.0);
    plainQuery.push_back(bench::cpuSeconds() - p0);
  }
  std::printf("scene %s, %d repeats (CPU time, medians)\n", scene.c_str(), repeats);
  std::printf("grid edges                     %zu (%zu touch a curtain's circle)\n", edges,
              touching);
  std::printf("costing all edges, both ways   %.4f s\n", bench::median(costing));
  std::printf("query (alpha 0, 0.2, 0.8)      %.5f s\n", bench::median(query));
  std::printf("plain A* query, path length    %.5f s\n", bench::median(plainQuery));
  return 0;
}
