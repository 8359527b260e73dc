#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ompl_deform/navigation/MonteCarloLocalization.h"
#include "ompl_deform/navigation/NavigationError.h"

using namespace ompl_deform::navigation;

namespace {

/** A straight corridor 8 m x 2.4 m (walls 0.1 m) with an end wall and two door niches, so
    that both axes are observable. */
std::shared_ptr<OccupancyGrid> corridor() {
  auto m = std::make_shared<OccupancyGrid>(160, 48, 0.05, Eigen::Vector3d::Zero(),
                                           OccupancyGrid::Cell::Occupied);
  m->fillRectangle({0.1, 0.1}, {7.5, 2.3}, OccupancyGrid::Cell::Free);
  m->fillRectangle({2.0, 0.0}, {2.8, 0.1}, OccupancyGrid::Cell::Free);  // niches
  m->fillRectangle({4.5, 2.3}, {5.1, 2.4}, OccupancyGrid::Cell::Free);
  return m;
}

struct RunError {
  double positionError = 0, yawError = 0;
};

/** Drive from (1, 1.2) along +x for 5 m in 0.1 m steps with noisy odometry and noisy scans;
    the beams \p ignored (curtain beams) are left out of the update. */
RunError drive(const std::vector<Segment>& curtain, bool filterDeformable, std::uint32_t seed) {
  auto map = corridor();
  LaserSettings ls;
  ls.rangeNoise = 0.02;
  ls.mountOffset = {0.1, 0};
  auto world = std::make_shared<LaserSimulator>(map, ls);
  world->setDeformableSections(curtain);
  auto mapScanner = std::make_shared<const LaserSimulator>(map, ls);
  MonteCarloLocalization::Settings s;
  s.particles = 300;
  s.beamStride = 6;
  MonteCarloLocalization mcl(mapScanner, BeamModel({}, ls.maxRange), s, seed);
  std::mt19937 rng(seed + 100);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Vector3d truth(1.0, 1.2, 0.0);
  mcl.initialise({1.2, 1.3, 0.08}, {0.3, 0.2, 0.1});
  for (int k = 0; k < 50; ++k) {
    truth.x() += 0.1;
    // Odometry: 3 % scale error plus noise.
    mcl.predict({0.103 + 0.003 * n(rng), 0.002 * n(rng), 0.003 * n(rng)});
    const LaserScan scan = world->scan(truth, &rng);
    std::vector<bool> ignore(scan.beams.size(), false);
    if (filterDeformable)
      for (std::size_t i = 0; i < ignore.size(); ++i)
        ignore[i] = scan.beams[i].label == BeamClass::Deformable;
    mcl.update(scan, ignore);
  }
  const Eigen::Vector3d e = mcl.estimate();
  return {(e.head<2>() - truth.head<2>()).norm(),
          std::abs(std::remainder(e.z() - truth.z(), 2 * M_PI))};
}

}  // namespace

TEST(MonteCarloLocalization, ConvergesOnAStraightCorridorRun) {
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    const RunError r = drive({}, false, seed);
    EXPECT_LT(r.positionError, 0.1) << "seed " << seed;  // started 0.22 m and 0.08 rad off
    EXPECT_LT(r.yawError, 0.05) << "seed " << seed;
  }
}

TEST(MonteCarloLocalization, LeavesDeformableBeamsOut) {
  // A curtain hanging across most of the corridor 1.5 m ahead of the end position, seen by
  // many beams; it is not in the map.
  const std::vector<Segment> curtain{{{7.0, 0.1}, {7.0, 2.0}}};
  const RunError filtered = drive(curtain, true, 4);
  EXPECT_LT(filtered.positionError, 0.1);
  EXPECT_LT(filtered.yawError, 0.05);
  // Beams all ignored: nothing used, weights unchanged.
  auto map = corridor();
  auto scanner = std::make_shared<const LaserSimulator>(map);
  MonteCarloLocalization mcl(scanner, BeamModel({}, 8.0), {});
  mcl.initialise({1, 1.2, 0}, {0.1, 0.1, 0.05});
  const auto before = mcl.weights();
  const LaserScan scan = scanner->scan({1, 1.2, 0});
  EXPECT_EQ(mcl.update(scan, std::vector<bool>(scan.beams.size(), true)), 0u);
  EXPECT_EQ(mcl.weights(), before);
  EXPECT_THROW(MonteCarloLocalization(nullptr, BeamModel({}, 8.0), {}), NavigationError);
}
