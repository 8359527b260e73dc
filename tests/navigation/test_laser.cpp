#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ompl_deform/cost/ObjectLibrary.h"
#include "ompl_deform/cost/RobotShape.h"
#include "ompl_deform/navigation/DeformedSection.h"
#include "ompl_deform/navigation/LaserSimulator.h"
#include "ompl_deform/navigation/NavigationError.h"

using namespace ompl_deform;
using navigation::BeamClass;
using navigation::DeformedSection;
using navigation::LaserSimulator;
using navigation::OccupancyGrid;
using navigation::Segment;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::Vector2d unit(double a) { return {std::cos(a), std::sin(a)}; }

/** First non-free cell along the ray by marching in steps of \p h (independent of the cell
    traversal). */
double marchMap(const OccupancyGrid& m, const Eigen::Vector2d& o, const Eigen::Vector2d& d,
                double maxRange, double h) {
  for (double t = 0; t <= maxRange; t += h) {
    long ix, iy;
    if (!m.cellOf(o + d * t, ix, iy)) continue;
    if (!m.isFree(ix, iy)) return t;
  }
  return kInf;
}

}  // namespace

TEST(LaserGeometry, RayCircleMatchesClosedForm) {
  EXPECT_NEAR(LaserSimulator::rayCircle({0, 0}, {1, 0}, {5, 0.3}, 0.5), 4.6, 1e-12);
  EXPECT_EQ(LaserSimulator::rayCircle({0, 0}, {1, 0}, {5, 0.6}, 0.5), kInf);  // passes by
  EXPECT_EQ(LaserSimulator::rayCircle({0, 0}, {-1, 0}, {5, 0}, 0.5), kInf);   // behind
  EXPECT_EQ(LaserSimulator::rayCircle({5, 0.1}, {1, 0}, {5, 0}, 0.5), 0.0);   // inside
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector2d o(u(rng), u(rng)), c(u(rng), u(rng));
    const double r = 0.1 + std::abs(u(rng)) / 3;
    if ((o - c).norm() <= r) continue;
    const Eigen::Vector2d d = unit(u(rng));
    const double t = LaserSimulator::rayCircle(o, d, c, r);
    // Perpendicular distance of the centre to the ray's line and its foot.
    const double foot = (c - o).dot(d);
    const double perp = std::abs((c - o).x() * d.y() - (c - o).y() * d.x());
    if (foot > 0 && perp < r) {
      ASSERT_TRUE(std::isfinite(t));
      EXPECT_NEAR(t, foot - std::sqrt(r * r - perp * perp), 1e-9);
      EXPECT_NEAR((o + d * t - c).norm(), r, 1e-9);
    } else {
      EXPECT_EQ(t, kInf);
    }
  }
}

TEST(LaserGeometry, RaySegmentMatchesClosedForm) {
  const Segment wall{{2, -1}, {2, 1}};
  EXPECT_NEAR(LaserSimulator::raySegment({0, 0}, {1, 0}, wall), 2.0, 1e-12);
  EXPECT_NEAR(LaserSimulator::raySegment({0, 0}, unit(M_PI / 8), wall), 2 / std::cos(M_PI / 8),
              1e-12);
  EXPECT_EQ(LaserSimulator::raySegment({0, 0}, unit(M_PI / 4), wall), kInf);  // above its end
  EXPECT_EQ(LaserSimulator::raySegment({0, 0}, {0, 1}, wall), kInf);          // parallel
  EXPECT_EQ(LaserSimulator::raySegment({3, 0}, {1, 0}, wall), kInf);          // behind
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int k = 0; k < 200; ++k) {
    const Segment s{{u(rng), u(rng)}, {u(rng), u(rng)}};
    const Eigen::Vector2d o(u(rng), u(rng));
    // A ray aimed at a random point of the segment hits it at that point.
    const double f = (u(rng) + 3) / 6;
    const Eigen::Vector2d target = s.a + (s.b - s.a) * f;
    const Eigen::Vector2d d = (target - o).normalized();
    EXPECT_NEAR(LaserSimulator::raySegment(o, d, s), (target - o).norm(), 1e-7);
  }
}

TEST(LaserGeometry, MapRaysHitTheFirstOccupiedCellBoundary) {
  auto map = std::make_shared<OccupancyGrid>(100, 60, 0.05);
  map->fillRectangle({3.0, 0}, {3.05, 3.0}, OccupancyGrid::Cell::Occupied);  // cells x 3.0-3.1
  const LaserSimulator laser(map);
  for (double a = -0.5; a <= 0.5; a += 0.05)
    EXPECT_NEAR(laser.rayMap({1.0, 1.52}, unit(a), 8), 2.0 / std::cos(a), 1e-9) << a;
  EXPECT_EQ(laser.rayMap({1.0, 1.52}, {-1, 0}, 8), kInf);         // leaves the map
  EXPECT_EQ(laser.rayMap({1.0, 1.52}, {1, 0}, 1.5), kInf);        // beyond max range
  EXPECT_NEAR(laser.rayMap({-1.0, 1.52}, {1, 0}, 8), 4.0, 1e-9);  // enters from outside
  // Random maps, rotated, against marching in 1e-4 m steps.
  std::mt19937 rng(8);
  for (int trial = 0; trial < 5; ++trial) {
    auto m = std::make_shared<OccupancyGrid>(40, 30, 0.1, Eigen::Vector3d(0.3, -0.2, 0.4 * trial));
    for (int k = 0; k < 40; ++k) m->set(rng() % 40, rng() % 30, OccupancyGrid::Cell::Occupied);
    const LaserSimulator l(m);
    for (int k = 0; k < 30; ++k) {
      const Eigen::Vector2d o = m->cellCentre(rng() % 40, rng() % 30);
      if (!m->isFreeAt(o)) continue;
      const Eigen::Vector2d d = unit((rng() % 6283) / 1000.0);
      const double t = l.rayMap(o, d, 5.0), ref = marchMap(*m, o, d, 5.0, 1e-4);
      if (std::isinf(ref)) {
        EXPECT_TRUE(std::isinf(t) || t > 5.0 - 1e-3);
      } else {
        EXPECT_NEAR(t, ref, 1.1e-4);
      }
    }
  }
}

TEST(LaserScanner, LabelsBeamsByWhatTheyHit) {
  auto map = std::make_shared<OccupancyGrid>(200, 100, 0.05);
  map->fillRectangle({8.0, 0}, {10, 5}, OccupancyGrid::Cell::Occupied);  // wall from x = 7.95
  navigation::LaserSettings settings;
  settings.maxRange = 8.0;
  settings.mountOffset = {0.1, 0};
  LaserSimulator laser(map, settings);
  navigation::Person person;
  person.position = {4.0, 2.5};
  person.heading = M_PI / 2;  // legs side by side along x... across the walking direction
  laser.setPeople({person});
  laser.setDeformableSections({Segment{{2.0, 1.0}, {2.0, 1.8}}});
  const auto scan = laser.scan({1.0, 2.5, 0.0});
  ASSERT_EQ(scan.beams.size(), 180u);
  EXPECT_NEAR(scan.beams.front().angle, -89.5 * M_PI / 180, 1e-12);
  EXPECT_NEAR(scan.beams.back().angle, 89.5 * M_PI / 180, 1e-12);
  EXPECT_NEAR(scan.pose.x(), 1.1, 1e-12);
  const auto [l1, l2] = person.legs();
  int people = 0, deformable = 0, nothing = 0, walls = 0;
  for (const auto& b : scan.beams) {
    const Eigen::Vector2d o(1.1, 2.5), d = unit(b.angle);
    const double leg = std::min(LaserSimulator::rayCircle(o, d, l1, 0.06),
                                LaserSimulator::rayCircle(o, d, l2, 0.06));
    const double cur = LaserSimulator::raySegment(o, d, Segment{{2.0, 1.0}, {2.0, 1.8}});
    const double wall = laser.rayMap(o, d, 8.0);
    const double best = std::min({leg, cur, wall});
    EXPECT_DOUBLE_EQ(b.range, b.trueRange);  // no noise without a generator
    if (best > 8.0) {
      EXPECT_EQ(b.label, BeamClass::Nothing);
      EXPECT_EQ(b.range, 8.0);
      ++nothing;
    } else {
      EXPECT_NEAR(b.range, best, 1e-12);
      EXPECT_EQ(b.label, best == leg   ? BeamClass::Person
                         : best == cur ? BeamClass::Deformable
                                       : BeamClass::Map);
    }
    people += b.label == BeamClass::Person;
    deformable += b.label == BeamClass::Deformable;
    walls += b.label == BeamClass::Map;
  }
  EXPECT_GT(walls, 0);
  EXPECT_GT(people, 0);
  EXPECT_GT(deformable, 0);
  EXPECT_GT(nothing, 0);
  // The beam straight ahead (angle 0.5 deg) hits the person's near leg; with the legs along
  // x the near one is at x = 4 - 0.125.
  EXPECT_EQ(scan.beams[90].label, BeamClass::Person);
  EXPECT_NEAR(scan.beams[90].range, 4.0 - 0.125 - 0.06 - 1.1, 0.01);
  EXPECT_THROW(LaserSimulator(map,
                              [] {
                                navigation::LaserSettings s;
                                s.beams = 0;
                                return s;
                              }()),
               navigation::NavigationError);
}

TEST(LaserScanner, RangeNoiseIsGaussianWithTheSetDeviation) {
  auto map = std::make_shared<OccupancyGrid>(100, 100, 0.05);
  map->fillRectangle({4.0, 0}, {5, 5}, OccupancyGrid::Cell::Occupied);
  navigation::LaserSettings settings;
  settings.beams = 1;
  settings.fov = 0.01;
  settings.rangeNoise = 0.02;
  const LaserSimulator laser(map, settings);
  std::mt19937 rng(12);
  double sum = 0, sq = 0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    const auto b = laser.scan({1.0, 2.52, 0.0}, &rng).beams[0];
    EXPECT_NEAR(b.trueRange, 3.0, 1e-9);  // the wall's cells start at x = 4
    sum += b.range - b.trueRange;
    sq += (b.range - b.trueRange) * (b.range - b.trueRange);
  }
  EXPECT_NEAR(sum / n, 0.0, 0.002);                   // 5 standard errors
  EXPECT_NEAR(std::sqrt(sq / n), 0.02, 0.02 * 0.06);  // 5 standard errors of the sd
}

TEST(DeformedSection, RestCurtainCutIsItsOutline) {
  const auto curtain =
      std::make_shared<const cost::DeformableObject>(cost::ObjectLibrary::make("curtain"));
  const auto& nodes = curtain->mesh.nodes();
  Eigen::VectorXd x(3 * nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) x.segment<3>(3 * i) = nodes[i];
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translate(Eigen::Vector3d(4.0, 1.8, 0.0));
  pose.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  const auto segs = DeformedSection::cut(curtain->mesh.surface(), x, pose, 0.05);
  double length = 0;
  for (const auto& s : segs) {
    length += (s.b - s.a).norm();
    for (const Eigen::Vector2d& p : {s.a, s.b}) {
      // The 1 m x 2 cm slab turned by 90 degrees: |x - 4| <= 0.01, |y - 1.8| <= 0.5.
      EXPECT_LE(std::abs(p.x() - 4.0), 0.01 + 1e-9);
      EXPECT_LE(std::abs(p.y() - 1.8), 0.5 + 1e-9);
    }
  }
  EXPECT_NEAR(length, 2 * (1.0 + 0.02), 1e-9);
  EXPECT_TRUE(DeformedSection::cut(curtain->mesh.surface(), x, pose, 5.0).empty());
}

TEST(DeformedSection, TheRobotPushesTheCurtainSectionAside) {
  const auto curtain =
      std::make_shared<const cost::DeformableObject>(cost::ObjectLibrary::make("curtain"));
  // The data sets' robot: a vertical cylinder of r = 0.15 m over the curtain's height.
  const auto sim = std::make_shared<const cost::ContactSimulator>(
      curtain, cost::RobotShape::cylinder(0.15, -1.0, 1.0));
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translate(Eigen::Vector3d(2.0, 1.0, 0.0));
  // Straight through the middle of the curtain (along its normal, world +y), ending with the
  // robot's centre 0.1 m behind the curtain's plane.
  const std::vector<Eigen::Vector3d> path{{2.0, 0.6, 0.0}, {2.0, 1.1, 0.0}};
  const navigation::DeformedSection section(sim, pose, path, -0.3);
  ASSERT_GT(section.frameCount(), 0u);
  auto maxY = [](const std::vector<Segment>& segs) {
    double m = -1e9;
    for (const auto& s : segs) m = std::max({m, s.a.y(), s.b.y()});
    return m;
  };
  EXPECT_LE(maxY(section.restSection()), 1.01 + 1e-9);
  EXPECT_LE(maxY(section.sectionAt(0.0)), 1.01 + 1e-9);  // at rest before the robot arrives
  // At the end the section near x = 2 lies on or beyond the robot's front, about 1.1 + 0.15 m
  // minus what slides off the disc; no section point stays inside the robot's disc.
  const auto end = section.sectionAt(0.5);
  EXPECT_GT(maxY(end), 1.15);
  for (const auto& s : end)
    for (const Eigen::Vector2d& p : {s.a, s.b})
      EXPECT_GE((p - Eigen::Vector2d(2.0, 1.1)).norm(), 0.15 - 0.02) << p.transpose();
}
