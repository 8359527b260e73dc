// DeformationCostObjective (Eq. 6.1) with the GP cost function: alpha = 0 is the distance,
// the heuristic is a lower bound, the risk factor adds k sigma, parallel evaluation is
// bitwise serial; stock OMPL RRTstar plans with it and reports the re-summed path cost.
#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <cstdio>
#include <thread>

#include "CurtainTestModel.h"
#include "ompl_deform/planning/DeformationCostObjective.h"
#include "ompl_deform/planning/GpDeformationCost.h"
#include "ompl_deform/planning/PathEvaluator.h"
#include "ompl_deform/planning/PlanningError.h"
#include "ompl_deform/planning/SimulatedDeformationCost.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_deform::planning {
namespace {

using test::curtainModel;

ob::SpaceInformationPtr plane(double half = 2.0) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(-half, half);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  return si;
}

Eigen::Isometry3d at(double x, double y, double yaw = 0) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, 0);
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

std::vector<DeformationCostFunctionPtr> twoCurtains() {
  return {GpDeformationCost::create(curtainModel(), "left", at(-0.6, 0)),
          GpDeformationCost::create(curtainModel(), "right", at(0.7, 0.3, 0.5))};
}

// 1,000 random state pairs; every third pair crosses an object on purpose.
struct Pairs {
  explicit Pairs(const ob::SpaceInformationPtr& si, int n = 1000) : si_(si) {
    ompl::RNG rng(17);
    for (int i = 0; i < n; ++i) {
      ob::State *a = si->allocState(), *b = si->allocState();
      auto* va = a->as<ob::RealVectorStateSpace::StateType>();
      auto* vb = b->as<ob::RealVectorStateSpace::StateType>();
      const double h = i % 3 == 0 ? 0.8 : 2.0;
      for (int k = 0; k < 2; ++k) {
        va->values[k] = rng.uniformReal(-h, h);
        vb->values[k] = rng.uniformReal(-h, h);
      }
      pairs.emplace_back(a, b);
    }
  }
  ~Pairs() {
    for (auto& [a, b] : pairs) {
      si_->freeState(a);
      si_->freeState(b);
    }
  }
  ob::SpaceInformationPtr si_;
  std::vector<std::pair<ob::State*, ob::State*>> pairs;
};

// Also the CTest fixture that makes the cached data set and model before the other tests.
TEST(CurtainTestModel, ModelIsFittedToTheGeneratedData) {
  const auto& data = test::curtainData();
  ASSERT_GT(data.size(), 100u);
  EXPECT_EQ(curtainModel()->object(), "curtain");
  EXPECT_EQ(curtainModel()->dataChecksum(), data.checksum());
  EXPECT_GT(curtainModel()->size(), 0);
  EXPECT_LE(static_cast<std::size_t>(curtainModel()->size()), data.size());
}

TEST(DeformationObjective, AlphaZeroIsExactlyTheDistance) {
  auto si = plane();
  DeformationCostObjective obj(si, twoCurtains(), 0.0);
  Pairs p(si, 300);
  for (auto& [a, b] : p.pairs) EXPECT_EQ(obj.motionCost(a, b).value(), si->distance(a, b));
}

TEST(DeformationObjective, HeuristicIsALowerBoundOnRandomPairs) {
  auto si = plane();
  DeformationCostObjective obj(si, twoCurtains(), 0.5);
  Pairs p(si);
  int deformed = 0;
  for (auto& [a, b] : p.pairs) {
    const double c = obj.motionCost(a, b).value(), h = obj.motionCostHeuristic(a, b).value();
    EXPECT_LE(h, c);
    EXPECT_DOUBLE_EQ(h, 0.5 * si->distance(a, b));
    deformed += c > h;
  }
  EXPECT_GT(deformed, 100);
}

TEST(DeformationObjective, RiskFactorAddsKSigma) {
  auto si = plane();
  auto objects = twoCurtains();
  DeformationCostObjective obj(si, objects, 0.4);
  ob::ScopedState<> a(si), b(si);
  a[0] = -0.6;
  a[1] = -1.2;
  b[0] = -0.55;
  b[1] = 0.1;  // through "left" only
  const auto pred = obj.deformationPrediction(a.get(), b.get());
  ASSERT_GT(pred.mean, 0);
  ASSERT_GT(pred.variance, 0);
  EXPECT_FALSE(obj.affects(1, a.get(), b.get()));
  const double base = obj.motionCost(a.get(), b.get()).value();
  for (double k : {0.5, 1.0, 3.0}) {
    obj.setRiskFactor(k);
    EXPECT_NEAR(obj.motionCost(a.get(), b.get()).value(), base + 0.4 * k * std::sqrt(pred.variance),
                1e-9 * base);
  }
  EXPECT_THROW(obj.setRiskFactor(-1), PlanningError);
}

TEST(DeformationObjective, ParallelEvaluationIsBitwiseSerial) {
  auto si = plane();
  DeformationCostObjective obj(si, twoCurtains(), 0.5);
  obj.setRiskFactor(1.0);
  Pairs p(si);
  std::vector<double> serial;
  for (auto& [a, b] : p.pairs) serial.push_back(obj.motionCost(a, b).value());
  std::vector<double> parallel(serial.size(), -1);
  std::vector<std::thread> pool;
  for (int t = 0; t < 4; ++t)
    pool.emplace_back([&, t] {
      // Each thread walks all pairs from a different offset, so threads overlap in time.
      for (size_t i = 0; i < p.pairs.size(); ++i) {
        const size_t j = (i + t * p.pairs.size() / 4) % p.pairs.size();
        const double c = obj.motionCost(p.pairs[j].first, p.pairs[j].second).value();
        if (j % 4 == static_cast<size_t>(t)) parallel[j] = c;
      }
    });
  for (auto& th : pool) th.join();
  for (size_t i = 0; i < serial.size(); ++i) EXPECT_EQ(parallel[i], serial[i]) << "pair " << i;
}

TEST(DeformationObjective, SimulatedCostFromFourThreadsEqualsSerial) {
  const auto& gen = test::curtainGenerator();
  auto sim =
      SimulatedDeformationCost::forModel(*curtainModel(), test::curtain(), *gen.settings().robot,
                                         gen.settings().contact, "sim", at(0, 0), 64);
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> segs;
  for (int i = 0; i < 8; ++i)
    segs.emplace_back(Eigen::Vector3d(-0.3 + 0.08 * i, -0.9, 0),
                      Eigen::Vector3d(-0.2 + 0.05 * i, 0.1 + 0.05 * i, 0));
  std::vector<double> parallel(segs.size());
  std::vector<std::thread> pool;
  for (int t = 0; t < 4; ++t)
    pool.emplace_back([&, t] {
      for (size_t i = t; i < segs.size(); i += 4)
        parallel[i] = sim->segmentCost(segs[i].first, segs[i].second).mean;
    });
  for (auto& th : pool) th.join();
  for (size_t i = 0; i < segs.size(); ++i)
    EXPECT_EQ(sim->segmentCost(segs[i].first, segs[i].second).mean, parallel[i]) << i;
  EXPECT_EQ(sim->simulations(), segs.size());
}

// Eq. 6.2 is direction dependent (the GP's trajectories start at s), but OMPL's
// OptimizationObjective::isSymmetric() defaults to the state space's symmetric interpolation,
// and RRTstar then reuses the cost of a -> b for b -> a when rewiring: its reported cost
// drifts from the path's (measured: 1.66 reported vs 2.52 re-summed). Planning must declare
// the objective asymmetric.
class DirectedObjective : public DeformationCostObjective {
 public:
  using DeformationCostObjective::DeformationCostObjective;
  bool isSymmetric() const override { return false; }
};

TEST(DeformationObjective, RrtStarPlansAndTheCostIsTheResummedMotionCost) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(42);
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(-2, 2);
  og::SimpleSetup ss(space);
  ss.setStateValidityChecker([](const ob::State*) { return true; });
  const auto si = ss.getSpaceInformation();
  // A curtain rotated by 90 degrees blocks the straight way; alpha 0.5 prices 1 J as 1 m.
  auto curtainCost = GpDeformationCost::create(curtainModel(), "curtain", at(0, 0, 0.3));
  auto obj = std::make_shared<DirectedObjective>(
      si, std::vector<DeformationCostFunctionPtr>{curtainCost}, 0.5);
  ss.setOptimizationObjective(obj);
  ob::ScopedState<> start(space), goal(space);
  start[0] = 0.1;
  start[1] = -1.5;
  goal[0] = -0.1;
  goal[1] = 1.5;
  ss.setStartAndGoalStates(start, goal, 1e-6);
  auto rrt = std::make_shared<og::RRTstar>(si);
  rrt->setRange(0.3);
  ss.setPlanner(rrt);
  ASSERT_TRUE(ss.solve(ob::timedPlannerTerminationCondition(1.5)));
  ASSERT_TRUE(ss.haveExactSolutionPath());
  const og::PathGeometric& path = ss.getSolutionPath();
  double resum = 0;
  for (size_t i = 1; i < path.getStateCount(); ++i)
    resum =
        obj->combineCosts(ob::Cost(resum), obj->motionCost(path.getState(i - 1), path.getState(i)))
            .value();
  const double reported = ss.getProblemDefinition()->getSolutions().front().cost_.value();
  EXPECT_NEAR(reported, resum, 1e-9 * resum);
  EXPECT_NEAR(path.cost(obj).value(), resum, 1e-9 * resum);
  // The evaluator's predicted objective is the same sum, split into its parts.
  const auto geometry = std::make_shared<StateGeometry>(space.get());
  const PathEvaluator eval(geometry, {curtainCost});
  const PathCost pc = eval.evaluate(path);
  EXPECT_NEAR(pc.predictedObjective(0.5), resum, 1e-9 * resum);
  EXPECT_NEAR(pc.travelLength, path.length(), 1e-12 * path.length());
  std::printf("RRT* path: %zu states, travel %.3f m, predicted deformation %.4g J, cost %.4f\n",
              path.getStateCount(), pc.travelLength, pc.predicted.mean, resum);
  // Better than the straight line through the curtain.
  ob::State* s0 = start.get();
  ob::State* s1 = goal.get();
  EXPECT_LE(resum, obj->motionCost(s0, s1).value() + 1e-9);
}

}  // namespace
}  // namespace ompl_deform::planning
