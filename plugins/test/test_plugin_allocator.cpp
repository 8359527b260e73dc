// The MoveIt-shaped allocator and the node's ROS-free planner: planning with the installed
// objective, and every kind of bad parameter or request as a clear error or failed plan.
#include <gtest/gtest.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>

#include <ompl_deform/planning/CollisionWorld.h>
#include <ompl_deform/planning/DeformableStateValidityChecker.h>

#include "PluginTestScene.h"
#include "ompl_deform_plugins/DeformationPlanner.h"
#include "ompl_deform_plugins/OccupancyGrid.h"
#include "ompl_deform_plugins/PlannerAllocator.h"
#include "ompl_deform_plugins/PluginError.h"
#include "ompl_deform_plugins/RoadmapPlanner.h"

namespace ob = ompl::base;
namespace odp = ompl_deform::planning;
using namespace ompl_deform_plugins;

namespace {

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

ParameterMap corridorConfig() {
  return {{"type", "ompl_deform_plugins/DeformationPRMstar"},
          {"scene", test::corridorScene()},
          {"alpha", "0.8"}};
}

Eigen::Isometry3d at(double x, double y) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = Eigen::Vector3d(x, y, 0);
  return p;
}

}  // namespace

TEST(PlannerAllocator, InstallsTheDeformationObjectiveAndSolves) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(3);
  auto ss = test::corridorSetup();
  const ob::SpaceInformationPtr& si = ss->getSpaceInformation();
  const auto scene = odp::Scene::read(test::corridorScene());
  ss->setStateValidityChecker(std::make_shared<odp::DeformableStateValidityChecker>(
      si, odp::makeCollisionWorld(scene), scene.planeHeight));
  // As MoveIt does: path length on the problem definition before the planner sees it.
  ss->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
  ParameterMap config = corridorConfig();
  config["max_nearest_neighbors"] = "12";
  const ob::PlannerPtr planner =
      allocateDeformationPlanner(si, "corridor[DeformationPRMstar]", config);
  EXPECT_EQ(planner->getName(), "corridor[DeformationPRMstar]");
  ss->setPlanner(planner);
  ss->setup();
  auto* objective =
      dynamic_cast<odp::DeformationCostObjective*>(ss->getOptimizationObjective().get());
  ASSERT_NE(objective, nullptr);
  EXPECT_DOUBLE_EQ(objective->alpha(), 0.8);
  EXPECT_EQ(objective->objects().size(), 2u);
  std::string value;
  ASSERT_TRUE(planner->params().getParam("max_nearest_neighbors", value));
  EXPECT_EQ(value, "12");
  const ob::PlannerStatus status = ss->solve(ob::plannerOrTerminationCondition(
      ob::timedPlannerTerminationCondition(20.0),
      ob::exactSolnPlannerTerminationCondition(ss->getProblemDefinition())));
  ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(test::pathValid(*si, ss->getSolutionPath()));
}

TEST(PlannerAllocator, BadParametersAreClearErrors) {
  auto si = test::corridorSetup()->getSpaceInformation();
  ParameterMap c = corridorConfig();
  c["no_such_parameter"] = "1";
  std::string e = errorOf([&] { allocateDeformationPlanner(si, "p", c); });
  EXPECT_NE(e.find("unknown parameter 'no_such_parameter'"), std::string::npos) << e;
  EXPECT_NE(e.find("max_nearest_neighbors"), std::string::npos) << e;
  c = corridorConfig();
  c.erase("scene");
  e = errorOf([&] { allocateDeformationPlanner(si, "p", c); });
  EXPECT_NE(e.find("missing parameter 'scene'"), std::string::npos) << e;
  for (const char* bad : {"abc", "1.5", "nan", ""}) {
    c = corridorConfig();
    c["alpha"] = bad;
    e = errorOf([&] { allocateDeformationPlanner(si, "p", c); });
    EXPECT_NE(e.find("planner p: parameter 'alpha' must be a number in [0, 1], got '" +
                     std::string(bad) + "'"),
              std::string::npos)
        << bad << ": " << e;
  }
  c = corridorConfig();
  c["scene"] = "/nonexistent/scene.yaml";
  e = errorOf([&] { allocateDeformationPlanner(si, "p", c); });
  EXPECT_NE(e.find("/nonexistent/scene.yaml"), std::string::npos) << e;
  c = corridorConfig();
  c["threads"] = "many";
  e = errorOf([&] { allocateDeformationPlanner(si, "p", c); });
  EXPECT_NE(e.find("threads"), std::string::npos) << e;
}

class RoadmapPlannerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(1);
    RoadmapPlannerOptions o;
    o.scene = test::corridorScene();
    o.milestones = 400;
    planner_ = std::make_unique<RoadmapPlanner>(o);
  }
  static void TearDownTestSuite() { planner_.reset(); }
  static std::unique_ptr<RoadmapPlanner> planner_;
};
std::unique_ptr<RoadmapPlanner> RoadmapPlannerTest::planner_;

TEST_F(RoadmapPlannerTest, BadRequestsFailWithAMessageAndTheNextRequestWorks) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    Eigen::Isometry3d start, goal;
    double alpha, risk;
    const char* expect;
  };
  Eigen::Isometry3d nanRotation = at(1.4, 0.4);
  nanRotation.linear()(0, 0) = nan;
  const Case cases[] = {
      {at(nan, 0.4), at(1.4, 2.6), 0.5, 0, "start pose is not finite"},
      {at(1.4, 0.4), at(1.4, nan), 0.5, 0, "goal pose is not finite"},
      {nanRotation, at(1.4, 2.6), 0.5, 0, "start pose is not finite"},
      {at(1.4, 0.4), at(5.0, 2.6), 0.5, 0, "outside the bounds"},
      {at(0.45, 1.5), at(1.4, 2.6), 0.5, 0, "start (0.45, 1.5, 0) is in collision"},
      {at(1.4, 0.4), at(3.55, 1.5), 0.5, 0, "goal (3.55, 1.5, 0) is in collision"},
      {at(1.4, 0.4), at(1.4, 2.6), 1.5, 0, "alpha must be in [0, 1]"},
      {at(1.4, 0.4), at(1.4, 2.6), nan, 0, "alpha must be in [0, 1]"},
      {at(1.4, 0.4), at(1.4, 2.6), 0.5, -1, "risk factor must be finite"},
  };
  for (const Case& c : cases) {
    const RoadmapPlan plan = planner_->plan(c.start, c.goal, c.alpha, c.risk);
    EXPECT_FALSE(plan.success) << c.expect;
    EXPECT_TRUE(plan.poses.empty());
    EXPECT_NE(plan.message.find(c.expect), std::string::npos) << plan.message;
  }
  const RoadmapPlan ok = planner_->plan(at(1.4, 0.4), at(1.4, 2.6), 0.5, 0);
  ASSERT_TRUE(ok.success) << ok.message;
  EXPECT_GE(ok.poses.size(), 2u);
  EXPECT_NEAR(ok.poses.front().translation().y(), 0.4, 1e-9);
  EXPECT_NEAR(ok.poses.back().translation().y(), 2.6, 0.05);
  EXPECT_EQ(planner_->roadmapBuilds(), 1u);
}

TEST_F(RoadmapPlannerTest, AlphaChangesTheRouteWithoutRebuildingTheRoadmap) {
  const RoadmapPlan low = planner_->plan(at(1.4, 0.4), at(1.4, 2.6), 0.2, 0);
  const std::size_t milestones = planner_->milestoneCount();
  const RoadmapPlan high = planner_->plan(at(1.4, 0.4), at(1.4, 2.6), 0.8, 0);
  ASSERT_TRUE(low.success && high.success) << low.message << " / " << high.message;
  EXPECT_EQ(planner_->milestoneCount(), milestones);
  EXPECT_EQ(planner_->roadmapBuilds(), 1u);
  // A higher price of deformation: no more deformation, no shorter path.
  EXPECT_LE(high.predictedDeformation, low.predictedDeformation + 1e-9);
  EXPECT_GE(high.length, low.length - 1e-9);
}

namespace {

/** A 40 x 30 grid of 0.1 m cells over the corridor with rows 3 and 4 occupied from x = 2.0 m
    to 2.9 m (cells 20 .. 28), i.e. the box [2.0, 2.9] x [0.3, 0.5]. */
OccupancyGrid corridorGrid() {
  OccupancyGrid g;
  g.width = 40;
  g.height = 30;
  g.resolution = 0.1;
  g.data.assign(std::size_t(g.width) * g.height, 0);
  for (std::uint32_t row : {3u, 4u})
    for (std::uint32_t col = 20; col <= 28; ++col) g.data[row * g.width + col] = 100;
  g.data[5 * g.width + 30] = -1;  // unknown: free
  g.data[6 * g.width + 30] = 64;  // below the threshold: free
  return g;
}

}  // namespace

TEST(OccupancyGridScene, OccupiedRunsBecomeBoxes) {
  const auto scene = odp::Scene::read(test::corridorScene());
  const odp::Scene withMap = sceneWithGrid(scene, corridorGrid());
  ASSERT_EQ(withMap.obstacles.size(), scene.obstacles.size() + 2);
  for (std::size_t i = scene.obstacles.size(); i < withMap.obstacles.size(); ++i) {
    const odp::RigidObstacle& box = withMap.obstacles[i];
    EXPECT_NEAR(box.pose.translation().x(), 2.45, 1e-12);
    EXPECT_NEAR(box.size.x(), 0.9, 1e-12);
    EXPECT_NEAR(box.size.y(), 0.1, 1e-12);
    EXPECT_NEAR(box.size.z(), scene.extrusionHeight, 1e-12);
  }
  EXPECT_NEAR(withMap.obstacles[scene.obstacles.size()].pose.translation().y(), 0.35, 1e-12);
  EXPECT_NEAR(withMap.obstacles.back().pose.translation().y(), 0.45, 1e-12);
  // A rotated origin turns the boxes with it: a quarter turn about (4, 0) maps grid x to world y.
  OccupancyGrid turned = corridorGrid();
  turned.origin.translation() = Eigen::Vector3d(4, 0, 0);
  turned.origin.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const odp::Scene t = sceneWithGrid(scene, turned);
  EXPECT_NEAR(t.obstacles.back().pose.translation().x(), 4 - 0.45, 1e-12);
  EXPECT_NEAR(t.obstacles.back().pose.translation().y(), 2.45, 1e-12);
}

TEST(OccupancyGridScene, MalformedMapsAreClearErrors) {
  const auto scene = odp::Scene::read(test::corridorScene());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    std::function<void(OccupancyGrid&)> spoil;
    const char* expect;
  };
  const Case cases[] = {
      {[](OccupancyGrid& g) { g.data.resize(50); }, "40 x 30 cells but 50 values"},
      {[](OccupancyGrid& g) { g.width = 41; }, "41 x 30 cells but 1200 values"},
      {[](OccupancyGrid& g) { g.resolution = 0; }, "resolution must be finite and > 0"},
      {[&](OccupancyGrid& g) { g.resolution = nan; }, "resolution must be finite and > 0"},
      {[&](OccupancyGrid& g) { g.origin.translation().x() = nan; }, "origin is not finite"},
      {[](OccupancyGrid& g) { g.data[7] = 101; }, "cell 7 has value 101"},
      {[](OccupancyGrid& g) { g.width = g.height = 100000; }, "more than 1e8"},
  };
  for (const Case& c : cases) {
    OccupancyGrid g = corridorGrid();
    c.spoil(g);
    const std::string e = errorOf([&] { sceneWithGrid(scene, g); });
    EXPECT_NE(e.find(c.expect), std::string::npos) << c.expect << ": " << e;
  }
}

TEST(OccupancyGridScene, PlannerUsesTheMapAndKeepsItsRoadmapOnABadOne) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(4);
  RoadmapPlannerOptions o;
  o.scene = test::corridorScene();
  o.milestones = 300;
  RoadmapPlanner planner(o);
  OccupancyGrid bad = corridorGrid();
  bad.data.pop_back();
  EXPECT_THROW(planner.setMap(bad), PluginError);
  EXPECT_EQ(planner.roadmapBuilds(), 1u);
  EXPECT_TRUE(planner.plan(at(2.45, 0.4), at(1.4, 2.6), 0.5, 0).success);
  planner.setMap(corridorGrid());
  EXPECT_EQ(planner.roadmapBuilds(), 2u);
  const RoadmapPlan blocked = planner.plan(at(2.45, 0.4), at(1.4, 2.6), 0.5, 0);
  EXPECT_FALSE(blocked.success);
  EXPECT_NE(blocked.message.find("in collision"), std::string::npos) << blocked.message;
  const RoadmapPlan ok = planner.plan(at(1.4, 0.4), at(1.4, 2.6), 0.5, 0);
  ASSERT_TRUE(ok.success) << ok.message;
  // No state of the new path lies in the mapped box (grown by the robot's radius 0.15).
  for (const auto& p : ok.poses) {
    const Eigen::Vector3d x = p.translation();
    EXPECT_FALSE(x.x() > 1.85 && x.x() < 3.05 && x.y() > 0.15 && x.y() < 0.65) << x.transpose();
  }
}
