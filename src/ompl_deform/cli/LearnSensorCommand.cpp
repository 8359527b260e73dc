// `ompl-deform learn-sensor`: learn the sensor model of a deformable object along a preferred
// trajectory from simulated traversals with ground-truth beam labels (thesis 6.4.1, Eq. 6.5).
#include <iomanip>
#include <iostream>
#include <memory>

#include "ompl_deform/cli/Commands.h"
#include "ompl_deform/cli/PlanReport.h"
#include "ompl_deform/cli/ProgressBar.h"
#include "ompl_deform/navigation/NavigationError.h"
#include "ompl_deform/navigation/NavigationSetup.h"
#include "ompl_deform/navigation/TraversalRecorder.h"
#include "ompl_deform/util/OutputFile.h"

namespace ompl_deform::cli {
namespace {

struct LearnSensorArgs {
  std::string scene, out;
  unsigned traversals = 12, seed = 1;
  std::vector<double> trajectory;
  double resolution = 0, halfSize = 1.5;
  navigation::TraversalSettings settings;
};

void runLearnSensor(const LearnSensorArgs& a) {
  const auto setup = navigation::NavigationSetup::read(a.scene);
  const planning::Scene& scene = setup->scene();
  std::vector<util::OutputFile::Named> inputs = sceneInputs(scene, {});
  inputs.emplace_back("scene", a.scene);
  inputs.emplace_back("map", scene.map);
  util::OutputFile::checkAll({{"--out", a.out}}, inputs);
  std::vector<Eigen::Vector2d> trajectory;
  if (a.trajectory.empty()) {
    trajectory = {{scene.start[0], scene.start[1]}, {scene.goal[0], scene.goal[1]}};
  } else {
    if (a.trajectory.size() % 2 != 0 || a.trajectory.size() < 4)
      throw navigation::NavigationError(
          "--trajectory: expected x,y pairs of at least 2 points, got " +
          std::to_string(a.trajectory.size()) + " numbers");
    for (std::size_t i = 0; i < a.trajectory.size(); i += 2)
      trajectory.emplace_back(a.trajectory[i], a.trajectory[i + 1]);
  }
  const double resolution = a.resolution > 0 ? a.resolution : setup->map()->resolution();
  const navigation::LaserSettings laser;
  const auto recorder =
      navigation::TraversalRecorder::fromSetup(*setup, trajectory, laser, a.settings);
  const auto& reference = scene.deformables[recorder.reference()];
  std::cout << "learning the sensor model of '" << reference.name << "' from " << a.traversals
            << " simulated traversals (seed " << a.seed << ", " << trajectory.size()
            << "-point trajectory, " << a.settings.people << " people each)\n";
  ProgressBar bar(a.traversals, "traversals");
  bar.start();
  const auto recordings =
      recorder.record(trajectory, a.traversals, a.seed, [&](unsigned done) { bar.update(done); });
  bar.finish();
  const navigation::DeformableSensorModel model =
      navigation::learnSensorModel(recordings, resolution, a.halfSize);
  std::size_t scans = 0, counted = 0, deformable = 0;
  for (const auto& r : recordings)
    for (const auto& s : r.scans) {
      ++scans;
      if (model.cellOf(s.robotPose, s.objectPose) < 0) continue;
      ++counted;
      for (const auto& b : s.scan.beams) deformable += b.label == navigation::BeamClass::Deformable;
    }
  if (counted == 0)
    throw navigation::NavigationError("no scan of the trajectory lies within " +
                                      std::to_string(a.halfSize) + " m of '" + reference.name +
                                      "' heading along it (check --trajectory and --half-size)");
  model.write(a.out);
  std::cout << "scans: " << scans << ", in the model's area: " << counted
            << ", beams on the object: " << deformable
            << ", cells x beams with counts: " << model.entries() << " (" << model.cellsPerSide()
            << "^2 cells of " << resolution << " m, direction " << std::fixed
            << std::setprecision(3) << model.direction() << " rad)\nwrote " << a.out << "\n";
}

}  // namespace

void addLearnSensorCommand(CLI::App& app) {
  auto a = std::make_shared<LearnSensorArgs>();
  CLI::App* c = app.add_subcommand(
      "learn-sensor",
      "Learn the sensor model of a deformable object (thesis 6.4.1, Eq. 6.5) from simulated "
      "traversals of a navigation scene: the robot follows a perturbed copy of the trajectory "
      "through the object, the contact simulation deforms it, and the laser's beams carry "
      "ground-truth labels. The model is of the deformable nearest the trajectory "
      "(docs/sensor-model-format.md).");
  c->add_option("scene", a->scene, "navigation scene file (YAML with a map)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--traversals", a->traversals, "simulated traversals")
      ->check(CLI::Range(1u, 100000u))
      ->capture_default_str();
  c->add_option("--seed", a->seed, "random seed (traversal i uses seed_seq{seed, i})")
      ->capture_default_str();
  c->add_option("--out", a->out, "sensor model file to write")->required();
  c->add_option("--trajectory", a->trajectory,
                "preferred trajectory x1,y1,x2,y2,... (world m; default: start to goal)")
      ->delimiter(',');
  c->add_option("--resolution", a->resolution, "model cell side in m (default: the map's)")
      ->check(CLI::PositiveNumber);
  c->add_option("--half-size", a->halfSize, "half side of the model's square around the object")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  c->add_option("--people", a->settings.people, "people per traversal near the object")
      ->check(CLI::Range(0u, 100u))
      ->capture_default_str();
  c->add_option("--lateral-sd", a->settings.lateralSd, "sd of the lateral offset in m")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  c->add_option("--heading-sd", a->settings.headingSd, "sd of the heading noise in rad")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  c->add_option("--spacing", a->settings.scanSpacing, "distance between scans in m")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  c->callback([a] { runLearnSensor(*a); });
}

}  // namespace ompl_deform::cli
