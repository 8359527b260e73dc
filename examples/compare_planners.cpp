// Example: stock OMPL planners and DeformationPRMstar under the same deformation objective, on
// a scene file (e.g. share/ompl_deform/demos/scenes/curtain_corridor_2d.yaml). Each planner
// gets a fresh setup and solve(t); the table gives each returned path's travel length and
// predicted deformation, and the objective's cost of it. Exit 0 if DeformationPRMstar solved.
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include <ompl_deform/planning/PathEvaluator.h>
#include <ompl_deform/planning/Scene.h>
#include <ompl_deform/planning/SceneSetup.h>

namespace ob = ompl::base;
namespace odp = ompl_deform::planning;

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: compare_planners SCENE.yaml [SECONDS]\n";
    return 2;
  }
  try {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(1);  // once, before any sampling: the run is repeatable
    const double seconds = argc == 3 ? std::atof(argv[2]) : 1.0;
    const odp::Scene scene = odp::Scene::read(argv[1]);
    odp::SetupOptions options;
    options.alpha = 0.8;
    bool oursSolved = false;
    std::printf("%-20s %-8s %10s %14s %10s\n", "planner", "status", "travel", "deformation",
                "objective");
    for (const std::string name : {"deformation_prmstar", "prmstar", "rrtstar", "bitstar"}) {
      odp::SceneSetup setup(scene, options);
      setup.setPlanner(name);
      const ob::PlannerStatus status = setup.simpleSetup()->solve(seconds);
      const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION;
      if (!exact) {
        std::printf("%-20s %-8s\n", name.c_str(), "none");
        continue;
      }
      const odp::PathCost c =
          setup.evaluator(false).evaluate(setup.simpleSetup()->getSolutionPath());
      std::printf("%-20s %-8s %9.3f m %12.1f J %10.3f\n", name.c_str(), "exact", c.travelLength,
                  c.predicted.mean, c.predictedObjective(options.alpha));
      oursSolved = oursSolved || name == "deformation_prmstar";
    }
    return oursSolved ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "compare_planners: " << e.what() << "\n";
    return 1;
  }
}
