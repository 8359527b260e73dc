// Cost of motion validation: ClearanceMotionValidator (conservative advancement on the
// clearance) against OMPL's DiscreteMotionValidator (states every validity resolution, 0.005 of
// the space's extent as SceneSetup sets it) on the rigid obstacles of the demo scenes, for short
// motions (roadmap-edge length, up to --short m) and random long ones, with both collision
// backends. Prints CPU microseconds per checkMotion, the clearance queries per motion and how
// often the two disagree.
//
//   bench_motion [--motions N] [--short L] [--seed S] [--rigid-view] [--scene FILE ...]
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>
#include <vector>

#include "../common/Timing.h"
#include "ompl_deform/planning/ClearanceMotionValidator.h"
#include "ompl_deform/planning/CollisionWorld.h"
#include "ompl_deform/planning/DeformableStateValidityChecker.h"
#include "ompl_deform/planning/SceneSpace.h"

namespace ob = ompl::base;
using namespace ompl_deform::planning;
using ompl_deform::bench::cpuSeconds;

namespace {

struct Args {
  std::vector<std::string> scenes{
      std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos/scenes/curtain_corridor_2d.yaml",
      std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos/scenes/foam_niche_3d.yaml"};
  unsigned motions = 4000;
  double shortLength = 0.5;
  std::uint32_t seed = 1;
  bool rigidView = false;
};

/** Valid state with random values (positions in the bounds, uniform orientation). */
ob::ScopedState<> randomValid(const SceneSpace& space, const ob::SpaceInformation& si) {
  ob::ScopedState<> s(space.space());
  for (;;) {
    s.random();
    if (si.isValid(s.get())) return s;
  }
}

void run(const std::string& file, const std::string& backend, bool shortMotions, const Args& a) {
  const Scene scene = a.rigidView ? Scene::read(file).rigidView() : Scene::read(file);
  SceneSpace space(scene);
  auto si = std::make_shared<ob::SpaceInformation>(space.space());
  const CollisionWorldConstPtr world = makeCollisionWorld(scene, backend);
  si->setStateValidityChecker(
      std::make_shared<DeformableStateValidityChecker>(si, world, space.geometry()));
  si->setStateValidityCheckingResolution(0.005);
  si->setup();
  ob::DiscreteMotionValidator discrete(si);
  ClearanceMotionValidator clearance(si, world, space.geometry());

  std::vector<ob::ScopedState<>> from, to;
  while (from.size() < a.motions) {
    ob::ScopedState<> s1 = randomValid(space, *si), s2 = randomValid(space, *si);
    if (shortMotions) {
      const double d = si->distance(s1.get(), s2.get());
      if (d > a.shortLength)
        space.space()->interpolate(s1.get(), s2.get(), a.shortLength / d, s2.get());
      if (!si->isValid(s2.get())) continue;
    }
    from.push_back(s1);
    to.push_back(s2);
  }
  std::vector<char> okDiscrete(a.motions), okClearance(a.motions);
  double t0 = cpuSeconds();
  for (unsigned i = 0; i < a.motions; ++i)
    okDiscrete[i] = discrete.checkMotion(from[i].get(), to[i].get());
  const double tDiscrete = cpuSeconds() - t0;
  double steps = 0;
  t0 = cpuSeconds();
  for (unsigned i = 0; i < a.motions; ++i) {
    okClearance[i] = clearance.checkMotion(from[i].get(), to[i].get());
    steps += ClearanceMotionValidator::lastSteps();
  }
  const double tClearance = cpuSeconds() - t0;
  unsigned valid = 0, onlyDiscrete = 0, onlyClearance = 0;
  for (unsigned i = 0; i < a.motions; ++i) {
    valid += okClearance[i];
    onlyDiscrete += okDiscrete[i] && !okClearance[i];
    onlyClearance += okClearance[i] && !okDiscrete[i];
  }
  const std::string name = file.substr(file.find_last_of('/') + 1);
  std::printf("%-26s %-6s %-5s %8.1f %9.1f %6.2fx %7.1f %6.1f%% %6u %6u\n", name.c_str(),
              backend.c_str(), shortMotions ? "short" : "long", 1e6 * tDiscrete / a.motions,
              1e6 * tClearance / a.motions, tClearance / tDiscrete, steps / a.motions,
              100.0 * valid / a.motions, onlyDiscrete, onlyClearance);
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  CLI::App app{"Motion validation cost: ClearanceMotionValidator against DiscreteMotionValidator"};
  app.add_option("--scene", a.scenes, "scene files")->capture_default_str();
  app.add_option("--motions", a.motions, "motions per scene, backend and kind")
      ->capture_default_str();
  app.add_option("--short", a.shortLength, "length of the short motions (m)")
      ->capture_default_str();
  app.add_option("--seed", a.seed, "random seed")->capture_default_str();
  app.add_flag("--rigid-view", a.rigidView,
               "deformables as rigid mesh obstacles (Scene::rigidView)");
  CLI11_PARSE(app, argc, argv);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(a.seed);
  std::printf("%-26s %-6s %-5s %8s %9s %7s %7s %7s %6s %6s\n", "scene", "world", "kind", "disc_us",
              "clear_us", "ratio", "queries", "valid", "only_d", "only_c");
  for (const auto& file : a.scenes)
    for (const std::string& backend : CollisionWorld::backends())
      for (bool shortMotions : {true, false}) run(file, backend, shortMotions, a);
  return 0;
}
