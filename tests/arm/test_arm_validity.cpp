#include <gtest/gtest.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include "ArmTestPaths.h"
#include "ompl_deform/arm/ArmError.h"
#include "ompl_deform/arm/ArmMotionValidator.h"
#include "ompl_deform/arm/ArmValidityChecker.h"
#include "ompl_deform/planning/DeformationCostObjective.h"
#include "ompl_deform/planning/DeformationPRMstar.h"
#include "ompl_deform/planning/PlanningError.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using ompl_deform::arm::ArmGeometry;
using ompl_deform::arm::ArmMotionValidator;
using ompl_deform::arm::ArmValidityChecker;
using ompl_deform::arm::RobotModel;
using ompl_deform::planning::RigidObstacle;
using ompl_deform::planning::Scene;
using ompl_deform::planning::ShapeKind;

namespace {

RigidObstacle obstacle(ShapeKind kind, const Eigen::Vector3d& at) {
  RigidObstacle o;
  o.name = "o";
  o.kind = kind;
  o.pose.translation() = at;
  return o;
}

// A wall on the +x side of the arm and a ball that the outstretched arm's tool can reach.
Scene wallScene(double ballX) {
  Scene s;
  s.dimension = 3;
  RigidObstacle wall = obstacle(ShapeKind::Box, {0.6, 0, 0.34});
  wall.size = Eigen::Vector3d(0.1, 0.4, 0.4);
  s.obstacles.push_back(wall);
  RigidObstacle ball = obstacle(ShapeKind::Sphere, {ballX, 0, 0.34});
  ball.radius = 0.05;
  s.obstacles.push_back(ball);
  return s;
}

struct Arm {
  std::shared_ptr<const RobotModel> model = std::make_shared<const RobotModel>(
      RobotModel::readFile(ompl_deform::arm::test::arm7Path(), "base_link", "tcp"));
  ob::StateSpacePtr space = ArmGeometry::makeStateSpace(*model);
  ob::SpaceInformationPtr si = std::make_shared<ob::SpaceInformation>(space);
  std::shared_ptr<const ArmGeometry> geometry =
      std::make_shared<const ArmGeometry>(model, space.get());
};

}  // namespace

TEST(ArmValidity, LinksAgainstObstaclesByHand) {
  Arm a;
  for (const char* backend : {"bullet", "fcl"}) {
    // The tool ends at the tcp, 0.96 m from the shoulder.
    for (double gap : {0.01, -0.01}) {
      const Scene scene = wallScene(-(0.96 + 0.05 + gap));
      const ArmValidityChecker checker(a.si, a.geometry, scene, backend);
      ob::ScopedState<> s(a.space);
      std::vector<double> q(7, 0.0);
      a.geometry->setConfiguration(s.get(), q.data());
      EXPECT_TRUE(checker.isValid(s.get())) << backend;  // straight up
      q[1] = M_PI / 2;                                   // along +x: into the wall
      a.geometry->setConfiguration(s.get(), q.data());
      EXPECT_TRUE(checker.touchesObstacle(s.get())) << backend;
      q[0] = M_PI / 2;  // along +y: free
      a.geometry->setConfiguration(s.get(), q.data());
      EXPECT_FALSE(checker.touchesObstacle(s.get())) << backend;
      q[0] = M_PI;  // along -x: the tool reaches the ball only when the gap is negative
      a.geometry->setConfiguration(s.get(), q.data());
      EXPECT_EQ(checker.touchesObstacle(s.get()), gap < 0) << backend << " gap " << gap;
    }
  }
}

TEST(ArmValidity, BackendsAgreeOnRandomConfigurations) {
  Arm a;
  const Scene scene = wallScene(-0.7);
  const ArmValidityChecker bullet(a.si, a.geometry, scene, "bullet");
  const ArmValidityChecker fcl(a.si, a.geometry, scene, "fcl");
  std::mt19937 rng(5);
  ob::ScopedState<> s(a.space);
  int touching = 0, disagree = 0;
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<double> q(7);
    for (int v = 0; v < 7; ++v)
      q[v] = std::uniform_real_distribution<double>(a.model->variableJoint(v).lower,
                                                    a.model->variableJoint(v).upper)(rng);
    a.geometry->setConfiguration(s.get(), q.data());
    const bool b = bullet.touchesObstacle(s.get());
    touching += b;
    disagree += b != fcl.touchesObstacle(s.get());
  }
  EXPECT_GT(touching, 10);
  EXPECT_LE(disagree, 2);  // single-precision Bullet may differ at grazing contacts
}

// Paths of DeformationPRMstar on the arm, every state re-checked at 10x the planner's
// resolution, touch neither the obstacles nor the arm itself.
TEST(ArmValidity, ReturnedPathsAreDenselyFree) {
  Arm a;
  const Scene scene = wallScene(-0.7);
  auto checker = std::make_shared<ArmValidityChecker>(a.si, a.geometry, scene);
  a.si->setStateValidityChecker(checker);
  auto validator = std::make_shared<ArmMotionValidator>(
      a.si, std::make_shared<ArmValidityChecker>(a.si, a.geometry, scene, "bullet", 0.02));
  a.si->setMotionValidator(validator);
  a.si->setup();
  auto pdef = std::make_shared<ob::ProblemDefinition>(a.si);
  auto objective = std::make_shared<ompl_deform::planning::DeformationCostObjective>(
      a.si, std::vector<ompl_deform::planning::DeformationCostFunctionPtr>{}, 0.5, a.geometry);
  pdef->setOptimizationObjective(objective);
  ob::ScopedState<> start(a.space), goal(a.space);
  pdef->addStartState(start);
  pdef->setGoalState(goal);
  auto planner = std::make_shared<ompl_deform::planning::DeformationPRMstar>(a.si);
  planner->setThreads(1);
  planner->setMaxNearestNeighbors(10);
  planner->setProblemDefinition(pdef);
  planner->setup();
  planner->growRoadmap(300);

  // Queries between milestones of one connected component (PlannerData tags them with their
  // component), so that every query has a solution however slowly the machine runs: solve()
  // still connects its own start and goal milestones and searches the roadmap.
  ob::PlannerData data(a.si);
  planner->getPlannerData(data);
  std::mt19937 rng(5);
  std::uniform_int_distribution<unsigned> pick(0, data.numVertices() - 1);
  const double step =
      0.1 * a.si->getStateValidityCheckingResolution() * a.space->getMaximumExtent();
  int solved = 0;
  long checks = 0;
  ob::ScopedState<> t(a.space);
  for (int query = 0; query < 100; ++query) {
    unsigned u = pick(rng), v = pick(rng);
    for (int tries = 0; v == u || data.getVertex(v).getTag() != data.getVertex(u).getTag();
         ++tries) {
      ASSERT_LT(tries, 100000) << "no two milestones share a component";
      u = pick(rng), v = pick(rng);
    }
    a.space->copyState(start.get(), data.getVertex(u).getState());
    a.space->copyState(goal.get(), data.getVertex(v).getState());
    pdef->clearStartStates();
    pdef->clearSolutionPaths();
    pdef->addStartState(start);
    pdef->setGoalState(goal);
    planner->clearQuery();
    const ob::PlannerStatus status = planner->solve(
        ob::plannerOrTerminationCondition(ob::timedPlannerTerminationCondition(60.0),
                                          ob::exactSolnPlannerTerminationCondition(pdef)));
    ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << "query " << query;
    ++solved;
    const auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();
    for (std::size_t i = 1; i < path.getStateCount(); ++i) {
      const double d = a.si->distance(path.getState(i - 1), path.getState(i));
      const int n = std::max(1, static_cast<int>(std::ceil(d / step)));
      for (int k = 0; k <= n; ++k) {
        a.space->interpolate(path.getState(i - 1), path.getState(i), static_cast<double>(k) / n,
                             t.get());
        ASSERT_FALSE(a.geometry->selfCollides(t.get())) << "query " << query;
        ASSERT_FALSE(checker->touchesObstacle(t.get())) << "query " << query;
        ++checks;
      }
    }
  }
  EXPECT_EQ(solved, 100);
  std::cout << "[ figures  ] sweep bound " << validator->sweepBound() << " m/rad, step "
            << validator->step() << ", " << solved << " of 100 queries solved, " << checks
            << " dense checks\n";
}

// The sweep bound holds: no body point moves farther than sweepBound() times the
// configuration distance, over random short motions.
TEST(ArmValidity, SweepBoundHoldsForRandomMotions) {
  Arm a;
  ompl_deform::arm::BodyPointOptions opt;
  opt.spacing = 0.01;
  const ArmGeometry dense(a.model, a.space.get(), Eigen::Isometry3d::Identity(), opt);
  const double bound = ArmMotionValidator::sweepBound(*a.model);
  EXPECT_GT(bound, 1.0);
  EXPECT_LT(bound, 5.0);
  std::mt19937 rng(9);
  ob::ScopedState<> s1(a.space), s2(a.space);
  std::vector<Eigen::Vector3d> p1(dense.numBodyPoints()), p2(dense.numBodyPoints());
  double worst = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<double> q(7), r(7);
    for (int v = 0; v < 7; ++v) {
      const auto& j = a.model->variableJoint(v);
      q[v] = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
      r[v] = q[v] + std::normal_distribution<double>(0, 0.01)(rng);
    }
    dense.setConfiguration(s1.get(), q.data());
    dense.setConfiguration(s2.get(), r.data());
    dense.bodyPoints(s1.get(), p1.data());
    dense.bodyPoints(s2.get(), p2.data());
    const double d = a.space->distance(s1.get(), s2.get());
    for (std::size_t i = 0; i < p1.size(); ++i) worst = std::max(worst, (p1[i] - p2[i]).norm() / d);
  }
  EXPECT_LE(worst, bound);
  EXPECT_GT(worst, 0.3 * bound);  // and it is not loose by orders of magnitude
}

TEST(ArmValidity, MotionValidatorRejectsMotionsThroughTheWall) {
  Arm a;
  const Scene scene = wallScene(-0.7);
  a.si->setStateValidityChecker(std::make_shared<ArmValidityChecker>(a.si, a.geometry, scene));
  const ArmMotionValidator validator(
      a.si, std::make_shared<ArmValidityChecker>(a.si, a.geometry, scene, "fcl", 0.02));
  ob::ScopedState<> up(a.space), wall(a.space), turned(a.space), last(a.space);
  std::vector<double> q(7, 0.0);
  a.geometry->setConfiguration(up.get(), q.data());
  q[0] = 2.5;  // turning about the vertical axis while straight up touches nothing
  a.geometry->setConfiguration(turned.get(), q.data());
  q = std::vector<double>(7, 0.0);
  q[1] = M_PI / 2;
  a.geometry->setConfiguration(wall.get(), q.data());
  EXPECT_TRUE(validator.checkMotion(up.get(), turned.get()));
  EXPECT_FALSE(validator.checkMotion(up.get(), wall.get()));
  std::pair<ob::State*, double> lastValid(last.get(), 0.0);
  EXPECT_FALSE(validator.checkMotion(up.get(), wall.get(), lastValid));
  EXPECT_GT(lastValid.second, 0.1);
  EXPECT_LT(lastValid.second, 1.0);
  const ArmValidityChecker exact(a.si, a.geometry, scene, "fcl");
  EXPECT_TRUE(exact.isValid(last.get()));
  // A checker without margin certifies nothing.
  EXPECT_THROW(ArmMotionValidator(
                   a.si, std::make_shared<ArmValidityChecker>(a.si, a.geometry, scene, "fcl", 0.0)),
               ompl_deform::arm::ArmError);
  ompl_deform::planning::CollisionWorld::RobotShape bad;
  bad.kind = ompl_deform::planning::CollisionWorld::RobotShape::Kind::Cylinder;
  bad.radius = 0.1;
  EXPECT_THROW(ompl_deform::planning::makeCollisionWorld(scene, bad, "fcl"),
               ompl_deform::planning::PlanningError);
}

// A checker that counts the configurations it is asked about.
class CountingChecker : public ArmValidityChecker {
 public:
  using ArmValidityChecker::ArmValidityChecker;
  bool isValid(const ob::State* s) const override {
    ++calls;
    return ArmValidityChecker::isValid(s);
  }
  mutable int calls = 0;
};

TEST(ArmValidity, MotionValidatorChecksAtLeastMinChecksConfigurations) {
  Arm a;
  const Scene scene = wallScene(-0.7);
  auto counting = std::make_shared<CountingChecker>(a.si, a.geometry, scene, "fcl", 0.02);
  ob::ScopedState<> from(a.space), to(a.space);
  std::vector<double> q(7, 0.0);
  a.geometry->setConfiguration(from.get(), q.data());
  q[0] = 0.05;  // a short free motion: one or two certified steps
  a.geometry->setConfiguration(to.get(), q.data());
  const ArmMotionValidator certified(a.si, counting);
  ASSERT_TRUE(certified.checkMotion(from.get(), to.get()));
  const int n =
      static_cast<int>(std::ceil(a.si->distance(from.get(), to.get()) / certified.step()));
  EXPECT_EQ(counting->calls, std::max(1, n) + 1);
  counting->calls = 0;
  const ArmMotionValidator fifty(a.si, counting, 50);
  EXPECT_EQ(fifty.minChecks(), 50u);
  ASSERT_TRUE(fifty.checkMotion(from.get(), to.get()));
  EXPECT_EQ(counting->calls, 50);
}
