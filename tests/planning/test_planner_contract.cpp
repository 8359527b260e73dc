// DeformationPRMstar under OMPL's contract for optimizing planners, side by side with
// og::PRMstar on the same queries: 2D worlds of circles and of map-like rectangles with exact
// clearance, path length and max-min clearance objectives, cost thresholds, repeated solve()
// and time limits.
#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/MaximizeMinClearanceObjective.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "ompl_deform/planning/DeformationPRMstar.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using ompl_deform::planning::DeformationPRMstar;

namespace {

struct Circle {
  double x, y, r;
};
struct Box {
  double x0, y0, x1, y1;
};

/** Circles and boxes in [0, 10]^2 with exact clearance (distance to the nearest obstacle). */
class ObstacleChecker : public ob::StateValidityChecker {
 public:
  ObstacleChecker(const ob::SpaceInformationPtr& si, std::vector<Circle> c, std::vector<Box> b)
      : ob::StateValidityChecker(si), circles_(std::move(c)), boxes_(std::move(b)) {
    specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
  }
  double clearanceAt(double x, double y) const {
    double d = std::numeric_limits<double>::infinity();
    for (const Circle& c : circles_) d = std::min(d, std::hypot(x - c.x, y - c.y) - c.r);
    for (const Box& b : boxes_) {
      const double dx = std::max({b.x0 - x, 0.0, x - b.x1}),
                   dy = std::max({b.y0 - y, 0.0, y - b.y1});
      const bool inside = dx == 0 && dy == 0;
      d = std::min(
          d, inside ? -std::min({x - b.x0, b.x1 - x, y - b.y0, b.y1 - y}) : std::hypot(dx, dy));
    }
    return d;
  }
  double clearance(const ob::State* s) const override {
    const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
    return clearanceAt(r->values[0], r->values[1]);
  }
  bool isValid(const ob::State* s) const override { return clearance(s) > 0; }

 private:
  std::vector<Circle> circles_;
  std::vector<Box> boxes_;
};

struct World {
  ob::SpaceInformationPtr si;
  std::shared_ptr<ObstacleChecker> checker;
  const char* name;
};

World makeWorld(const char* name, std::vector<Circle> circles, std::vector<Box> boxes) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0, 10);
  World w;
  w.name = name;
  w.si = std::make_shared<ob::SpaceInformation>(space);
  w.checker = std::make_shared<ObstacleChecker>(w.si, std::move(circles), std::move(boxes));
  w.si->setStateValidityChecker(w.checker);
  w.si->setStateValidityCheckingResolution(0.002);
  w.si->setup();
  return w;
}

// 14 circles of radius 0.4-1.0 at seeded random places.
World circlesWorld() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> p(1, 9), r(0.4, 1.0);
  std::vector<Circle> c;
  for (int i = 0; i < 14; ++i) c.push_back({p(rng), p(rng), r(rng)});
  return makeWorld("circles", c, {});
}

// Map-like walls with doorways.
World mapWorld() {
  return makeWorld("map", {},
                   {{2, 0, 2.4, 6},
                    {2, 7, 2.4, 10},
                    {5, 3, 5.4, 10},
                    {5, 0, 5.4, 2},
                    {7.5, 0, 7.9, 7},
                    {7.5, 8, 7.9, 10},
                    {0, 8, 1.5, 8.4}});
}

std::vector<std::pair<double, double>> randomFree(const World& w, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.1, 9.9);
  std::vector<std::pair<double, double>> out;
  while (static_cast<int>(out.size()) < n) {
    const double x = u(rng), y = u(rng);
    if (w.checker->clearanceAt(x, y) > 0.05) out.push_back({x, y});
  }
  return out;
}

struct Outcome {
  bool solved = false;
  double cost = 0, seconds = 0;
};

og::SimpleSetup makeSetup(const World& w, const ob::OptimizationObjectivePtr& opt,
                          std::pair<double, double> s, std::pair<double, double> g) {
  og::SimpleSetup ss(w.si);
  ob::ScopedState<> a(w.si->getStateSpace()), b(w.si->getStateSpace());
  a[0] = s.first;
  a[1] = s.second;
  b[0] = g.first;
  b[1] = g.second;
  ss.setStartAndGoalStates(a, b, 1e-6);
  ss.setOptimizationObjective(opt);
  return ss;
}

Outcome run(og::SimpleSetup& ss, double seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  const ob::PlannerStatus st = ss.solve(seconds);
  Outcome o;
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  o.solved = st == ob::PlannerStatus::EXACT_SOLUTION && ss.haveExactSolutionPath();
  if (o.solved)
    o.cost =
        ss.getSolutionPath().cost(ss.getProblemDefinition()->getOptimizationObjective()).value();
  return o;
}

// The time-limit bound of the planning-correctness issue: 5 % or 50 ms, whichever is larger.
double limitBound(double seconds) { return seconds + std::max(0.05 * seconds, 0.05); }

struct Seed {
  Seed() {
    ompl::RNG::setSeed(4242);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  }
} seedOnce;

}  // namespace

// Ours and og::PRMstar on the same queries (\p perWorld per world, seed \p seed) with objectives
// from \p makeObjective; \p check(world, ours) runs on each of our solved setups. Returns the
// summed final costs of the queries both solved, and checks every solve() against its limit.
struct Comparison {
  double ours = 0, theirs = 0, worstOver = -1;
  int queries = 0;
};
template <typename MakeObjective, typename Check>
Comparison compareWithPrmStar(int perWorld, unsigned seed, double limit,
                              MakeObjective makeObjective, Check check) {
  Comparison c;
  for (const World& w : {circlesWorld(), mapWorld()}) {
    const auto pts = randomFree(w, 2 * perWorld, seed);
    for (int q = 0; q < perWorld; ++q) {
      const auto s = pts[2 * q], g = pts[2 * q + 1];
      const ob::OptimizationObjectivePtr opt = makeObjective(w.si);
      og::SimpleSetup a = makeSetup(w, opt, s, g), b = makeSetup(w, opt, s, g);
      a.setPlanner(std::make_shared<DeformationPRMstar>(w.si));
      b.setPlanner(std::make_shared<og::PRMstar>(w.si));
      const Outcome oa = run(a, limit), ob_ = run(b, limit);
      c.worstOver = std::max(c.worstOver, oa.seconds - limit);
      EXPECT_LE(oa.seconds, limitBound(limit)) << w.name << " query " << q;
      if (!oa.solved || !ob_.solved) continue;
      check(w, a, oa);
      c.ours += oa.cost;
      c.theirs += ob_.cost;
      ++c.queries;
    }
  }
  return c;
}

// Path length on circles and map queries: mean final cost within 5 % of og::PRMstar's with the
// same time limit, and no solve() over its limit.
TEST(PlannerContract, PathLengthCostsMatchPrmStar) {
  const Comparison c = compareWithPrmStar(
      10, 11, 0.3,
      [](const ob::SpaceInformationPtr& si) {
        return std::make_shared<ob::PathLengthOptimizationObjective>(si);
      },
      [](const World&, const og::SimpleSetup&, const Outcome&) {});
  std::cout << "[ figures  ] path length over " << c.queries << " queries: ours / PRMstar "
            << c.ours / c.theirs << ", worst time over the limit " << c.worstOver << " s\n";
  ASSERT_GE(c.queries, 18);
  EXPECT_LE(c.ours / c.theirs, 1.05);
}

// Max-min clearance (a minimax objective: costs combine by the worse, larger is better): the
// mean clearance of the returned paths within 5 % of og::PRMstar's.
TEST(PlannerContract, MaxMinClearanceMatchesPrmStar) {
  const Comparison c = compareWithPrmStar(
      4, 23, 0.3,
      [](const ob::SpaceInformationPtr& si) {
        return std::make_shared<ob::MaximizeMinClearanceObjective>(si);
      },
      [](const World& w, const og::SimpleSetup& ss, const Outcome& o) {
        // The reported cost is the clearance of the path the planner returned (independent
        // check at 1 mm along it). MinimaxObjective samples a motion once per valid segment:
        // the reported clearance is at most one segment length above the true one.
        og::PathGeometric path = ss.getSolutionPath();
        path.interpolate(static_cast<unsigned>(path.length() / 0.001) + 2);
        double truth = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
          truth = std::min(truth, w.checker->clearance(path.getState(i)));
        const double segment = w.si->getStateSpace()->getLongestValidSegmentLength();
        EXPECT_GE(o.cost, truth - 1e-9) << w.name;
        EXPECT_LE(o.cost, truth + segment) << w.name;
      });
  std::cout << "[ figures  ] mean max-min clearance over " << c.queries << " queries: ours "
            << c.ours / c.queries << ", PRMstar " << c.theirs / c.queries << "\n";
  ASSERT_GE(c.queries, 6);
  EXPECT_GE(c.ours / c.theirs, 0.95);
}

// A cost threshold of infinity: solve() stops at the first solution, far inside its limit.
TEST(PlannerContract, InfiniteThresholdStopsAtTheFirstSolution) {
  const World w = mapWorld();
  const auto pts = randomFree(w, 10, 5);
  for (int q = 0; q < 5; ++q) {
    auto opt = std::make_shared<ob::PathLengthOptimizationObjective>(w.si);
    opt->setCostThreshold(opt->infiniteCost());
    og::SimpleSetup ss = makeSetup(w, opt, pts[2 * q], pts[2 * q + 1]);
    auto planner = std::make_shared<DeformationPRMstar>(w.si);
    ss.setPlanner(planner);
    const Outcome o = run(ss, 2.0);
    ASSERT_TRUE(o.solved) << "query " << q;
    EXPECT_LT(o.seconds, 1.0) << "query " << q;
    EXPECT_EQ(ss.getProblemDefinition()->getSolutionCount(), 1u);
  }
}

// A threshold the solution already meets: the next solve() returns at once with that solution.
TEST(PlannerContract, MetThresholdReturnsAtOnce) {
  const World w = circlesWorld();
  const auto pts = randomFree(w, 2, 9);
  auto opt = std::make_shared<ob::PathLengthOptimizationObjective>(w.si);
  og::SimpleSetup ss = makeSetup(w, opt, pts[0], pts[1]);
  ss.setPlanner(std::make_shared<DeformationPRMstar>(w.si));
  const Outcome first = run(ss, 0.3);
  ASSERT_TRUE(first.solved);
  opt->setCostThreshold(ob::Cost(first.cost * 1.001));
  const Outcome second = run(ss, 5.0);
  ASSERT_TRUE(second.solved);
  EXPECT_LT(second.seconds, 1.0);
  EXPECT_LE(second.cost, first.cost);
}

// Repeated solve() calls on one problem improve or keep the cost, and improve it over the
// series on most queries.
TEST(PlannerContract, RepeatedSolveNeverWorsens) {
  int improved = 0, queries = 0;
  for (const World& w : {circlesWorld(), mapWorld()}) {
    const auto pts = randomFree(w, 8, 31);
    for (int q = 0; q < 4; ++q) {
      auto opt = std::make_shared<ob::PathLengthOptimizationObjective>(w.si);
      og::SimpleSetup ss = makeSetup(w, opt, pts[2 * q], pts[2 * q + 1]);
      ss.setPlanner(std::make_shared<DeformationPRMstar>(w.si));
      std::vector<double> costs;
      for (int i = 0; i < 5; ++i) {
        const Outcome o = run(ss, 0.05);
        if (o.solved) costs.push_back(o.cost);
      }
      if (costs.size() < 2) continue;
      ++queries;
      for (std::size_t i = 1; i < costs.size(); ++i)
        EXPECT_LE(costs[i], costs[i - 1]) << w.name << " query " << q << " call " << i;
      improved += costs.back() < costs.front();
    }
  }
  ASSERT_GE(queries, 6);
  EXPECT_GE(improved, queries / 2);
}

// solve(double) is callable on the class itself; clear() drops the roadmap and the solution.
TEST(PlannerContract, SolveByTimeAndClear) {
  const World w = circlesWorld();
  const auto pts = randomFree(w, 2, 3);
  auto opt = std::make_shared<ob::PathLengthOptimizationObjective>(w.si);
  og::SimpleSetup ss = makeSetup(w, opt, pts[0], pts[1]);
  auto planner = std::make_shared<DeformationPRMstar>(w.si);
  planner->setProblemDefinition(ss.getProblemDefinition());
  EXPECT_EQ(planner->solve(0.1), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_GT(planner->milestoneCount(), 2u);
  planner->clear();
  EXPECT_EQ(planner->milestoneCount(), 0u);
  EXPECT_EQ(planner->edgeCount(), 0u);
  EXPECT_EQ(planner->solve(0.1), ob::PlannerStatus::EXACT_SOLUTION);
}
