#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/ScratchFolder.h"
#include "ompl_deform/navigation/BeamClassifier.h"
#include "ompl_deform/navigation/BeamModel.h"
#include "ompl_deform/navigation/DeformableSensorModel.h"
#include "ompl_deform/navigation/ExecutionMonitor.h"
#include "ompl_deform/navigation/NavigationError.h"

namespace fs = std::filesystem;
using namespace ompl_deform::navigation;

namespace {

LaserScan scanOf(const std::vector<std::pair<double, BeamClass>>& beams,
                 const Eigen::Vector3d& pose = Eigen::Vector3d::Zero()) {
  LaserScan s;
  s.pose = pose;
  for (std::size_t i = 0; i < beams.size(); ++i) {
    Beam b;
    b.angle = -M_PI / 2 + (i + 0.5) * M_PI / beams.size();
    b.range = b.trueRange = beams[i].first;
    b.label = beams[i].second;
    s.beams.push_back(b);
  }
  return s;
}

Eigen::Isometry3d at(double x, double y) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, 0));
}

}  // namespace

TEST(DeformableSensorModel, Eq65CountsOfAHandMadeLog) {
  DeformableSensorModel m(0.1, 1.0, 3, 0.0);
  const Eigen::Vector3d pose(1.55, 0.05, 0.0);  // (-0.45, 0.05) from the object at (2, 0)
  const auto D = BeamClass::Deformable, M = BeamClass::Map, N = BeamClass::Nothing;
  EXPECT_TRUE(m.add(scanOf({{0.4, D}, {3, M}, {1.0, D}}), pose, at(2, 0)));
  EXPECT_TRUE(m.add(scanOf({{0.6, D}, {3, M}, {1.0, D}}), pose, at(2, 0)));
  EXPECT_TRUE(m.add(scanOf({{8.0, N}, {3, M}, {1.0, D}}), pose, at(2, 0)));
  EXPECT_TRUE(m.add(scanOf({{2.0, M}, {3, M}, {1.0, D}}), pose, at(2, 0)));
  // Off the trajectory's heading or outside the grid: not counted.
  EXPECT_FALSE(m.add(scanOf({{0.4, D}, {3, M}, {1.0, D}}), {1.55, 0.05, M_PI}, at(2, 0)));
  EXPECT_FALSE(m.add(scanOf({{0.4, D}, {3, M}, {1.0, D}}), {0.5, 0.05, 0.0}, at(2, 0)));
  EXPECT_THROW(m.add(scanOf({{0.4, D}}), pose, at(2, 0)), NavigationError);
  const long cell = m.cellOf(pose, at(2, 0));
  ASSERT_GE(cell, 0);
  EXPECT_EQ(cell, 10 * 20 + 5);  // iy = floor(1.05 / 0.1) = 10, ix = floor(0.55 / 0.1) = 5
  EXPECT_EQ(m.stats(cell, 0).hit, 2u);
  EXPECT_EQ(m.stats(cell, 0).miss, 2u);
  EXPECT_DOUBLE_EQ(m.prior(cell, 0), 0.5);
  EXPECT_DOUBLE_EQ(m.prior(cell, 1), 0.0);
  EXPECT_DOUBLE_EQ(m.prior(cell, 2), 1.0);
  double mean = 0, var = 0;
  ASSERT_TRUE(m.gaussian(cell, 0, mean, var));
  EXPECT_NEAR(mean, 0.5, 1e-12);
  EXPECT_NEAR(var, 0.01, 1e-12);
  EXPECT_FALSE(m.gaussian(cell, 1, mean, var));
  ASSERT_TRUE(m.gaussian(cell, 2, mean, var));
  EXPECT_EQ(var, DeformableSensorModel::kMinVariance);
  EXPECT_NEAR(m.likelihood(cell, 0, 0.5), 1 / std::sqrt(2 * M_PI * 0.01), 1e-12);
  // The model moves with the object: the same relative pose finds the same cell.
  EXPECT_EQ(m.cellOf({5.55, 3.05, 0.0}, at(6, 3)), cell);

  const fs::path file = ompl_deform::test::processScratch().file("sensor");
  m.write(file.string());
  const DeformableSensorModel r = DeformableSensorModel::read(file.string());
  EXPECT_EQ(r.entries(), m.entries());
  for (unsigned b = 0; b < 3; ++b) {
    EXPECT_EQ(r.stats(cell, b).hit, m.stats(cell, b).hit);
    EXPECT_EQ(r.stats(cell, b).miss, m.stats(cell, b).miss);
    EXPECT_EQ(r.stats(cell, b).sumSq, m.stats(cell, b).sumSq);
  }
  std::ofstream(file) << "ompl_deform_sensor_model 9\n";
  EXPECT_THROW(DeformableSensorModel::read(file.string()), NavigationError);
  std::ofstream(file) << "ompl_deform_sensor_model 1\n0.1 1 3 0 2\n205 0 1 1 0.5 0.25\n";
  try {
    DeformableSensorModel::read(file.string());
    ADD_FAILURE() << "truncated file accepted";
  } catch (const NavigationError& e) {
    EXPECT_NE(std::string(e.what()).find(":4: unexpected end"), std::string::npos) << e.what();
  }
  fs::remove(file);
}

TEST(BeamModel, IsADistributionOverTheRange) {
  const BeamModel model({}, 8.0);
  for (double expected : {0.7, 3.0, 8.0}) {
    double sum = 0;
    const double dz = 1e-4;
    for (double z = dz / 2; z < 8.0; z += dz) sum += model.probability(z, expected) * dz;
    sum += model.parameters().zMax;  // point mass at the max range
    EXPECT_NEAR(sum, 1.0, 2e-3) << expected;
  }
  EXPECT_THROW(BeamModel({0.5, 0.1, 0.1, 0.1, 0.05, 1.0}, 8.0), NavigationError);
}

TEST(BeamClassifier, Eq64MatchesHandComputedProbabilities) {
  EXPECT_DOUBLE_EQ(BeamClassifier::posterior(0.8, 0.5, 0.2), 0.8);
  EXPECT_NEAR(BeamClassifier::posterior(2.0, 0.1, 0.5), 0.2 / 0.65, 1e-15);
  EXPECT_EQ(BeamClassifier::posterior(0, 0, 0), 0.0);
  // A learnt cell: beam 0 saw the curtain at 0.4 and 0.6 m half of the time.
  auto m = std::make_shared<DeformableSensorModel>(0.1, 1.0, 3, 0.0);
  const Eigen::Vector3d pose(1.55, 0.05, 0.0);
  const auto D = BeamClass::Deformable, M = BeamClass::Map;
  m->add(scanOf({{0.4, D}, {3, M}, {1, M}}, pose), pose, at(2, 0));
  m->add(scanOf({{0.6, D}, {3, M}, {1, M}}, pose), pose, at(2, 0));
  m->add(scanOf({{3.0, M}, {3, M}, {1, M}}, pose), pose, at(2, 0));
  m->add(scanOf({{3.0, M}, {3, M}, {1, M}}, pose), pose, at(2, 0));
  LaserSettings settings;
  settings.beams = 3;
  auto empty = std::make_shared<LaserSimulator>(nullptr, settings);  // no static obstacles
  const BeamClassifier classifier(empty, BeamModel({}, 8.0), {{m, at(2, 0)}});
  const auto p = classifier.probabilities(scanOf({{0.5, M}, {3, M}, {1, M}}, pose), pose);
  // p(z|c) = N(0.5; 0.5, 0.01) = 3.98942; prior 0.5; p(z|not c) with nothing expected within
  // 8 m = zShort lambda e^-0.5 / (1 - e^-8) + zRand / 8 = 0.0669234: 0.983502.
  EXPECT_NEAR(p[0], 0.9835015514, 1e-8);
  EXPECT_EQ(p[1], 0.0);  // never deformable there
  const auto c = classifier.classify(scanOf({{0.5, M}, {3, M}, {1, M}}, pose), pose);
  EXPECT_TRUE(c[0]);
  EXPECT_FALSE(c[1]);
  // Far from the learnt mean the static model wins.
  EXPECT_LT(classifier.probabilities(scanOf({{1.5, M}, {3, M}, {1, M}}, pose), pose)[0], 0.5);
}

TEST(ExecutionMonitor, StopsForALegButNotForTheCurtain) {
  auto map = std::make_shared<OccupancyGrid>(100, 100, 0.05, Eigen::Vector3d(-2.5, -2.5, 0));
  map->fillRectangle({0, 0}, {5, 2.05}, OccupancyGrid::Cell::Occupied);  // wall below y = -0.4
  LaserSettings settings;
  settings.beams = 5;
  const LaserSimulator mapScanner(map, settings);
  const ExecutionMonitor monitor;
  const Eigen::Vector3d pose(0, 0, M_PI / 2);  // facing +y: beam 0 points along +x... -x
  // Beams (angles -72, -36, 0, 36, 72 deg from +y).
  auto scan = [&](double r2, BeamClass c2) {
    return scanOf({{8, BeamClass::Nothing},
                   {8, BeamClass::Nothing},
                   {r2, c2},
                   {8, BeamClass::Nothing},
                   {8, BeamClass::Nothing}},
                  pose);
  };
  // A leg 0.4 m ahead: stop.
  auto d =
      monitor.decide(scan(0.4, BeamClass::Person), {false, false, false, false, false}, mapScanner);
  EXPECT_EQ(d.action, ExecutionMonitor::Action::Stop);
  EXPECT_NEAR(d.nearest, 0.4, 1e-12);
  EXPECT_EQ(d.nearestBeam, 2);
  // A curtain beam 0.1 m ahead, classified deformable: go on.
  d = monitor.decide(scan(0.1, BeamClass::Deformable), {false, false, true, false, false},
                     mapScanner);
  EXPECT_EQ(d.action, ExecutionMonitor::Action::Continue);
  // The same beam not classified deformable: stop.
  d = monitor.decide(scan(0.1, BeamClass::Deformable), {false, false, false, false, false},
                     mapScanner);
  EXPECT_EQ(d.action, ExecutionMonitor::Action::Stop);
  // Something unexpected 1.5 m ahead: insert it and replan.
  d = monitor.decide(scan(1.5, BeamClass::Person), {false, false, false, false, false}, mapScanner);
  ASSERT_EQ(d.action, ExecutionMonitor::Action::Replan);
  ASSERT_EQ(d.obstacles.size(), 1u);
  EXPECT_NEAR(d.obstacles[0].y(), 1.5, 1e-9);
  OccupancyGrid copy = *map;
  EXPECT_EQ(ExecutionMonitor::insertObstacles(copy, d.obstacles), 1u);
  EXPECT_FALSE(copy.isFreeAt({0.0, 1.5}));
  // A wall the map explains never stops the robot, even closer than 0.5 m.
  const Eigen::Vector3d down(0, 0, -M_PI / 2);
  const double wall = mapScanner.rayMap({0, 0}, {0, -1}, 8);
  EXPECT_NEAR(wall, 0.45, 1e-9);  // closer than the stop distance
  d = monitor.decide(scanOf({{8, BeamClass::Nothing},
                             {8, BeamClass::Nothing},
                             {wall, BeamClass::Map},
                             {8, BeamClass::Nothing},
                             {8, BeamClass::Nothing}},
                            down),
                     {false, false, false, false, false}, mapScanner);
  EXPECT_EQ(d.action, ExecutionMonitor::Action::Continue);
}

TEST(ExecutionMonitor, ShortRunsOfUnexpectedBeamsDoNotCountWithAMinimumCluster) {
  LaserSettings settings;
  settings.beams = 20;
  const LaserSimulator mapScanner(nullptr, settings);  // nothing expected within range
  std::vector<std::pair<double, BeamClass>> beams(20, {8.0, BeamClass::Nothing});
  beams[3] = {0.3, BeamClass::Deformable};  // one stray curtain beam
  for (int i = 10; i < 14; ++i) beams[i] = {0.4 + 0.01 * (i - 10), BeamClass::Person};  // a leg
  const LaserScan scan = scanOf(beams);
  const std::vector<bool> none(20, false);
  const ExecutionMonitor single(0.5, 0.2, 1), clustered(0.5, 0.2, 3);
  auto d = single.decide(scan, none, mapScanner);
  EXPECT_EQ(d.action, ExecutionMonitor::Action::Stop);
  EXPECT_EQ(d.nearestBeam, 3);
  d = clustered.decide(scan, none, mapScanner);
  EXPECT_EQ(d.action, ExecutionMonitor::Action::Stop);
  EXPECT_EQ(d.nearestBeam, 10);  // the stray beam dropped, the leg kept
  EXPECT_EQ(d.obstacles.size(), 4u);
  beams[10] = beams[11] = {8.0, BeamClass::Nothing};  // the leg's run shrinks to two beams
  d = clustered.decide(scanOf(beams), none, mapScanner);
  EXPECT_EQ(d.action, ExecutionMonitor::Action::Continue);
  EXPECT_THROW(ExecutionMonitor(0.5, 0.2, 0), NavigationError);
}
