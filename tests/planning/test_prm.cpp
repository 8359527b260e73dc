#include <gtest/gtest.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerDataStorage.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <random>
#include <tuple>

#include "FirstSolution.h"
#include "PrmTestWorld.h"
#include "ompl_deform/planning/DeformationPRMstar.h"
#include "ompl_deform/planning/PlanningError.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace prm_test;
using ompl_deform::planning::DeformationPRMstar;
using ompl_deform::planning::DeformationPRMstarPtr;

namespace {

struct Seed {
  Seed() { ompl::RNG::setSeed(20131); }
} seedOnce;

using Adjacency = std::vector<std::vector<std::pair<std::size_t, double>>>;

// Graph of the exported PlannerData with weights recomputed from the vertex states by \p weight.
template <typename WeightFn>
Adjacency adjacency(const ob::PlannerData& pd, WeightFn weight) {
  Adjacency adj(pd.numVertices());
  for (unsigned i = 0; i < pd.numVertices(); ++i) {
    std::vector<unsigned> out;
    pd.getEdges(i, out);
    for (unsigned j : out)
      adj[i].push_back({j, weight(pd.getVertex(i).getState(), pd.getVertex(j).getState())});
  }
  return adj;
}

double truthCost(const ob::PlannerData& pd, const Adjacency& adj) {
  std::vector<char> isGoal(pd.numVertices(), 0);
  for (unsigned k = 0; k < pd.numGoalVertices(); ++k) isGoal[pd.getGoalIndex(k)] = 1;
  double best = std::numeric_limits<double>::infinity();
  for (unsigned k = 0; k < pd.numStartVertices(); ++k)
    best = std::min(best, dijkstra(adj, pd.getStartIndex(k), isGoal));
  return best;
}

og::PathGeometric& solution(const ob::ProblemDefinitionPtr& pdef) {
  return *pdef->getSolutionPath()->as<og::PathGeometric>();
}

std::pair<double, double> randomFree(const World& w, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 10);
  for (;;) {
    const double a = u(rng), b = u(rng);
    if (w.checker->free(a, b)) return {a, b};
  }
}

DeformationPRMstarPtr builtPlanner(const World& w, unsigned milestones, unsigned threads = 2) {
  auto planner = std::make_shared<DeformationPRMstar>(w.si);
  planner->setThreads(threads);
  planner->setProblemDefinition(makeQuery(w, 1, 1, 9, 9));
  planner->setup();
  planner->growRoadmap(milestones);
  return planner;
}

ob::PlannerStatus solveQuery(DeformationPRMstar& p, const ob::ProblemDefinitionPtr& pdef,
                             double seconds = 5) {
  p.setProblemDefinition(pdef);
  return p.solve(planning_test::firstSolution(pdef, seconds));
}

// Where the path crosses x = 5 (the wall line); NaN if it does not.
double crossingY(const og::PathGeometric& path) {
  for (std::size_t i = 1; i < path.getStateCount(); ++i) {
    const double x0 = x(path.getState(i - 1)), x1 = x(path.getState(i));
    if ((x0 - 5) * (x1 - 5) <= 0 && x0 != x1) {
      const double t = (5 - x0) / (x1 - x0);
      return y(path.getState(i - 1)) + t * (y(path.getState(i)) - y(path.getState(i - 1)));
    }
  }
  return std::nan("");
}

struct PathParts {
  double travel = 0, deformation = 0;
};
PathParts parts(const World& w, const og::PathGeometric& path) {
  PathParts p;
  for (std::size_t i = 1; i < path.getStateCount(); ++i) {
    const ob::State *a = path.getState(i - 1), *b = path.getState(i);
    p.travel += std::hypot(x(a) - x(b), y(a) - y(b));
    for (const auto& d : w.discs)
      p.deformation += d->segmentCost({x(a), y(a), 0}, {x(b), y(b), 0}).mean;
  }
  return p;
}

// Checks that every exported arc (each direction its own) carries the independent truth weight,
// and returns the Dijkstra cost of the query over the exported graph with those weights.
double exportedTruthCost(const World& w, const DeformationPRMstar& planner) {
  ob::PlannerData pd(w.si);
  planner.getPlannerData(pd);
  for (unsigned i = 0; i < pd.numVertices(); ++i) {
    std::vector<unsigned> out;
    pd.getEdges(i, out);
    for (unsigned j : out) {
      ob::Cost c;
      EXPECT_TRUE(pd.getEdgeWeight(i, j, &c));
      const double t = truthWeight(w, pd.getVertex(i).getState(), pd.getVertex(j).getState());
      EXPECT_NEAR(c.value(), t, 1e-12 * (1 + t));
    }
  }
  return truthCost(pd, adjacency(pd, [&](const ob::State* a, const ob::State* b) {
                     return truthWeight(w, a, b);
                   }));
}

}  // namespace

// (a) A* over the planner's graph equals Dijkstra over the exported graph with weights
// recomputed from the analytic costs; the exported weights are those weights.
TEST(DeformationPRMstar, AStarCostEqualsBruteForceDijkstra) {
  World w = makeWorld(0.5);
  auto planner = builtPlanner(w, 400);
  std::mt19937 rng(7);
  for (int q = 0; q < 10; ++q) {
    auto [sx, sy] = randomFree(w, rng);
    auto [gx, gy] = randomFree(w, rng);
    auto pdef = makeQuery(w, sx, sy, gx, gy);
    ASSERT_EQ(solveQuery(*planner, pdef), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_FALSE(pdef->hasApproximateSolution());
    const double truth = exportedTruthCost(w, *planner);
    EXPECT_NEAR(planner->lastSolutionCost(), truth, 1e-9 * (1 + truth)) << "query " << q;
    // The returned path has that cost under the analytic truth.
    const og::PathGeometric& path = solution(pdef);
    double c = 0;
    for (std::size_t i = 1; i < path.getStateCount(); ++i)
      c += truthWeight(w, path.getState(i - 1), path.getState(i));
    EXPECT_NEAR(c, truth, 1e-9 * (1 + truth));
    EXPECT_NEAR(x(path.getState(0)), sx, 1e-12);
    EXPECT_NEAR(y(path.getState(path.getStateCount() - 1)), gy, 1e-12);
  }
}

// (b) alpha = 0: the solution is the shortest path (state-space distance) on the roadmap.
TEST(DeformationPRMstar, AlphaZeroIsTheShortestRoadmapPath) {
  World w = makeWorld(0.0);
  auto planner = builtPlanner(w, 400);
  std::mt19937 rng(11);
  for (int q = 0; q < 5; ++q) {
    auto [sx, sy] = randomFree(w, rng);
    auto [gx, gy] = randomFree(w, rng);
    auto pdef = makeQuery(w, sx, sy, gx, gy);
    ASSERT_EQ(solveQuery(*planner, pdef), ob::PlannerStatus::EXACT_SOLUTION);
    ob::PlannerData pd(w.si);
    planner->getPlannerData(pd);
    const double shortest =
        truthCost(pd, adjacency(pd, [&](const ob::State* a, const ob::State* b) {
                    return std::hypot(x(a) - x(b), y(a) - y(b));
                  }));
    EXPECT_NEAR(planner->lastSolutionCost(), shortest, 1e-9 * (1 + shortest));
    EXPECT_NEAR(solution(pdef).length(), shortest, 1e-9 * (1 + shortest));
  }
}

// (c) No returned path touches a rigid wall, checked at 10x the validity resolution.
TEST(DeformationPRMstar, PathsNeverTouchRigidObstacles) {
  World w = makeWorld(0.7);
  auto planner = builtPlanner(w, 600);
  const double step = w.space->getLongestValidSegmentLength() / 10;
  std::mt19937 rng(3);
  int solved = 0;
  std::size_t checks = 0;
  for (int q = 0; q < 60; ++q) {
    auto [sx, sy] = randomFree(w, rng);
    auto [gx, gy] = randomFree(w, rng);
    auto pdef = makeQuery(w, sx, sy, gx, gy);
    if (solveQuery(*planner, pdef, 2) != ob::PlannerStatus::EXACT_SOLUTION) continue;
    ++solved;
    const og::PathGeometric& path = solution(pdef);
    for (std::size_t i = 1; i < path.getStateCount(); ++i) {
      const ob::State *a = path.getState(i - 1), *b = path.getState(i);
      const double len = std::hypot(x(a) - x(b), y(a) - y(b));
      const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
      for (int k = 0; k <= n; ++k, ++checks) {
        const double t = static_cast<double>(k) / n;
        ASSERT_TRUE(w.checker->free(x(a) + t * (x(b) - x(a)), y(a) + t * (y(b) - y(a))))
            << "query " << q << " segment " << i << " t " << t;
      }
    }
  }
  EXPECT_GE(solved, 50);
  std::cout << "[ figures  ] " << solved << " queries, " << checks << " dense checks\n";
}

// (e) Moving an object re-costs exactly the edges touching it at the old or new pose.
TEST(DeformationPRMstar, ObjectMovedRecostsExactlyTheAffectedEdges) {
  World w = makeWorld(0.6);
  auto planner = builtPlanner(w, 400);
  const auto before = planner->edgeCosts();
  const Eigen::Isometry3d oldPose = w.discs[0]->pose();
  const Eigen::Isometry3d newPose = DiscCost::translation(5, 2.5);
  w.discs[0]->setPose(newPose);
  const std::size_t n = planner->objectMoved(0, oldPose);
  const auto after = planner->edgeCosts();
  ASSERT_EQ(after.size(), before.size());
  // Brute force: segment-to-centre distance below the radius at either pose.
  auto near = [&](const ob::State* a, const ob::State* b, const Eigen::Isometry3d& pose) {
    const Eigen::Vector2d c = pose.translation().head<2>();
    const Eigen::Vector2d p(x(a), y(a)), d = Eigen::Vector2d(x(b), y(b)) - p;
    const double t =
        d.squaredNorm() > 0 ? std::clamp((c - p).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0;
    return (p + t * d - c).squaredNorm() < w.discs[0]->radius() * w.discs[0]->radius();
  };
  std::size_t expected = 0, changed = 0;
  for (std::size_t i = 0; i < after.size(); ++i) {
    ASSERT_EQ(after[i].u, before[i].u);
    ASSERT_EQ(after[i].v, before[i].v);
    const ob::State* a = planner->milestoneState(after[i].u);
    const ob::State* b = planner->milestoneState(after[i].v);
    const bool touched = near(a, b, oldPose) || near(a, b, newPose);
    expected += touched;
    const double t = truthWeight(w, a, b), r = truthWeight(w, b, a);
    EXPECT_NEAR(after[i].weight, t, 1e-12 * (1 + t));
    EXPECT_NEAR(after[i].weightReverse, r, 1e-12 * (1 + r));
    if (!touched) {
      EXPECT_EQ(after[i].weight, before[i].weight);
      EXPECT_EQ(after[i].weightReverse, before[i].weightReverse);
      EXPECT_EQ(after[i].deformationMean, before[i].deformationMean);
      EXPECT_EQ(after[i].deformationMeanReverse, before[i].deformationMeanReverse);
    }
    changed += after[i].weight != before[i].weight;
  }
  EXPECT_EQ(n, expected);
  EXPECT_GT(expected, 10u);
  EXPECT_GT(changed, 0u);
  EXPECT_LE(changed, expected);
  // Old pose = new pose: re-costs the edges near the object and changes nothing.
  std::size_t nearNew = 0;
  for (const auto& e : after)
    nearNew += near(planner->milestoneState(e.u), planner->milestoneState(e.v), newPose);
  EXPECT_EQ(planner->objectMoved(0, newPose), nearNew);
  const auto same = planner->edgeCosts();
  for (std::size_t i = 0; i < same.size(); ++i) {
    ASSERT_EQ(same[i].weight, after[i].weight);
    ASSERT_EQ(same[i].weightReverse, after[i].weightReverse);
  }
  EXPECT_THROW(planner->objectMoved(5, oldPose), ompl_deform::planning::PlanningError);
}

// (f) Changing alpha re-combines (no cost evaluation) and the solutions follow: each equals
// Dijkstra over the recomputed weights, and deformation falls / travel grows with alpha.
TEST(DeformationPRMstar, AlphaChangesSolutionsConsistently) {
  World w = makeWorld(0.0);
  auto planner = builtPlanner(w, 500);
  std::vector<PathParts> seen;
  std::vector<double> crossings;
  for (double alpha : {0.0, 0.3, 0.6, 0.9}) {
    const long calls = w.discs[0]->calls + w.discs[1]->calls;
    planner->setAlpha(alpha);
    EXPECT_EQ(w.objective->alpha(), alpha);
    EXPECT_EQ(w.discs[0]->calls + w.discs[1]->calls, calls) << "setAlpha evaluated costs";
    for (const auto& e : planner->edgeCosts()) {
      const double t = truthWeight(w, planner->milestoneState(e.u), planner->milestoneState(e.v));
      ASSERT_NEAR(e.weight, t, 1e-12 * (1 + t));
    }
    auto pdef = makeQuery(w, 1, 7, 9, 7);
    ASSERT_EQ(solveQuery(*planner, pdef), ob::PlannerStatus::EXACT_SOLUTION);
    ob::PlannerData pd(w.si);
    planner->getPlannerData(pd);
    const double truth = truthCost(pd, adjacency(pd, [&](const ob::State* a, const ob::State* b) {
                                     return truthWeight(w, a, b);
                                   }));
    EXPECT_NEAR(planner->lastSolutionCost(), truth, 1e-9 * (1 + truth));
    seen.push_back(parts(w, solution(pdef)));
    crossings.push_back(crossingY(solution(pdef)));
  }
  for (std::size_t i = 1; i < seen.size(); ++i) {
    EXPECT_LE(seen[i].deformation, seen[i - 1].deformation + 1e-9);
    EXPECT_GE(seen[i].travel, seen[i - 1].travel - 1e-9);
  }
  // alpha 0 goes straight through the costly wide gap, alpha 0.9 around through the free one.
  EXPECT_GT(crossings.front(), 6);
  EXPECT_LT(crossings.back(), 3.01);
  EXPECT_GT(seen.front().deformation, 1);
  EXPECT_NEAR(seen.back().deformation, 0, 1e-9);
}

// (g) Parallel edge costing gives bitwise the costs of one thread.
TEST(DeformationPRMstar, ParallelCostingIsBitwiseSerial) {
  World w = makeWorld(0.5);
  w.objective->setRiskFactor(1.5);
  auto planner = builtPlanner(w, 800, 1);
  planner->setThreads(1);
  planner->recostAllEdges();
  const double serial = planner->edgeCostSeconds();
  const auto one = planner->edgeCosts();
  planner->setThreads(4);
  planner->recostAllEdges();
  const double parallel = planner->edgeCostSeconds();
  const auto four = planner->edgeCosts();
  ASSERT_EQ(one.size(), four.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    ASSERT_EQ(std::memcmp(&one[i].travel, &four[i].travel, sizeof(double)), 0);
    ASSERT_EQ(std::memcmp(&one[i].deformationMean, &four[i].deformationMean, sizeof(double)), 0);
    ASSERT_EQ(std::memcmp(&one[i].deformationStddev, &four[i].deformationStddev, sizeof(double)),
              0);
    ASSERT_EQ(std::memcmp(&one[i].weight, &four[i].weight, sizeof(double)), 0);
    ASSERT_EQ(std::memcmp(&one[i].travelReverse, &four[i].travelReverse, sizeof(double)), 0);
    ASSERT_EQ(std::memcmp(&one[i].deformationMeanReverse, &four[i].deformationMeanReverse,
                          sizeof(double)),
              0);
    ASSERT_EQ(std::memcmp(&one[i].deformationStddevReverse, &four[i].deformationStddevReverse,
                          sizeof(double)),
              0);
    ASSERT_EQ(std::memcmp(&one[i].weightReverse, &four[i].weightReverse, sizeof(double)), 0);
  }
  planner->setThreads(0);
  planner->recostAllEdges();
  const auto hw = planner->edgeCosts();
  for (std::size_t i = 0; i < one.size(); ++i) {
    ASSERT_EQ(one[i].weight, hw[i].weight);
    ASSERT_EQ(one[i].weightReverse, hw[i].weightReverse);
  }
  std::cout << "[ figures  ] " << one.size() << " edges (analytic costs): 1 thread " << serial
            << " s, 4 threads " << parallel << " s\n";
}

// The objective's per-object prices scale exactly that object's share of each edge's cost.
TEST(DeformationPRMstar, ObjectWeightsScaleCachedCosts) {
  World w = makeWorld(0.5);
  auto planner = builtPlanner(w, 300, 1);
  const auto base = planner->edgeCosts();
  w.objective->setObjectWeight(0, 0.25);
  w.objective->setObjectWeight(1, 0.0);
  planner->recostAllEdges();
  const auto scaled = planner->edgeCosts();
  ASSERT_EQ(base.size(), scaled.size());
  int touched = 0;
  for (std::size_t i = 0; i < base.size(); ++i) {
    const ob::State* a = planner->milestoneState(scaled[i].u);
    const ob::State* b = planner->milestoneState(scaled[i].v);
    const Eigen::Vector3d pa(x(a), y(a), 0), pb(x(b), y(b), 0);
    const double gap = w.discs[0]->mayAffect(pa, pb) ? w.discs[0]->segmentCost(pa, pb).mean : 0.0;
    const double back = w.discs[0]->mayAffect(pa, pb) ? w.discs[0]->segmentCost(pb, pa).mean : 0.0;
    EXPECT_NEAR(scaled[i].deformationMean, 0.25 * gap, 1e-12);
    EXPECT_NEAR(scaled[i].deformationMeanReverse, 0.25 * back, 1e-12);
    EXPECT_EQ(scaled[i].travel, base[i].travel);
    EXPECT_EQ(scaled[i].travelReverse, base[i].travel);
    touched += gap > 0;
  }
  EXPECT_GT(touched, 0);
}

// Figures (no timing asserts): edge costing of a roadmap with a deliberately slow analytic cost
// (about 20 us per segment, like a local GP), 1 thread vs 2, bitwise equal.
TEST(DeformationPRMstar, SlowCostFigures) {
  struct SlowDisc : DiscCost {
    using DiscCost::DiscCost;
    ompl_deform::gp::Prediction segmentCost(const Eigen::Vector3d& a,
                                            const Eigen::Vector3d& b) const override {
      ompl_deform::gp::Prediction p = DiscCost::segmentCost(a, b);
      volatile double sink = 0;
      for (int i = 0; i < 4000; ++i) sink = sink + std::sin(i * 1e-3);
      return p;
    }
  };
  World w = makeWorld(0.5, {}, {std::make_shared<SlowDisc>("slow", 5, 5, 6.0, 1.0, 0.1)});
  auto planner = std::make_shared<DeformationPRMstar>(w.si);
  planner->setThreads(1);
  planner->setProblemDefinition(makeQuery(w, 1, 1, 9, 9));
  planner->setup();
  const auto t0 = std::chrono::steady_clock::now();
  const long calls0 = w.discs[0]->calls;
  planner->growRoadmap(250);
  const long evaluations = w.discs[0]->calls - calls0;
  // Each edge the disc may touch is evaluated once per direction.
  long touched = 0;
  for (const auto& e : planner->edgeCosts()) {
    const ob::State *a = planner->milestoneState(e.u), *b = planner->milestoneState(e.v);
    touched += w.discs[0]->mayAffect({x(a), y(a), 0}, {x(b), y(b), 0});
  }
  EXPECT_EQ(evaluations, 2 * touched);
  const double build = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double serial = planner->edgeCostSeconds();
  const auto one = planner->edgeCosts();
  planner->setThreads(2);
  planner->recostAllEdges();
  const auto two = planner->edgeCosts();
  for (std::size_t i = 0; i < one.size(); ++i) {
    ASSERT_EQ(one[i].weight, two[i].weight);
    ASSERT_EQ(one[i].weightReverse, two[i].weightReverse);
  }
  std::cout << "[ figures  ] 250 milestones, " << one.size() << " edges, " << evaluations
            << " segment evaluations (both directions), grow+cost " << build
            << " s; costing (slow cost): 1 thread " << serial << " s, 2 threads "
            << planner->edgeCostSeconds() << " s\n";
}

// (h) A cheap curtain in the only corridor: a rigid view finds nothing, the deformable-aware
// planner goes through it.
TEST(DeformationPRMstar, CurtainInTheOnlyCorridor) {
  const std::vector<Rect> walls = {{4.6, 0, 5.4, 4.5}, {4.6, 5.5, 5.4, 10}};
  auto curtain = [] { return std::make_shared<DiscCost>("curtain", 5, 5, 0.6, 0.5); };
  {
    std::vector<Rect> rigid = walls;
    rigid.push_back({4.8, 4.5, 5.2, 5.5});  // the curtain as a wall
    World w = makeWorld(0.5, rigid, {curtain()});
    auto planner = builtPlanner(w, 300);
    auto pdef = makeQuery(w, 2, 5, 8, 5);
    EXPECT_EQ(solveQuery(*planner, pdef, 0.5), ob::PlannerStatus::TIMEOUT);
    EXPECT_FALSE(pdef->hasSolution());
    EXPECT_FALSE(pdef->hasApproximateSolution());
  }
  World w = makeWorld(0.5, walls, {curtain()});
  auto planner = builtPlanner(w, 300);
  auto pdef = makeQuery(w, 2, 5, 8, 5);
  ASSERT_EQ(solveQuery(*planner, pdef), ob::PlannerStatus::EXACT_SOLUTION);
  const double yc = crossingY(solution(pdef));
  EXPECT_GE(yc, 4.5);
  EXPECT_LE(yc, 5.5);
  EXPECT_GT(parts(w, solution(pdef)).deformation, 0.3);  // it deforms the curtain
}

// clearQuery removes the query milestones and their edges: the roadmap is the static world's.
TEST(DeformationPRMstar, ClearQueryRestoresTheRoadmap) {
  World w = makeWorld(0.5);
  auto planner = builtPlanner(w, 200);
  const std::size_t v = planner->milestoneCount(), e = planner->edgeCount();
  const auto costs = planner->edgeCosts();
  const long calls = w.discs[0]->calls + w.discs[1]->calls;
  ASSERT_EQ(solveQuery(*planner, makeQuery(w, 1, 1, 9, 9)), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_EQ(planner->milestoneCount(), v + 2);
  const std::size_t queryEdges = planner->edgeCount() - e;
  EXPECT_GT(queryEdges, 0u);
  // Only the query's edges were costed (each evaluates at most one segment per disc and
  // direction).
  EXPECT_LE(w.discs[0]->calls + w.discs[1]->calls - calls, static_cast<long>(4 * queryEdges));
  planner->clearQuery();
  EXPECT_EQ(planner->milestoneCount(), v);
  EXPECT_EQ(planner->edgeCount(), e);
  const auto again = planner->edgeCosts();
  ASSERT_EQ(again.size(), costs.size());
  for (std::size_t i = 0; i < costs.size(); ++i) {
    EXPECT_EQ(again[i].u, costs[i].u);
    EXPECT_EQ(again[i].weight, costs[i].weight);
    EXPECT_EQ(again[i].weightReverse, costs[i].weightReverse);
  }
  ob::PlannerData pd(w.si);
  planner->getPlannerData(pd);
  EXPECT_EQ(pd.numStartVertices(), 0u);
  EXPECT_EQ(pd.numGoalVertices(), 0u);
}

// Several goal states: the path ends at the cheapest one (Dijkstra to the goal set).
TEST(DeformationPRMstar, MultipleGoalStates) {
  World w = makeWorld(0.5);
  auto planner = builtPlanner(w, 400);
  auto pdef = std::make_shared<ob::ProblemDefinition>(w.si);
  ob::ScopedState<> s(w.space);
  s[0] = 1;
  s[1] = 1;
  pdef->addStartState(s);
  auto goals = std::make_shared<ob::GoalStates>(w.si);
  for (auto [gx, gy] : {std::pair{9.0, 9.0}, std::pair{3.0, 1.5}, std::pair{9.0, 1.0}}) {
    ob::ScopedState<> g(w.space);
    g[0] = gx;
    g[1] = gy;
    goals->addState(g);
  }
  pdef->setGoal(goals);
  pdef->setOptimizationObjective(w.objective);
  ASSERT_EQ(solveQuery(*planner, pdef), ob::PlannerStatus::EXACT_SOLUTION);
  ob::PlannerData pd(w.si);
  planner->getPlannerData(pd);
  EXPECT_EQ(pd.numGoalVertices(), 3u);
  const double truth = truthCost(pd, adjacency(pd, [&](const ob::State* a, const ob::State* b) {
                                   return truthWeight(w, a, b);
                                 }));
  EXPECT_NEAR(planner->lastSolutionCost(), truth, 1e-9 * (1 + truth));
  const ob::State* end = solution(pdef).getState(solution(pdef).getStateCount() - 1);
  EXPECT_NEAR(x(end), 3.0, 1e-12);  // the near goal
  EXPECT_NEAR(y(end), 1.5, 1e-12);
}

// Any other objective: weights are its motionCost (path length here).
TEST(DeformationPRMstar, PathLengthObjective) {
  World w = makeWorld(0.5);
  auto length = std::make_shared<ob::PathLengthOptimizationObjective>(w.si);
  auto planner = std::make_shared<DeformationPRMstar>(w.si);
  planner->setProblemDefinition(makeQuery(w, 1, 1, 9, 9, length));
  planner->setup();
  planner->growRoadmap(300);
  for (const auto& e : planner->edgeCosts()) {
    const ob::State *a = planner->milestoneState(e.u), *b = planner->milestoneState(e.v);
    ASSERT_NEAR(e.weight, std::hypot(x(a) - x(b), y(a) - y(b)), 1e-12);
    ASSERT_EQ(e.weightReverse, e.weight);  // symmetric objective: not evaluated twice
    ASSERT_EQ(e.deformation, 0);
  }
  auto pdef = makeQuery(w, 1, 1, 9, 9, length);
  ASSERT_EQ(solveQuery(*planner, pdef), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_NEAR(planner->lastSolutionCost(), solution(pdef).length(), 1e-9);
  // Switching to the deformation objective re-costs every edge.
  auto pdef2 = makeQuery(w, 1, 1, 9, 9);
  ASSERT_EQ(solveQuery(*planner, pdef2), ob::PlannerStatus::EXACT_SOLUTION);
  for (const auto& e : planner->edgeCosts()) {
    const double t = truthWeight(w, planner->milestoneState(e.u), planner->milestoneState(e.v));
    ASSERT_NEAR(e.weight, t, 1e-12 * (1 + t));
  }
}

// Parameters by name through ParamSet, and the PRM* neighbor rule / fixed k.
TEST(DeformationPRMstar, ParametersByName) {
  World w = makeWorld(0.5);
  auto planner = std::make_shared<DeformationPRMstar>(w.si);
  planner->setProblemDefinition(makeQuery(w, 1, 1, 9, 9));
  for (const char* name : {"alpha", "risk_factor", "max_nearest_neighbors", "threads"})
    EXPECT_TRUE(planner->params().hasParam(name)) << name;
  EXPECT_TRUE(planner->params().setParam("alpha", "0.25"));
  EXPECT_EQ(w.objective->alpha(), 0.25);
  EXPECT_TRUE(planner->params().setParam("risk_factor", "2"));
  EXPECT_EQ(w.objective->riskFactor(), 2);
  EXPECT_TRUE(planner->params().setParam("threads", "3"));
  EXPECT_EQ(planner->getThreads(), 3u);
  // "-1" reads as 4294967295: refused, not thousands of threads.
  EXPECT_FALSE(planner->params().setParam("threads", "-1"));
  EXPECT_FALSE(planner->params().setParam("threads", "1000"));
  EXPECT_EQ(planner->getThreads(), 3u);
  EXPECT_TRUE(planner->params().setParam("max_nearest_neighbors", "4"));
  EXPECT_EQ(planner->getMaxNearestNeighbors(), 4u);
  EXPECT_THROW(planner->setAlpha(1.5), std::invalid_argument);
  planner->setup();
  planner->growRoadmap(200);
  EXPECT_LE(planner->edgeCount(), 4u * 200);
  for (const auto& e : planner->edgeCosts()) {  // risk 2 and alpha 0.25 are in the weights
    const double t = truthWeight(w, planner->milestoneState(e.u), planner->milestoneState(e.v));
    ASSERT_NEAR(e.weight, t, 1e-12 * (1 + t));
  }
  // PRM* rule: milestone i (1-based) connects to at most ceil(e (1 + 1/d) log i) neighbors.
  auto prm = std::make_shared<DeformationPRMstar>(w.si);
  prm->setProblemDefinition(makeQuery(w, 1, 1, 9, 9));
  prm->setup();
  prm->growRoadmap(300);
  std::size_t bound = 0;
  for (int i = 1; i <= 300; ++i) bound += std::ceil(M_E * 1.5 * std::log(i));
  EXPECT_LE(prm->edgeCount(), bound);
  EXPECT_GT(prm->edgeCount(), bound / 2);
}

// Without a cost threshold solve() keeps growing until the termination condition; the cost it
// reports is the optimum over its final graph (Dijkstra on the exported weights).
TEST(DeformationPRMstar, SolveImprovesUntilTheLimit) {
  World w = makeWorld(0.5);
  auto planner = builtPlanner(w, 100);
  const std::size_t before = planner->milestoneCount();
  auto pdef = makeQuery(w, 1, 1, 9, 9);
  planner->setProblemDefinition(pdef);
  ASSERT_EQ(planner->solve(0.3), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_GT(planner->milestoneCount(), before + 100);
  ob::PlannerData pd(w.si);
  planner->getPlannerData(pd);
  const double truth = truthCost(pd, adjacency(pd, [&](const ob::State* a, const ob::State* b) {
                                   return truthWeight(w, a, b);
                                 }));
  EXPECT_NEAR(planner->lastSolutionCost(), truth, 1e-9 * (1 + truth));
  EXPECT_NEAR(pdef->getSolutionPath()->cost(w.objective).value(), truth, 1e-9 * (1 + truth));
}

// constructRoadmap (og::PRM's build step): grows until the termination condition holds, then
// costs every edge although the condition is already true; the first query is the optimum.
TEST(DeformationPRMstar, ConstructRoadmapGrowsUntilTheConditionAndCostsEveryEdge) {
  World w = makeWorld(0.5);
  auto planner = std::make_shared<DeformationPRMstar>(w.si);
  planner->setThreads(2);
  planner->setProblemDefinition(makeQuery(w, 1, 1, 9, 9));
  planner->setup();
  const std::size_t target = planner->milestoneCount() + 300;
  planner->constructRoadmap(
      ob::PlannerTerminationCondition([&] { return planner->milestoneCount() >= target; }));
  EXPECT_EQ(planner->milestoneCount(), target);
  const auto costs = planner->edgeCosts();
  ASSERT_GT(costs.size(), 300u);
  for (const auto& e : costs) {
    ASSERT_TRUE(e.costed) << e.u << "-" << e.v;
    const ob::State *a = planner->milestoneState(e.u), *b = planner->milestoneState(e.v);
    EXPECT_NEAR(e.weight, truthWeight(w, a, b), 1e-12 * (1 + e.weight));
    EXPECT_NEAR(e.weightReverse, truthWeight(w, b, a), 1e-12 * (1 + e.weightReverse));
  }
  auto pdef = makeQuery(w, 1, 1, 9, 9);
  planner->setProblemDefinition(pdef);
  ASSERT_EQ(planner->solve(ob::exactSolnPlannerTerminationCondition(pdef)),
            ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_LE(planner->milestoneCount(), target + 2);  // only the query milestones were added
  ob::PlannerData pd(w.si);
  planner->getPlannerData(pd);
  const double truth = truthCost(pd, adjacency(pd, [&](const ob::State* a, const ob::State* b) {
                                   return truthWeight(w, a, b);
                                 }));
  EXPECT_NEAR(planner->lastSolutionCost(), truth, 1e-9 * (1 + truth));
}

// An objective with negative motion costs is reported (CRASH), not thrown through solve().
TEST(DeformationPRMstar, NegativeWeightsAreReported) {
  struct Negative : ob::OptimizationObjective {
    explicit Negative(const ob::SpaceInformationPtr& si) : ob::OptimizationObjective(si) {}
    ob::Cost stateCost(const ob::State*) const override { return ob::Cost(0); }
    ob::Cost motionCost(const ob::State*, const ob::State*) const override { return ob::Cost(-1); }
  };
  World w = makeWorld(0.5);
  auto negative = std::make_shared<Negative>(w.si);
  auto planner = std::make_shared<DeformationPRMstar>(w.si);
  planner->setProblemDefinition(makeQuery(w, 1, 1, 9, 9, negative));
  planner->setup();
  planner->growRoadmap(100);
  auto pdef = makeQuery(w, 1, 1, 9, 9, negative);
  EXPECT_EQ(solveQuery(*planner, pdef), ob::PlannerStatus::CRASH);
  EXPECT_FALSE(pdef->hasSolution());
}

// getPlannerData carries the combined weights through PlannerDataStorage.
TEST(DeformationPRMstar, PlannerDataStorageKeepsWeights) {
  World w = makeWorld(0.5);
  auto planner = builtPlanner(w, 150);
  ob::PlannerData pd(w.si);
  planner->getPlannerData(pd);
  const std::string file = ::testing::TempDir() + "prm_planner_data.graph";
  ob::PlannerDataStorage storage;
  storage.store(pd, file.c_str());
  ob::PlannerData loaded(w.si);
  storage.load(file.c_str(), loaded);
  std::remove(file.c_str());
  ASSERT_EQ(loaded.numEdges(), 2 * planner->edgeCount());
  std::size_t nonUnit = 0;
  for (unsigned i = 0; i < loaded.numVertices(); ++i) {
    std::vector<unsigned> out;
    loaded.getEdges(i, out);
    for (unsigned j : out) {
      ob::Cost c;
      loaded.getEdgeWeight(i, j, &c);
      const double t =
          truthWeight(w, loaded.getVertex(i).getState(), loaded.getVertex(j).getState());
      ASSERT_NEAR(c.value(), t, 1e-9 * (1 + t));
      nonUnit += c.value() != 1.0;
    }
  }
  EXPECT_GT(nonUnit, 0u);
}

// A start enclosed by walls: TIMEOUT and no solution; a start in a wall: INVALID_START.
TEST(DeformationPRMstar, DisconnectedAndInvalidQueries) {
  World w = makeWorld(0.5, {{4.6, 0, 5.4, 2},
                            {4.6, 3, 5.4, 6},
                            {4.6, 8, 5.4, 10},  // usual
                            {0.5, 0.5, 2.5, 0.7},
                            {0.5, 2.3, 2.5, 2.5},  // box
                            {0.5, 0.5, 0.7, 2.5},
                            {2.3, 0.5, 2.5, 2.5}});
  auto planner = builtPlanner(w, 300);
  auto pdef = makeQuery(w, 1.5, 1.5, 9, 9);
  const std::size_t before = planner->milestoneCount();
  EXPECT_EQ(solveQuery(*planner, pdef, 0.3), ob::PlannerStatus::TIMEOUT);
  EXPECT_FALSE(pdef->hasSolution());
  EXPECT_GT(planner->milestoneCount(), before + 2);  // it kept growing
  // Costing stopped at the limit: the edges costed carry exact costs, the rest is costed by
  // the next call that needs them.
  std::size_t costed = 0;
  for (const auto& e : planner->edgeCosts()) {
    if (!e.costed) continue;
    ++costed;
    const double t = truthWeight(w, planner->milestoneState(e.u), planner->milestoneState(e.v));
    ASSERT_NEAR(e.weight, t, 1e-12 * (1 + t));
  }
  EXPECT_GT(costed, planner->edgeCount() / 2);
  EXPECT_EQ(solveQuery(*planner, makeQuery(w, 5, 5, 9, 9)), ob::PlannerStatus::INVALID_START);
}

namespace {

// Sum of the objective's motion costs along the path in the direction of travel.
double forwardCost(const ob::OptimizationObjective& opt, const og::PathGeometric& path) {
  double c = 0;
  for (std::size_t i = 1; i < path.getStateCount(); ++i)
    c += opt.motionCost(path.getState(i - 1), path.getState(i)).value();
  return c;
}

World directedWorld(double alpha) {
  return makeWorld(alpha, {},
                   {std::make_shared<DirectedDiscCost>("gap", 5, 7, 1.3, 3.0, 0.5),
                    std::make_shared<DirectedDiscCost>("left", 2.5, 5, 1.0, 1.0, 0.2)});
}

}  // namespace

// Direction-dependent deformation costs (only motion in +x is charged): each edge caches both
// directions, A* charges the one it traverses, and the solution cost is the forward sum of the
// objective's motion costs, equal to Dijkstra over a directed truth graph.
TEST(DeformationPRMstar, DirectionDependentCostsAreChargedForward) {
  World w = directedWorld(0.5);
  w.objective->setRiskFactor(1.0);
  auto planner = builtPlanner(w, 500);
  std::size_t asymmetric = 0;
  for (const auto& e : planner->edgeCosts()) {
    const ob::State *a = planner->milestoneState(e.u), *b = planner->milestoneState(e.v);
    const double f = truthWeight(w, a, b), r = truthWeight(w, b, a);
    ASSERT_NEAR(e.weight, f, 1e-12 * (1 + f));
    ASSERT_NEAR(e.weightReverse, r, 1e-12 * (1 + r));
    ASSERT_EQ(e.travel, e.travelReverse);
    asymmetric += std::abs(f - r) > 0.1;
  }
  EXPECT_GT(asymmetric, 20u);

  std::mt19937 rng(13);
  std::pair<double, double> from, to;
  for (int q = 0; q < 12; ++q) {
    if (q % 2 == 0) {
      from = randomFree(w, rng);
      to = randomFree(w, rng);
    } else {  // every other query is the reverse of the previous one
      std::swap(from, to);
    }
    auto pdef = makeQuery(w, from.first, from.second, to.first, to.second);
    ASSERT_EQ(solveQuery(*planner, pdef), ob::PlannerStatus::EXACT_SOLUTION);
    const double cost = planner->lastSolutionCost();
    // No prediction is negative here, so the clamp never acts: exact forward sum.
    EXPECT_NEAR(cost, forwardCost(*w.objective, solution(pdef)), 1e-9 * (1 + cost)) << q;
    const double truth = exportedTruthCost(w, *planner);
    EXPECT_NEAR(cost, truth, 1e-9 * (1 + truth)) << "query " << q;
  }

  // Eastward through the wide gap is charged, westward is free: the two directions of the
  // same pair take different corridors.
  auto east = makeQuery(w, 1, 7, 9, 7), west = makeQuery(w, 9, 7, 1, 7);
  ASSERT_EQ(solveQuery(*planner, east), ob::PlannerStatus::EXACT_SOLUTION);
  const double eastCost = planner->lastSolutionCost();
  EXPECT_LT(crossingY(solution(east)), 3.01);
  ASSERT_EQ(solveQuery(*planner, west), ob::PlannerStatus::EXACT_SOLUTION);
  const double westCost = planner->lastSolutionCost();
  EXPECT_GT(crossingY(solution(west)), 6);
  EXPECT_EQ(parts(w, solution(west)).deformation, 0);
  EXPECT_LT(westCost, eastCost);
  EXPECT_NEAR(westCost, forwardCost(*w.objective, solution(west)), 1e-9 * (1 + westCost));
  std::cout << "[ figures  ] directed discs: east " << eastCost << " (crossing y "
            << crossingY(solution(east)) << "), west " << westCost << " (crossing y "
            << crossingY(solution(west)) << ")\n";
}

// A non-deformation objective that is not symmetric: the reverse direction is evaluated with
// motionCost(b, a) and the solution is the forward sum.
TEST(DeformationPRMstar, AsymmetricGenericObjective) {
  struct Uphill : ob::OptimizationObjective {
    explicit Uphill(const ob::SpaceInformationPtr& si) : ob::OptimizationObjective(si) {}
    ob::Cost stateCost(const ob::State*) const override { return ob::Cost(0); }
    ob::Cost motionCost(const ob::State* a, const ob::State* b) const override {
      return ob::Cost(si_->distance(a, b) + 4 * std::max(0.0, y(b) - y(a)));  // climbing costs
    }
    bool isSymmetric() const override { return false; }
  };
  World w = makeWorld(0.5);
  auto uphill = std::make_shared<Uphill>(w.si);
  auto planner = std::make_shared<DeformationPRMstar>(w.si);
  planner->setProblemDefinition(makeQuery(w, 1, 1, 9, 9, uphill));
  planner->setup();
  planner->growRoadmap(300);
  for (const auto& e : planner->edgeCosts()) {
    const ob::State *a = planner->milestoneState(e.u), *b = planner->milestoneState(e.v);
    ASSERT_EQ(e.weight, uphill->motionCost(a, b).value());
    ASSERT_EQ(e.weightReverse, uphill->motionCost(b, a).value());
  }
  for (auto [sx, sy, gx, gy] : {std::tuple{1.0, 1.0, 9.0, 9.0}, std::tuple{9.0, 9.0, 1.0, 1.0}}) {
    auto pdef = makeQuery(w, sx, sy, gx, gy, uphill);
    ASSERT_EQ(solveQuery(*planner, pdef), ob::PlannerStatus::EXACT_SOLUTION);
    const double cost = planner->lastSolutionCost();
    EXPECT_NEAR(cost, forwardCost(*uphill, solution(pdef)), 1e-9 * (1 + cost));
    ob::PlannerData pd(w.si);
    planner->getPlannerData(pd);
    const double truth = truthCost(pd, adjacency(pd, [&](const ob::State* a, const ob::State* b) {
                                     return uphill->motionCost(a, b).value();
                                   }));
    EXPECT_NEAR(cost, truth, 1e-9 * (1 + truth));
  }
}
