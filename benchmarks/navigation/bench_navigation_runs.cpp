// Randomised closed-loop runs on the corridor (issue 17, thesis 6.5.2): RUNS seeds of each
// scenario (curtain only, a person behind the curtain, a person crossing the path in free
// space): collisions with people (target 0), needless stops in the curtain scenario (target
// <= 2 % of the runs), time to goal, and the localisation error within 1 m of a curtain with
// the beams classified deformable left out and with all beams.
// The sensor model is learnt first from 12 simulated traversals of the robot's typical
// trajectory (NavigationSimulation::learnModels, seed 1) unless a model file is given.
// Usage: bench_navigation_runs [SCENE] [RUNS] [SENSOR_MODEL]
#include <ompl/util/Console.h>

#include <cstdlib>
#include <iostream>
#include <string>

#include "ompl_deform/navigation/DeformableSensorModel.h"
#include "ompl_deform/navigation/NavigationScenario.h"
#include "ompl_deform/navigation/RunSummary.h"

using namespace ompl_deform::navigation;

int main(int argc, char** argv) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const std::string scene =
      argc > 1 ? argv[1]
               : std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos/scenes/curtain_corridor_map.yaml";
  const unsigned runs = argc > 2 ? static_cast<unsigned>(std::max(1, std::atoi(argv[2]))) : 100;
  auto setup = NavigationSetup::read(scene);
  NavigationSimulation::Settings settings;
  settings.localization.particles = 200;
  settings.localization.beamStride = 6;
  settings.recordBeams = false;
  NavigationSimulation sim(setup, {}, settings);
  if (argc > 3)
    sim.useModel(
        std::make_shared<const DeformableSensorModel>(DeformableSensorModel::read(argv[3])));
  else
    sim.learnModels(12, 1);
  std::cout << runs << " runs per scenario (seeds 1-" << runs << ") on " << scene << "\n"
            << RunSummary::header() << "\n";
  for (auto kind : NavigationScenario::all()) {
    std::vector<NavigationSimulation::Run> results;
    for (unsigned seed = 1; seed <= runs; ++seed) {
      results.push_back(sim.run(NavigationScenario::people(kind, sim, seed), seed));
      std::cerr << "\r" << NavigationScenario::name(kind) << " " << seed << "/" << runs
                << std::flush;
    }
    std::cerr << "\n";
    std::cout << RunSummary::of(results).row(NavigationScenario::name(kind)) << std::endl;
  }
}
