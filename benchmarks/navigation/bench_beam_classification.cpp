// Beam classification of thesis 6.4.2, Tables 6.1 and 6.2: leave-one-out over TRAVERSALS
// simulated traversals per trajectory (learn the sensor model on all but one, classify the
// beams of the left-out one with Eq. 6.4 at threshold 0.5), confusion matrices summed over the
// trajectories. Trajectories: start to goal (through the middle of the first curtain) and the
// parallel line through the gap between the first two curtains. Table 6.1: deformable vs
// static map beams of traversals without people; Table 6.2: deformable vs person beams of
// traversals with PEOPLE people within 1 m of the curtain. Max-range beams are left out.
// Usage: bench_beam_classification [SCENE] [TRAVERSALS] [SEED] [PEOPLE] [SPACING] [LATERAL_SD]
//        [HEADING_SD]
#include <array>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "common/Timing.h"
#include "ompl_deform/navigation/ConfusionMatrix.h"
#include "ompl_deform/navigation/NavigationSetup.h"

using namespace ompl_deform;
using namespace ompl_deform::navigation;

int main(int argc, char** argv) {
  const std::string scene = argc > 1 && *argv[1] ? argv[1]
                                                 : std::string(OMPL_DEFORM_SOURCE_DIR) +
                                                       "/demos/scenes/curtain_corridor_map.yaml";
  const unsigned traversals = argc > 2 ? std::max(2, std::atoi(argv[2])) : 12;
  const unsigned seed = argc > 3 ? static_cast<unsigned>(std::atoi(argv[3])) : 1;
  const unsigned people = argc > 4 ? static_cast<unsigned>(std::atoi(argv[4])) : 2;
  TraversalSettings quiet;
  if (argc > 5) quiet.scanSpacing = std::atof(argv[5]);
  if (argc > 6) quiet.lateralSd = std::atof(argv[6]);
  if (argc > 7) quiet.headingSd = std::atof(argv[7]);
  TraversalSettings crowd = quiet;
  crowd.people = people;
  crowd.personRange = 1.0;
  const auto setup = NavigationSetup::read(scene);
  const planning::Scene& s = setup->scene();
  const Eigen::Vector2d start(s.start[0], s.start[1]), goal(s.goal[0], s.goal[1]);
  std::vector<std::pair<std::string, std::vector<Eigen::Vector2d>>> trajectories{
      {"start-goal", {start, goal}}};
  if (s.deformables.size() >= 2) {
    // Shift start-goal across itself to the midpoint of the first two curtains.
    const Eigen::Vector2d mid =
        (s.deformables[0].pose.translation() + s.deformables[1].pose.translation()).head<2>() / 2;
    const Eigen::Vector2d d = (goal - start).normalized(), n(-d.y(), d.x());
    const Eigen::Vector2d shift = n * n.dot(mid - start);
    trajectories.push_back({"between curtains", {start + shift, goal + shift}});
  }
  const LaserSettings laser;
  const BeamModel beamModel({}, laser.maxRange);
  const auto mapScanner = std::make_shared<const LaserSimulator>(setup->map(), laser);
  const double resolution = setup->map()->resolution(), halfSize = 1.5;
  // Eq. 6.5 as printed; the smoothed prior; that and the nearest visited cell within 2 cells.
  const std::vector<std::pair<std::string, BeamClassifier::Options>> variants{
      {"prior of Eq. 6.5", {0, 0}},
      {"prior (hit + 1) / (hit + miss + 2)", {1, 0}},
      {"prior (hit + 1) / (hit + miss + 2), unvisited cells read from the nearest visited one "
       "within 2 cells",
       {1, 2}}};
  std::vector<std::array<ConfusionMatrix, 2>> tables(variants.size());  // [variant][6.1, 6.2]
  const double t0 = bench::cpuSeconds();
  for (const auto& [name, trajectory] : trajectories) {
    for (const bool dynamic : {false, true}) {
      const TraversalSettings& settings = dynamic ? crowd : quiet;
      const auto recorder = TraversalRecorder::fromSetup(*setup, trajectory, laser, settings);
      const auto recordings = recorder.record(trajectory, traversals, seed);
      for (std::size_t v = 0; v < variants.size(); ++v) {
        const ConfusionMatrix m =
            leaveOneOut(recordings, mapScanner, beamModel, resolution, halfSize,
                        dynamic ? BeamClass::Person : BeamClass::Map, 0.5, variants[v].second);
        std::printf("%-17s %-7s variant %zu: deformable %zu/%zu (%.1f%%), %s %zu/%zu (%.1f%%)\n",
                    name.c_str(), dynamic ? "people" : "static", v + 1, m.count(true, true),
                    m.total(true), 100 * m.rate(true, true), dynamic ? "dynamic" : "static",
                    m.count(false, false), m.total(false), 100 * m.rate(false, false));
        tables[v][dynamic] += m;
      }
    }
  }
  std::printf(
      "\n%u traversals per trajectory, seed %u, scans every %.3f m, lateral sd %.3f m, "
      "heading sd %.3f rad, %.1f s CPU\n",
      traversals, seed, quiet.scanSpacing, quiet.lateralSd, quiet.headingSd,
      bench::cpuSeconds() - t0);
  for (std::size_t v = 0; v < variants.size(); ++v)
    std::cout << "\nvariant " << v + 1 << ": " << variants[v].first
              << "\nTable 6.1 (deformable vs static map; thesis 97.1 % / 99.1 %)\n"
              << tables[v][0].table("Non-deformable") << "Table 6.2 (deformable vs dynamic, "
              << people << " people within 1 m of the curtain; thesis 96.5 % / 97.9 %)\n"
              << tables[v][1].table("Dynamic");
  return 0;
}
