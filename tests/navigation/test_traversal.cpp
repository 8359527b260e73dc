#include <gtest/gtest.h>

#include <cmath>

#include "ompl_deform/cost/ObjectLibrary.h"
#include "ompl_deform/navigation/NavigationError.h"
#include "ompl_deform/navigation/TraversalRecorder.h"

using namespace ompl_deform;
using namespace ompl_deform::navigation;

namespace {

Eigen::Isometry3d at(double x, double y, double yaw = 0) {
  Eigen::Isometry3d p(Eigen::Translation3d(x, y, 0));
  p.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return p;
}

LabelledScan scanOf(const std::vector<std::pair<double, BeamClass>>& beams,
                    const Eigen::Vector3d& pose, const Eigen::Isometry3d& object) {
  LabelledScan s;
  s.robotPose = s.scan.pose = pose;
  s.objectPose = object;
  for (const auto& [range, label] : beams) {
    Beam b;
    b.range = b.trueRange = range;
    b.label = label;
    s.scan.beams.push_back(b);
  }
  return s;
}

// A 4 m x 3 m map with a wall (0.1 m thick) along y = 0, open elsewhere (beams leave the map) with
// the curtain across it at x = 2 (turned by 90 degrees: its width along y), the robot crossing it
// along +x.
struct Room {
  OccupancyGridConstPtr map;
  TraversalRecorder recorder;
  std::vector<Eigen::Vector2d> trajectory{{1.3, 1.5}, {2.5, 1.5}};
};

Room room(unsigned people = 0) {
  auto map = std::make_shared<OccupancyGrid>(80, 60, 0.05, Eigen::Vector3d::Zero());
  map->fillRectangle({0, 0}, {4, 0.1}, OccupancyGrid::Cell::Occupied);
  const auto curtain =
      std::make_shared<const cost::DeformableObject>(cost::ObjectLibrary::make("curtain"));
  auto sim = std::make_shared<const cost::ContactSimulator>(
      curtain, cost::RobotShape::cylinder(0.15, -0.75, 0.75));
  LaserSettings laser;
  laser.beams = 90;
  laser.rangeNoise = 0.01;
  TraversalSettings settings;
  settings.scanSpacing = 0.1;
  settings.people = people;
  settings.personRange = 1.2;
  return {map, TraversalRecorder(map, {{sim, at(2.0, 1.5, M_PI / 2)}}, 0, laser, settings)};
}

}  // namespace

TEST(TraversalLearning, LearntCountsEqualEq65OnAHandMadeLog) {
  // Two scans of three beams from the same cell, one from another cell, one off the model.
  const auto D = BeamClass::Deformable, M = BeamClass::Map, N = BeamClass::Nothing,
             P = BeamClass::Person;
  const Eigen::Isometry3d object = at(2, 0);
  Traversal a, b;
  a.direction = b.direction = 0;
  a.scans.push_back(scanOf({{0.4, D}, {3, M}, {1.0, D}}, {1.55, 0.05, 0}, object));
  a.scans.push_back(scanOf({{8.0, N}, {3, M}, {1.2, D}}, {1.56, 0.02, 0.1}, object));
  b.scans.push_back(scanOf({{0.7, P}, {0.5, D}, {2.0, M}}, {2.25, 0.05, 0}, object));
  b.scans.push_back(scanOf({{0.7, D}, {0.5, D}, {2.0, D}}, {2.25, 0.05, M_PI}, object));
  const DeformableSensorModel m = learnSensorModel({a, b}, 0.1, 1.0);
  EXPECT_EQ(m.beams(), 3u);
  EXPECT_EQ(m.direction(), 0.0);
  // Cell of (1.55, 0.05) relative (-0.45, 0.05): ix = 5, iy = 10 on the 20 x 20 grid.
  const long c1 = 10 * 20 + 5, c2 = 10 * 20 + 12;
  EXPECT_EQ(m.cellOf({1.56, 0.02, 0.1}, object), c1);
  EXPECT_EQ(m.cellOf({2.25, 0.05, 0}, object), c2);
  EXPECT_EQ(m.entries(), 6u);  // the heading-pi scan is not counted
  // By hand: beam 0 in c1 hit 1 of 2 (prior 1/2, mean 0.4); beam 1 never; beam 2 hit 2 of 2
  // with ranges 1.0 and 1.2 (mean 1.1, variance 0.01).
  EXPECT_EQ(m.stats(c1, 0).hit, 1u);
  EXPECT_EQ(m.stats(c1, 0).miss, 1u);
  EXPECT_DOUBLE_EQ(m.prior(c1, 0), 0.5);
  EXPECT_DOUBLE_EQ(m.prior(c1, 1), 0.0);
  EXPECT_DOUBLE_EQ(m.prior(c1, 2), 1.0);
  double mean = 0, var = 0;
  ASSERT_TRUE(m.gaussian(c1, 2, mean, var));
  EXPECT_NEAR(mean, 1.1, 1e-12);
  EXPECT_NEAR(var, 0.01, 1e-12);
  // c2: the person beam is a miss, beam 1 a hit, beam 2 a miss.
  EXPECT_EQ(m.stats(c2, 0).miss, 1u);
  EXPECT_EQ(m.stats(c2, 0).hit, 0u);
  EXPECT_DOUBLE_EQ(m.prior(c2, 1), 1.0);
  EXPECT_DOUBLE_EQ(m.prior(c2, 2), 0.0);
  EXPECT_THROW(learnSensorModel({}, 0.1, 1.0), NavigationError);
  EXPECT_THROW(learnSensorModel({Traversal{}}, 0.1, 1.0), NavigationError);
}

TEST(TraversalLearning, RecordingsAreDeterministicForASeed) {
  const Room r = room(1);
  const auto x = r.recorder.record(r.trajectory, 2, 7);
  const auto y = r.recorder.record(r.trajectory, 3, 7);
  const auto z = r.recorder.record(r.trajectory, 1, 8);
  ASSERT_EQ(x.size(), 2u);
  ASSERT_EQ(y.size(), 3u);
  for (std::size_t t = 0; t < 2; ++t) {
    ASSERT_EQ(x[t].scans.size(), y[t].scans.size());
    for (std::size_t i = 0; i < x[t].scans.size(); ++i) {
      EXPECT_EQ(x[t].scans[i].robotPose, y[t].scans[i].robotPose);
      for (std::size_t k = 0; k < x[t].scans[i].scan.beams.size(); ++k) {
        EXPECT_EQ(x[t].scans[i].scan.beams[k].range, y[t].scans[i].scan.beams[k].range);
        EXPECT_EQ(x[t].scans[i].scan.beams[k].label, y[t].scans[i].scan.beams[k].label);
      }
    }
  }
  // Another seed or another traversal: another path.
  EXPECT_NE(x[0].path[0], z[0].path[0]);
  EXPECT_NE(x[0].path[0], x[1].path[0]);
  // Scans every 0.1 m over the 1.2 m, end included; the path's perturbation is small.
  EXPECT_EQ(x[0].scans.size(), 13u);
  EXPECT_LT((x[0].path[0] - r.trajectory[0]).norm(), 0.3);
  EXPECT_NEAR(x[0].direction, -M_PI / 2, 1e-12);  // world +x in the curtain's frame
}

TEST(TraversalLearning, LabelsAgreeWithTheGeometry) {
  const Room r = room(2);
  const auto recs = r.recorder.record(r.trajectory, 2, 3);
  unsigned counts[4] = {0, 0, 0, 0};
  for (const auto& t : recs) {
    ASSERT_EQ(t.people.size(), 2u);
    for (const auto& s : t.scans) {
      const double speed = r.recorder.objects()[0].simulator->settings().speed;
      const double time = (s.robotPose.head<2>() - t.path[0]).norm() / speed;
      for (const auto& b : s.scan.beams) {
        ++counts[static_cast<int>(b.label)];
        EXPECT_NEAR(b.range, b.trueRange, 0.06);  // 6 sd of the range noise
        const double a = s.scan.pose.z() + b.angle;
        const Eigen::Vector2d end =
            s.scan.pose.head<2>() + b.trueRange * Eigen::Vector2d(std::cos(a), std::sin(a));
        // Just past the end point: the cell of what was hit.
        const Eigen::Vector2d past = end + 1e-6 * Eigen::Vector2d(std::cos(a), std::sin(a));
        if (b.label == BeamClass::Map) {
          EXPECT_FALSE(r.map->isFreeAt(past)) << end.transpose();
        } else if (b.label == BeamClass::Deformable) {
          // The curtain spans y in [1.0, 2.0] at x = 2, pushed at most to the robot's front at the
          // end.
          EXPECT_GE(end.x(), 2.0 - 0.011);
          EXPECT_LE(end.x(), 2.5 + 0.15 + 0.02);
          EXPECT_LE(std::abs(end.y() - 1.5), 0.52);
        } else if (b.label == BeamClass::Person) {
          double d = 1e9;
          for (std::size_t k = 0; k < t.people.size(); ++k) {
            Person p = t.people[k];
            p.position +=
                t.speeds[k] * time * Eigen::Vector2d(std::cos(p.heading), std::sin(p.heading));
            const auto [l, rr] = p.legs();
            d = std::min({d, (end - l).norm(), (end - rr).norm()});
          }
          EXPECT_NEAR(d, 0.06, 1e-6);  // on a leg's circle
        } else {
          EXPECT_EQ(b.trueRange, r.recorder.laser().maxRange);
        }
      }
    }
    for (const auto& p : t.people) EXPECT_TRUE(r.map->isFreeAt(p.position));
  }
  // Every class was seen.
  for (unsigned c : counts) EXPECT_GT(c, 0u);
}

TEST(TraversalLearning, BadInputIsRejected) {
  const Room r = room();
  std::mt19937 rng(1);
  EXPECT_THROW(r.recorder.record({{1, 1}}, rng), NavigationError);
  EXPECT_THROW(r.recorder.record({{1, 1}, {1, 1}}, rng), NavigationError);
  TraversalSettings bad;
  bad.scanSpacing = 0;
  EXPECT_THROW(TraversalRecorder(r.map, r.recorder.objects(), 0, {}, bad), NavigationError);
  EXPECT_THROW(TraversalRecorder(r.map, r.recorder.objects(), 1, {}), NavigationError);
  EXPECT_THROW(TraversalRecorder(r.map, {}, 0, {}), NavigationError);
}
