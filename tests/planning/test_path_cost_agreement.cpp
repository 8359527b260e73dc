// Predicted and simulated deformation of a path describe the same thing: PathEvaluator counts
// the whole-path simulation as the data sets count a chord (energy while the robot is inside
// the object's bounding circle), checked on seeded random crossings of the curtain corridor with
// the shipped curtain model. A slower test: 20 paths, 2 curtains, each simulated continuously
// and as chords (about 15 CPU-s; 40 s on a loaded 2-core machine).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "ompl_deform/planning/PathEvaluator.h"
#include "ompl_deform/planning/Scene.h"
#include "ompl_deform/planning/SceneSetup.h"

using namespace ompl_deform::planning;
using Vec = Eigen::Vector3d;

namespace {

const std::string kCorridor =
    std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos/scenes/curtain_corridor_2d.yaml";

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// Planar distance from p to a box obstacle (posed by a yaw).
double boxDistance(const RigidObstacle& o, const Vec& p) {
  const Vec q = o.pose.inverse() * p;
  const double dx = std::max(0.0, std::fabs(q.x()) - 0.5 * o.size.x());
  const double dy = std::max(0.0, std::fabs(q.y()) - 0.5 * o.size.y());
  return std::hypot(dx, dy);
}

// The disc robot along the polyline keeps clear of every wall (checked every 1 mm).
bool clearOfWalls(const Scene& scene, const std::vector<Vec>& pts) {
  for (size_t i = 1; i < pts.size(); ++i) {
    const int n = static_cast<int>(std::ceil((pts[i] - pts[i - 1]).norm() / 1e-3));
    for (int k = 0; k <= n; ++k) {
      const Vec p = pts[i - 1] + (pts[i] - pts[i - 1]) * (static_cast<double>(k) / n);
      for (const auto& o : scene.obstacles)
        if (o.kind != ShapeKind::Box || boxDistance(o, p) <= scene.robot.radius) return false;
    }
  }
  return true;
}

// n paths from the corridor's lower part (y 0.2-0.6 m) to its upper part (y 2.4-2.8 m), so
// through the opening and its curtains: even ones straight, odd ones with a corner anywhere
// at y 0.9-2.1 m (often inside a curtain's circle).
std::vector<std::vector<Vec>> crossings(const Scene& scene, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<Vec>> paths;
  while (static_cast<int>(paths.size()) < n) {
    std::vector<Vec> pts{Vec(uniform(rng, 0.3, 3.7), uniform(rng, 0.2, 0.6), 0)};
    if (paths.size() % 2 == 1)
      pts.push_back(Vec(uniform(rng, 0.3, 3.7), uniform(rng, 0.9, 2.1), 0));
    pts.push_back(Vec(uniform(rng, 0.3, 3.7), uniform(rng, 2.4, 2.8), 0));
    if (clearOfWalls(scene, pts)) paths.push_back(pts);
  }
  return paths;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

TEST(PathCostAgreement, PredictedMatchesSimulatedOnRandomCorridorCrossings) {
  const Scene scene = Scene::read(kCorridor);
  ASSERT_EQ(scene.deformables.size(), 2u);
  SetupOptions options;
  options.view = PlanningView::Ignore;
  const SceneSetup setup(scene, options);
  const PathEvaluator eval = setup.evaluator(true);
  const auto& sims = setup.simulators();
  const auto paths = crossings(scene, 20, 1);

  // Per path: the evaluator's costs, and per object the simulated chords of its segments
  // (Eq. 6.2 with SimulatedDeformationCost: what the data sets record).
  std::vector<PathCost> costs(paths.size());
  std::vector<std::vector<double>> chords(paths.size(), std::vector<double>(sims.size(), 0.0));
  auto work = [&](size_t first) {
    for (size_t i = first; i < paths.size(); i += 2) {
      costs[i] = eval.evaluatePoints(paths[i], 0.0);
      for (size_t k = 0; k < sims.size(); ++k)
        for (size_t j = 1; j < paths[i].size(); ++j)
          chords[i][k] += sims[k]->segmentCost(paths[i][j - 1], paths[i][j]).mean;
    }
  };
  std::thread other(work, 1);
  work(0);
  other.join();

  std::vector<double> ratio, wholeRatio;
  for (size_t i = 0; i < paths.size(); ++i) {
    const PathCost& c = costs[i];
    ASSERT_TRUE(c.simulated);
    ASSERT_GT(c.simulatedCost, 0) << "path " << i << " does not touch a curtain";
    ratio.push_back(c.predicted.mean / c.simulatedCost);
    wholeRatio.push_back(c.predicted.mean / c.simulatedWholePath);
    std::printf(
        "path %2zu (%zu segments): predicted %7.2f J, chords %7.2f J, simulated %7.2f J "
        "(whole path %7.2f J)\n",
        i, paths[i].size() - 1, c.predicted.mean, chords[i][0] + chords[i][1], c.simulatedCost,
        c.simulatedWholePath);
    for (size_t k = 0; k < sims.size(); ++k) {
      const ObjectPathCost& o = c.objects[k];
      EXPECT_LE(o.simulatedCost, o.simulatedWholePath * (1 + 1e-12) + 1e-12);
      // A straight path is one chord per object: counted inside the circle, the continuous
      // simulation is that chord's simulation up to the phase of the 1 cm steps (within 3.4 %
      // with GCC; Clang's rounding moves one hard push of the right curtain to 6.9 %).
      if (paths[i].size() == 2 && chords[i][k] > 1.0) {
        EXPECT_NEAR(o.simulatedCost, chords[i][k], 0.1 * chords[i][k])
            << "path " << i << ", " << o.name << ": simulated " << o.simulatedCost << " J, chord "
            << chords[i][k] << " J (whole path " << o.simulatedWholePath << ")";
      }
    }
  }
  const double m = median(ratio);
  std::printf("median predicted / simulated %.3f (whole-path simulation: %.3f)\n", m,
              median(wholeRatio));
  EXPECT_GE(m, 0.8);
  EXPECT_LE(m, 1.25);
}
