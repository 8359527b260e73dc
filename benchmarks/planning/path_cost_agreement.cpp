// Where predicted and simulated deformation of given paths differ: per path and object, the
// GP prediction (Eq. 6.2 summed over the segments), the same sum with simulated chords (what
// the data sets record), the whole-path simulation counted inside the object's bounding circle
// (PathEvaluator's simulated cost) and the energy after the robot has left the circle.
// Random corridor crossings: tests/planning/test_path_cost_agreement.cpp.
//
//   path_cost_agreement --csv PATHS.csv [--scene FILE]   (PATHS.csv as written by plan --csv)
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "ompl_deform/planning/SceneSetup.h"

using namespace ompl_deform::planning;

int main(int argc, char** argv) {
  CLI::App app("predicted vs simulated deformation of the paths of a `plan --csv` file");
  std::string sceneFile =
      std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos/scenes/curtain_corridor_2d.yaml";
  std::string csv;
  app.add_option("--scene", sceneFile, "scene file");
  app.add_option("--csv", csv, "paths: view,index,x,y,z rows")->required();
  CLI11_PARSE(app, argc, argv);

  std::vector<std::string> labels;
  std::vector<std::vector<Eigen::Vector3d>> paths;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    const auto q = line.find('"', 1);
    double index = 0, x = 0, y = 0, z = 0;
    if (line.empty() || line[0] != '"' || q == std::string::npos ||
        std::sscanf(line.c_str() + q + 1, ",%lf,%lf,%lf,%lf", &index, &x, &y, &z) != 4) {
      std::fprintf(stderr, "%s: bad row '%s'\n", csv.c_str(), line.c_str());
      return 1;
    }
    const std::string label = line.substr(1, q - 1);
    if (labels.empty() || labels.back() != label) {
      labels.push_back(label);
      paths.emplace_back();
    }
    paths.back().emplace_back(x, y, z);
  }

  SetupOptions o;
  o.view = PlanningView::Ignore;
  const SceneSetup setup(Scene::read(sceneFile), o);
  const PathEvaluator eval = setup.evaluator(true);
  const auto& sims = setup.simulators();
  std::printf("%-20s %-14s %9s %9s %9s %9s\n", "path", "object", "GP J", "chords J", "inside J",
              "after J");
  for (size_t i = 0; i < paths.size(); ++i) {
    const PathCost c = eval.evaluatePoints(paths[i], 0.0);
    for (size_t k = 0; k < sims.size(); ++k) {
      double chords = 0;
      for (size_t j = 1; j < paths[i].size(); ++j)
        chords += sims[k]->segmentCost(paths[i][j - 1], paths[i][j]).mean;
      const ObjectPathCost& oc = c.objects[k];
      std::printf("%-20s %-14s %9.2f %9.2f %9.2f %9.2f\n", labels[i].c_str(), oc.name.c_str(),
                  oc.predicted.mean, chords, oc.simulatedCost,
                  oc.simulatedWholePath - oc.simulatedCost);
    }
  }
}
