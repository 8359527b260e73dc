// The deformation objective honoured however an OMPL user drives the planning classes: a fresh
// planner in a plain SimpleSetup, re-queries after changing alpha, weights or poses, path
// simplification, time limits with slow edge costs, and one cost accounting for objective and
// evaluator. Truth: the analytic disc costs of PrmTestWorld.h.
#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <thread>

#include "FirstSolution.h"
#include "PrmTestWorld.h"
#include "ompl_deform/planning/DeformationPRMstar.h"
#include "ompl_deform/planning/DeformationPathSimplifier.h"
#include "ompl_deform/planning/PathEvaluator.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace prm_test;
using ompl_deform::planning::DeformationPathSimplifier;
using ompl_deform::planning::DeformationPRMstar;
using ompl_deform::planning::PathEvaluator;
using ompl_deform::planning::PathPricing;
using ompl_deform::planning::StateGeometry;

namespace {

struct Seed {
  Seed() {
    ompl::RNG::setSeed(77);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  }
} seedOnce;

// The straight line (2, 7) -> (8, 7) is valid: it runs through the wall's wide gap, which the
// costly disc "gap" fills; the free detour goes through the narrow gap at y in [2, 3].
constexpr double kSx = 2, kSy = 7, kGx = 8, kGy = 7;

og::SimpleSetup plainSetup(const World& w) {
  og::SimpleSetup ss(w.si);
  ob::ScopedState<> s(w.space), g(w.space);
  s[0] = kSx;
  s[1] = kSy;
  g[0] = kGx;
  g[1] = kGy;
  ss.setStartAndGoalStates(s, g, 1e-9);
  ss.setOptimizationObjective(w.objective);
  return ss;
}

double deformation(const World& w, const og::PathGeometric& path) {
  double d = 0;
  for (std::size_t i = 1; i < path.getStateCount(); ++i)
    for (const auto& disc : w.discs)
      d += disc->segmentCost({x(path.getState(i - 1)), y(path.getState(i - 1)), 0},
                             {x(path.getState(i)), y(path.getState(i)), 0})
               .mean;
  return d;
}

// y where the path crosses the wall line x = 5.
double crossing(const og::PathGeometric& path) {
  for (std::size_t i = 1; i < path.getStateCount(); ++i) {
    const double x0 = x(path.getState(i - 1)), x1 = x(path.getState(i));
    if ((x0 - 5) * (x1 - 5) <= 0 && x0 != x1)
      return y(path.getState(i - 1)) +
             (5 - x0) / (x1 - x0) * (y(path.getState(i)) - y(path.getState(i - 1)));
  }
  return std::nan("");
}

// A SimpleSetup with a DeformationPRMstar whose roadmap has \p milestones milestones.
std::shared_ptr<DeformationPRMstar> builtPlanner(const World& w, og::SimpleSetup& ss,
                                                 unsigned milestones) {
  auto planner = std::make_shared<DeformationPRMstar>(w.si);
  ss.setPlanner(planner);
  ss.setup();
  planner->growRoadmap(milestones);
  return planner;
}

}  // namespace

// The README's use: a fresh DeformationPRMstar in a plain SimpleSetup, solve(1.0), alpha 0.99:
// the detour, although the straight line is valid.
TEST(ObjectiveHonoured, FreshPlannerInSimpleSetupDetours) {
  World w = makeWorld(0.99);
  og::SimpleSetup ss = plainSetup(w);
  ASSERT_TRUE(w.si->checkMotion(
      ss.getProblemDefinition()->getStartState(0),
      ss.getProblemDefinition()->getGoal()->as<ob::GoalState>()->getState()));  // the straight line
                                                                                // is valid
  ss.setPlanner(std::make_shared<DeformationPRMstar>(w.si));
  ASSERT_EQ(ss.solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  const og::PathGeometric& path = ss.getSolutionPath();
  EXPECT_LT(crossing(path), 3.01);
  EXPECT_NEAR(deformation(w, path), 0, 1e-9);
}

// A re-query after setAlpha (on the planner or on the objective), with or without clearQuery(),
// returns the new optimum: its cost under the objective equals lastSolutionCost() and the
// SimpleSetup's solution is that path, not the previous one ranked by its old cost.
TEST(ObjectiveHonoured, RequeryAfterChangesReturnsTheNewOptimum) {
  for (int variant = 0; variant < 3; ++variant) {
    World w = makeWorld(0.0);
    og::SimpleSetup ss = plainSetup(w);
    auto planner = builtPlanner(w, ss, 600);
    const auto pdef = ss.getProblemDefinition();
    ASSERT_EQ(ss.solve(planning_test::firstSolution(pdef, 5)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_GT(crossing(ss.getSolutionPath()), 6);  // alpha 0: straight through the gap
    if (variant == 0) planner->setAlpha(0.99);
    if (variant == 1) {
      w.objective->setAlpha(0.99);  // behind the planner's back
      planner->clearQuery();
    }
    if (variant == 2) ss.getPlanner()->params().setParam("alpha", "0.99");
    ASSERT_EQ(ss.solve(planning_test::firstSolution(pdef, 5)), ob::PlannerStatus::EXACT_SOLUTION);
    const og::PathGeometric& path = ss.getSolutionPath();
    EXPECT_LT(crossing(path), 3.01) << "variant " << variant;
    EXPECT_NEAR(path.cost(w.objective).value(), planner->lastSolutionCost(), 1e-9)
        << "variant " << variant;
  }
}

// Object weights and poses changed on the objective are picked up by the next query.
TEST(ObjectiveHonoured, RequeryAfterWeightOrPoseChange) {
  World w = makeWorld(0.99);
  og::SimpleSetup ss = plainSetup(w);
  auto planner = builtPlanner(w, ss, 600);
  const auto pdef = ss.getProblemDefinition();
  ASSERT_EQ(ss.solve(planning_test::firstSolution(pdef, 5)), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_LT(crossing(ss.getSolutionPath()), 3.01);
  w.objective->setObjectWeight(0, 0);  // the gap's disc is free now
  ASSERT_EQ(ss.solve(planning_test::firstSolution(pdef, 5)), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_GT(crossing(ss.getSolutionPath()), 6);
  w.objective->setObjectWeight(0, 1);
  w.discs[0]->setPose(DiscCost::translation(5, 12));  // moved out of the gap
  ASSERT_EQ(ss.solve(planning_test::firstSolution(pdef, 5)), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_GT(crossing(ss.getSolutionPath()), 6);
  EXPECT_NEAR(ss.getSolutionPath().cost(w.objective).value(), planner->lastSolutionCost(), 1e-9);
}

// A changed start or goal in the SimpleSetup without clearQuery() is a new query.
TEST(ObjectiveHonoured, ChangedStartIsANewQuery) {
  World w = makeWorld(0.5);
  og::SimpleSetup ss = plainSetup(w);
  auto planner = builtPlanner(w, ss, 400);
  ASSERT_EQ(ss.solve(planning_test::firstSolution(ss.getProblemDefinition(), 5)),
            ob::PlannerStatus::EXACT_SOLUTION);
  ob::ScopedState<> s(w.space), g(w.space);
  s[0] = 1;
  s[1] = 1;
  g[0] = 9;
  g[1] = 1;
  ss.setStartAndGoalStates(s, g, 1e-9);
  ASSERT_EQ(ss.solve(planning_test::firstSolution(ss.getProblemDefinition(), 5)),
            ob::PlannerStatus::EXACT_SOLUTION);
  const og::PathGeometric& path = ss.getSolutionPath();
  EXPECT_EQ(x(path.getState(0)), 1);
  EXPECT_EQ(y(path.getState(0)), 1);
  EXPECT_EQ(x(path.getState(path.getStateCount() - 1)), 9);
  EXPECT_EQ(planner->milestoneCount(), 400u + 2);
}

// OMPL's simplifier turns the detour into the line through the disc; ours keeps or lowers the
// objective's cost, and still shortens a path where that is free.
TEST(ObjectiveHonoured, SimplifierNeverRaisesTheCost) {
  World w = makeWorld(0.99);
  og::SimpleSetup ss = plainSetup(w);
  auto planner = std::make_shared<DeformationPRMstar>(w.si);
  ss.setPlanner(planner);
  ASSERT_EQ(ss.solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  const og::PathGeometric detour = ss.getSolutionPath();
  const double before = detour.cost(w.objective).value();

  og::PathGeometric stock = detour;
  og::PathSimplifier(w.si, ss.getGoal(), w.objective).simplify(stock, 1.0);
  og::PathGeometric ours = detour;
  DeformationPathSimplifier(w.si, w.objective).simplify(ours, 1.0);
  std::cout << "[ figures  ] objective: planner " << before << ", og::PathSimplifier "
            << stock.cost(w.objective).value() << ", DeformationPathSimplifier "
            << ours.cost(w.objective).value() << "\n";
  EXPECT_GT(stock.cost(w.objective).value(), before);  // the control: OMPL's undoes the plan
  EXPECT_LE(ours.cost(w.objective).value(), before);
  EXPECT_LT(crossing(ours), 3.01);
  EXPECT_NEAR(deformation(w, ours), 0, 1e-9);
  EXPECT_TRUE(ours.check());

  // A zig-zag in free space (alpha 0.99, no disc on it) gets shorter.
  ob::ScopedState<> a(w.space);
  og::PathGeometric zig(w.si);
  for (int i = 0; i <= 6; ++i) {
    a[0] = 0.5 + 0.5 * i;
    a[1] = i % 2 ? 8.6 : 9.6;
    zig.append(a.get());
  }
  ASSERT_TRUE(zig.check());
  const double zigCost = zig.cost(w.objective).value();
  DeformationPathSimplifier simplifier(w.si, w.objective);
  EXPECT_TRUE(simplifier.simplify(zig, 1.0));
  EXPECT_LT(zig.cost(w.objective).value(), 0.9 * zigCost);
  EXPECT_TRUE(zig.check());
}

// A shortcut whose end point is clamped onto a path vertex reuses that vertex: no two
// consecutive states of a simplified path coincide.
TEST(ObjectiveHonoured, ShortcutsAddNoDuplicateStates) {
  World w = makeWorld(0.99);
  ob::ScopedState<> a(w.space);
  for (unsigned run = 1; run <= 20; ++run) {
    og::PathGeometric zig(w.si);
    for (int i = 0; i <= 3; ++i) {
      a[0] = 0.5 + 0.5 * i;
      a[1] = i % 2 ? 8.6 : 9.6;
      zig.append(a.get());
    }
    DeformationPathSimplifier simplifier(w.si, w.objective);
    simplifier.shortcutPath(zig, 50, 50, 1.0);  // range ratio 1: ends often clamp to the ends
    for (std::size_t i = 1; i < zig.getStateCount(); ++i)
      EXPECT_GT(w.si->distance(zig.getState(i - 1), zig.getState(i)), 0)
          << "run " << run << ", states " << i - 1 << " and " << i;
  }
}

// Edge costs that take 2 ms each: solve(1.0) on a fresh planner returns within 5 % of the limit
// (costing stops between edges).
TEST(ObjectiveHonoured, SolveKeepsItsTimeLimitWithSlowCosts) {
  class SlowDisc : public DiscCost {
   public:
    using DiscCost::DiscCost;
    ompl_deform::gp::Prediction segmentCost(const Eigen::Vector3d& a,
                                            const Eigen::Vector3d& b) const override {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      return DiscCost::segmentCost(a, b);
    }
  };
  World w = makeWorld(0.5, {}, {std::make_shared<SlowDisc>("slow", 5, 5, 9.0, 1.0)});
  og::SimpleSetup ss = plainSetup(w);
  auto planner = std::make_shared<DeformationPRMstar>(w.si);
  planner->setThreads(2);
  ss.setPlanner(planner);
  for (double limit : {0.5, 1.0}) {
    ss.clear();
    const auto t0 = std::chrono::steady_clock::now();
    ss.solve(limit);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << "[ figures  ] slow costs: limit " << limit << " s, solve took " << seconds
              << " s, " << planner->edgeCount() << " edges\n";
    EXPECT_LE(seconds, limit + std::max(0.05 * limit, 0.05));
    EXPECT_GT(planner->edgeCount(), 10u);
  }
}

// One accounting: PathEvaluator with the objective's weights and risk factor reports the
// objective's own cost of the path, also with a negative mean clamped per segment.
TEST(ObjectiveHonoured, EvaluatorAgreesWithObjectiveUnderWeightsAndRisk) {
  World w = makeWorld(0.4, {},
                      {std::make_shared<DiscCost>("a", 5, 7, 1.3, 3.0, 0.5),
                       std::make_shared<DiscCost>("b", 2.5, 5, 1.0, 1.0, 0.2),
                       std::make_shared<DiscCost>("negative", 7.5, 7, 1.0, -2.0, 0.1)});
  w.objective->setObjectWeight(0, 2.5);
  w.objective->setObjectWeight(1, 0.3);
  w.objective->setObjectWeight(2, 1.7);
  w.objective->setRiskFactor(1.0);
  std::vector<ompl_deform::planning::DeformationCostFunctionPtr> objs(w.discs.begin(),
                                                                      w.discs.end());
  PathPricing pricing;
  pricing.weights = {2.5, 0.3, 1.7};
  pricing.riskFactor = 1.0;
  const PathEvaluator evaluator(std::make_shared<StateGeometry>(w.space.get()), objs, {}, pricing);
  ob::ScopedState<> a(w.space);
  og::PathGeometric path(w.si);
  for (auto [px, py] : {std::pair{1.0, 5.0}, {3.5, 5.5}, {5.0, 7.0}, {7.0, 7.2}, {9.0, 6.5}}) {
    a[0] = px;
    a[1] = py;
    path.append(a.get());
  }
  const double objective = path.cost(w.objective).value();
  const double reported = evaluator.evaluate(path).predictedObjective(0.4);
  EXPECT_NEAR(reported, objective, 1e-12 * objective);
  // Not vacuous: weights 1 and risk 0 give another figure.
  const PathEvaluator plain(std::make_shared<StateGeometry>(w.space.get()), objs);
  EXPECT_GT(std::abs(plain.evaluate(path).predictedObjective(0.4) - objective), 0.1);
}
