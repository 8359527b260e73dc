#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include <atomic>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <cmath>
#include <random>

#include "ompl_deform/navigation/GridPlanner.h"
#include "ompl_deform/navigation/GridValidityChecker.h"
#include "ompl_deform/navigation/NavigationError.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace ompl_deform;
using navigation::GridPlanner;
using navigation::OccupancyGrid;
using Cell = OccupancyGrid::Cell;

namespace {

/** An analytic deformation cost: density times the length of the segment inside a disc,
    doubled for motions towards +x (direction dependent), counting its calls. */
class DiscCost : public planning::DeformationCostFunction {
 public:
  DiscCost(const Eigen::Vector2d& centre, double radius, double density)
      : planning::DeformationCostFunction(
            "disc", radius, 2, Eigen::Isometry3d(Eigen::Translation3d(centre.x(), centre.y(), 0))),
        density_(density) {}
  gp::Prediction segmentCost(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const override {
    ++calls;
    const Eigen::Vector2d c = pose().translation().head<2>();
    const Eigen::Vector2d p = a.head<2>(), d = b.head<2>() - a.head<2>();
    const double len = d.norm();
    if (len == 0) return {0, 0};
    // Chord of the line p + t d (t in [0, 1]) through the disc.
    const double A = d.squaredNorm(), B = 2 * d.dot(p - c),
                 C = (p - c).squaredNorm() - radius() * radius();
    const double disc = B * B - 4 * A * C;
    if (disc <= 0) return {0, 0};
    const double t0 = std::max(0.0, (-B - std::sqrt(disc)) / (2 * A));
    const double t1 = std::min(1.0, (-B + std::sqrt(disc)) / (2 * A));
    if (t1 <= t0) return {0, 0};
    return {density_ * (t1 - t0) * len * (d.x() > 0 ? 2.0 : 1.0), 0.01};
  }
  mutable std::atomic<long> calls{0};

 private:
  double density_;
};

struct World {
  std::shared_ptr<OccupancyGrid> map;
  ob::SpaceInformationPtr si;
  ob::ProblemDefinitionPtr pdef;
  std::shared_ptr<planning::DeformationCostObjective> objective;
  std::vector<std::shared_ptr<DiscCost>> discs;
  std::shared_ptr<GridPlanner> planner;
  std::shared_ptr<OccupancyGrid> inflated;
};

World makeWorld(std::shared_ptr<OccupancyGrid> map, double radius, bool se2,
                std::vector<std::shared_ptr<DiscCost>> discs, double alpha, unsigned conn = 4) {
  World w;
  w.map = map;
  w.discs = discs;
  ob::StateSpacePtr space;
  ob::RealVectorBounds b(2);
  b.setLow(0, map->origin().x());
  b.setLow(1, map->origin().y());
  b.setHigh(0, map->origin().x() + map->width() * map->resolution());
  b.setHigh(1, map->origin().y() + map->height() * map->resolution());
  if (se2) {
    auto s = std::make_shared<ob::SE2StateSpace>();
    s->setBounds(b);
    space = s;
  } else {
    auto s = std::make_shared<ob::RealVectorStateSpace>(2);
    s->setBounds(b);
    space = s;
  }
  w.si = std::make_shared<ob::SpaceInformation>(space);
  w.inflated = std::make_shared<OccupancyGrid>(map->inflated(radius));
  w.si->setStateValidityChecker(
      std::make_shared<navigation::GridValidityChecker>(w.si, w.inflated));
  w.si->setStateValidityCheckingResolution(0.002);
  w.si->setup();
  std::vector<planning::DeformationCostFunctionPtr> objs(discs.begin(), discs.end());
  w.objective = std::make_shared<planning::DeformationCostObjective>(w.si, objs, alpha);
  w.pdef = std::make_shared<ob::ProblemDefinition>(w.si);
  w.pdef->setOptimizationObjective(w.objective);
  w.planner = std::make_shared<GridPlanner>(w.si, map, radius);
  w.planner->setConnectivity(conn);
  w.planner->setProblemDefinition(w.pdef);
  w.planner->setup();
  return w;
}

void setQuery(World& w, const Eigen::Vector2d& s, const Eigen::Vector2d& g) {
  ob::ScopedState<> a(w.si), b(w.si);
  a[0] = s.x();
  a[1] = s.y();
  b[0] = g.x();
  b[1] = g.y();
  if (w.si->getStateDimension() == 3) a[2] = b[2] = 0.0;  // SE(2): yaw 0
  w.pdef->clearSolutionPaths();
  w.pdef->setStartAndGoalStates(a, b);
  w.planner->setProblemDefinition(w.pdef);
}

/** Dijkstra (Boost) over the inflated map's free cells, built here from the map alone, with
    arc weights evaluated directly by the objective; returns the cost start -> goal. */
double referenceCost(const World& w, const Eigen::Vector2d& s, const Eigen::Vector2d& g,
                     unsigned conn) {
  using Graph =
      boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property,
                            boost::property<boost::edge_weight_t, double>>;
  const OccupancyGrid& m = *w.inflated;
  const std::size_t n = m.cells().size();
  Graph graph(n + 2);  // cells, then start n and goal n + 1
  ob::ScopedState<> a(w.si), b(w.si);
  auto stateAt = [&](ob::ScopedState<>& st, const Eigen::Vector2d& p) {
    st[0] = p.x();
    st[1] = p.y();
    if (w.si->getStateDimension() == 3) st[2] = 0.0;
  };
  for (unsigned iy = 0; iy < m.height(); ++iy)
    for (unsigned ix = 0; ix < m.width(); ++ix) {
      if (!m.isFree(ix, iy)) continue;
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy) {
          if ((dx == 0 && dy == 0) || (conn == 4 && dx != 0 && dy != 0)) continue;
          if (!m.isFree(ix + dx, iy + dy)) continue;
          if (dx != 0 && dy != 0 && (!m.isFree(ix + dx, iy) || !m.isFree(ix, iy + dy))) continue;
          stateAt(a, m.cellCentre(ix, iy));
          stateAt(b, m.cellCentre(ix + dx, iy + dy));
          boost::add_edge(m.index(ix, iy), m.index(ix + dx, iy + dy),
                          w.objective->motionCost(a.get(), b.get()).value(), graph);
        }
    }
  long sx, sy, gx, gy;
  if (!m.cellOf(s, sx, sy) || !m.cellOf(g, gx, gy)) return -1;
  stateAt(a, s);
  stateAt(b, m.cellCentre(sx, sy));
  boost::add_edge(n, m.index(sx, sy), w.objective->motionCost(a.get(), b.get()).value(), graph);
  stateAt(a, m.cellCentre(gx, gy));
  stateAt(b, g);
  boost::add_edge(m.index(gx, gy), n + 1, w.objective->motionCost(a.get(), b.get()).value(), graph);
  std::vector<double> dist(n + 2);
  boost::dijkstra_shortest_paths(graph, n, boost::distance_map(dist.data()));
  // Boost marks unreachable vertices with the largest double.
  return dist[n + 1] >= std::numeric_limits<double>::max() ? std::numeric_limits<double>::infinity()
                                                           : dist[n + 1];
}

std::shared_ptr<OccupancyGrid> randomMap(std::mt19937& rng, unsigned w, unsigned h) {
  auto m = std::make_shared<OccupancyGrid>(w, h, 0.1, Eigen::Vector3d(-1.0, 0.5, 0.0));
  for (int k = 0; k < 12; ++k) {
    const double x = (rng() % w) * 0.1, y = (rng() % h) * 0.1;
    m->fillRectangle({x, y}, {x + 0.1 * (rng() % 8), y + 0.1 * (rng() % 3)}, Cell::Occupied);
  }
  return m;
}

std::vector<Eigen::Vector2d> pathPoints(const ob::ProblemDefinition& pdef) {
  std::vector<Eigen::Vector2d> out;
  auto* p = pdef.getSolutionPath()->as<og::PathGeometric>();
  for (std::size_t i = 0; i < p->getStateCount(); ++i) {
    const auto* s = p->getState(i);
    const auto* rv = dynamic_cast<const ob::RealVectorStateSpace::StateType*>(s);
    if (rv)
      out.emplace_back(rv->values[0], rv->values[1]);
    else {
      const auto* se = s->as<ob::SE2StateSpace::StateType>();
      out.emplace_back(se->getX(), se->getY());
    }
  }
  return out;
}

double pathCost(const World& w) {
  auto* p = w.pdef->getSolutionPath()->as<og::PathGeometric>();
  double c = 0;
  for (std::size_t i = 0; i + 1 < p->getStateCount(); ++i)
    c += w.objective->motionCost(p->getState(i), p->getState(i + 1)).value();
  return c;
}

}  // namespace

TEST(GridPlanner, AStarEqualsDijkstraOnRandomMaps) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  std::mt19937 rng(2024);
  int solved = 0, unsolved = 0;
  for (int trial = 0; trial < 24; ++trial) {
    const unsigned conn = trial % 2 ? 8 : 4;
    auto map = randomMap(rng, 30, 20);
    std::vector<std::shared_ptr<DiscCost>> discs;
    for (int k = 0; k < 2; ++k)
      discs.push_back(std::make_shared<DiscCost>(
          Eigen::Vector2d(-1 + 0.1 * (rng() % 30), 0.5 + 0.1 * (rng() % 20)), 0.4, 5.0));
    const double alpha = (rng() % 11) / 10.0;
    World w = makeWorld(map, 0.1, trial % 3 == 0, discs, alpha, conn);
    // Start and goal in random free cells of the inflated map, off the cell centres.
    std::vector<Eigen::Vector2d> freePoints;
    for (unsigned iy = 0; iy < 20; ++iy)
      for (unsigned ix = 0; ix < 30; ++ix)
        if (w.inflated->isFree(ix, iy))
          freePoints.push_back(w.inflated->cellCentre(ix, iy) + Eigen::Vector2d(0.02, -0.03));
    ASSERT_GE(freePoints.size(), 2u);
    const Eigen::Vector2d s = freePoints[rng() % freePoints.size()];
    const Eigen::Vector2d g = freePoints[rng() % freePoints.size()];
    setQuery(w, s, g);
    const ob::PlannerStatus status = w.planner->solve(1.0);
    const double ref = referenceCost(w, s, g, conn);
    if (std::isinf(ref)) {
      EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT) << "trial " << trial;
      ++unsolved;
      continue;
    }
    ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION)
        << "trial " << trial << " ref " << ref << " s " << s.transpose() << " g " << g.transpose()
        << " nodes " << w.planner->nodeCount() << " expanded " << w.planner->expandedLast();
    ++solved;
    EXPECT_NEAR(w.planner->lastSolutionCost(), ref, 1e-9 * (1 + ref)) << "trial " << trial;
    EXPECT_NEAR(pathCost(w), ref, 1e-9 * (1 + ref)) << "trial " << trial;
  }
  EXPECT_GE(solved, 12);  // the maps are mostly connected
}

TEST(GridPlanner, PathIsCollisionFreeOnTheInflatedMap) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  std::mt19937 rng(99);
  for (int trial = 0; trial < 6; ++trial) {
    auto map = randomMap(rng, 30, 20);
    const double r = 0.12;
    World w = makeWorld(map, r, false, {}, 0.0, trial % 2 ? 8 : 4);
    setQuery(w, {-0.95 + 0.05, 0.55 + 0.05}, {1.9, 2.4});
    if (w.planner->solve(1.0) != ob::PlannerStatus::EXACT_SOLUTION) continue;
    const auto pts = pathPoints(*w.pdef);
    for (std::size_t i = 0; i + 1 < pts.size(); ++i)
      for (int k = 0; k <= 8; ++k) {
        const Eigen::Vector2d q = pts[i] + (pts[i + 1] - pts[i]) * (k / 8.0);
        EXPECT_TRUE(w.inflated->isFreeAt(q)) << q.transpose();
        // Clearance from every occupied square of the raw map, except around start and goal
        // (they may sit anywhere in their free cell).
        if (i == 0 || i + 2 == pts.size()) continue;
        for (unsigned oy = 0; oy < 20; ++oy)
          for (unsigned ox = 0; ox < 30; ++ox) {
            if (map->at(ox, oy) == Cell::Free) continue;
            const Eigen::Vector2d o = map->cellCentre(ox, oy);
            const double dx = std::max(std::abs(q.x() - o.x()) - 0.05, 0.0);
            const double dy = std::max(std::abs(q.y() - o.y()) - 0.05, 0.0);
            ASSERT_GE(std::hypot(dx, dy), r - 1e-9);
          }
      }
  }
}

namespace {

/** 4 x 3 m with a wall at x = 2 that has a short opening straight between start and goal,
    where a costly disc sits, and a far opening at the top. */
World twoWayWorld(double alpha) {
  auto map = std::make_shared<OccupancyGrid>(40, 30, 0.1);
  map->fillRectangle({1.95, 0}, {2.05, 1.2}, Cell::Occupied);
  map->fillRectangle({1.95, 1.8}, {2.05, 2.5}, Cell::Occupied);
  auto disc = std::make_shared<DiscCost>(Eigen::Vector2d(2.0, 1.5), 0.6, 20.0);
  return makeWorld(map, 0.1, false, {disc}, alpha);
}

}  // namespace

TEST(GridPlanner, AlphaChangesTheRouteAndRecombinesWithoutReevaluation) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  World w = twoWayWorld(0.0);
  setQuery(w, {0.55, 1.55}, {3.45, 1.55});
  ASSERT_EQ(w.planner->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  auto maxY = [](const std::vector<Eigen::Vector2d>& p) {
    double m = -1e9;
    for (const auto& q : p) m = std::max(m, q.y());
    return m;
  };
  const auto shortRoute = pathPoints(*w.pdef);
  EXPECT_LT(maxY(shortRoute), 1.8);                       // through the short opening
  EXPECT_NEAR(w.planner->lastSolutionCost(), 2.9, 1e-9);  // alpha 0: straight, 2.9 m
  const long calls = w.discs[0]->calls;
  EXPECT_GT(calls, 0);

  w.planner->setAlpha(1.0);
  EXPECT_EQ(w.objective->alpha(), 1.0);
  setQuery(w, {0.55, 1.55}, {3.45, 1.55});
  ASSERT_EQ(w.planner->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_EQ(w.discs[0]->calls, calls);  // re-combined, not re-costed
  const auto longRoute = pathPoints(*w.pdef);
  EXPECT_GT(maxY(longRoute), 2.5);  // over the top opening
  EXPECT_NEAR(w.planner->lastSolutionCost(), 0.0, 1e-12);
  // The cached answer equals a fresh planner's at alpha 1.
  World fresh = twoWayWorld(1.0);
  setQuery(fresh, {0.55, 1.55}, {3.45, 1.55});
  ASSERT_EQ(fresh.planner->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_DOUBLE_EQ(fresh.planner->lastSolutionCost(), w.planner->lastSolutionCost());

  // Moving the object re-costs the edges at the next solve.
  w.discs[0]->setPose(Eigen::Isometry3d(Eigen::Translation3d(2.0, 2.8, 0)));
  w.planner->setAlpha(0.5);
  setQuery(w, {0.55, 1.55}, {3.45, 1.55});
  ASSERT_EQ(w.planner->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_GT(w.discs[0]->calls, calls);
  EXPECT_LT(maxY(pathPoints(*w.pdef)), 1.8);
  EXPECT_NEAR(pathCost(w), w.planner->lastSolutionCost(), 1e-9);
}

TEST(GridPlanner, FollowsThePlannerContract) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  World w = twoWayWorld(0.5);
  setQuery(w, {0.55, 1.55}, {3.45, 1.55});
  // A condition that has fired already: nothing is costed, TIMEOUT; the next call resumes.
  EXPECT_EQ(w.planner->solve(ob::PlannerTerminationCondition([] { return true; })),
            ob::PlannerStatus::TIMEOUT);
  EXPECT_FALSE(w.pdef->hasSolution());
  ASSERT_EQ(w.planner->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  const double cost = w.planner->lastSolutionCost();
  // Planner data: every node and both arcs of every edge, with their own weights.
  ob::PlannerData data(w.si);
  w.planner->getPlannerData(data);
  EXPECT_EQ(data.numEdges(), 2 * w.planner->edgeCount());
  EXPECT_EQ(data.numStartVertices(), 1u);
  EXPECT_EQ(data.numGoalVertices(), 1u);
  bool asymmetric = false;
  for (const auto& e : w.planner->edges()) asymmetric |= e.dir[0].weight != e.dir[1].weight;
  EXPECT_TRUE(asymmetric);  // the disc's cost depends on the direction
  // Cost threshold: met -> optimized; unmet -> still the grid optimum, not optimized.
  w.objective->setCostThreshold(ob::Cost(cost + 1));
  setQuery(w, {0.55, 1.55}, {3.45, 1.55});
  ASSERT_EQ(w.planner->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(w.pdef->hasOptimizedSolution());
  w.objective->setCostThreshold(ob::Cost(cost / 2));
  setQuery(w, {0.55, 1.55}, {3.45, 1.55});
  ASSERT_EQ(w.planner->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_FALSE(w.pdef->hasOptimizedSolution());
  EXPECT_DOUBLE_EQ(w.planner->lastSolutionCost(), cost);
  // clear(): the next solve rebuilds and answers the same.
  w.planner->clear();
  setQuery(w, {0.55, 1.55}, {3.45, 1.55});
  ASSERT_EQ(w.planner->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_DOUBLE_EQ(w.planner->lastSolutionCost(), cost);
  // A start in the inflated wall: INVALID_START. A goal there: INVALID_GOAL.
  setQuery(w, {2.0, 0.5}, {3.5, 1.5});
  EXPECT_EQ(w.planner->solve(1.0), ob::PlannerStatus::INVALID_START);
  setQuery(w, {0.5, 1.5}, {2.1, 0.5});
  EXPECT_EQ(w.planner->solve(0.05), ob::PlannerStatus::INVALID_GOAL);  // waits for a valid goal
  EXPECT_THROW(w.planner->setConnectivity(6), navigation::NavigationError);
}
