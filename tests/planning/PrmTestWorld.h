#pragma once
// Test-only analytic world for DeformationPRMstar: R^2 in [0, 10]^2 with rectangular rigid walls
// and disc-shaped deformables whose cost is density * (length of the segment inside the disc),
// an exactly computable truth independent of the planner.
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <queue>
#include <utility>
#include <vector>

#include "ompl_deform/planning/DeformationCostFunction.h"
#include "ompl_deform/planning/DeformationCostObjective.h"

namespace prm_test {

namespace ob = ompl::base;
using ompl_deform::planning::DeformationCostFunction;
using ompl_deform::planning::DeformationCostObjective;

/** Disc of radius r at pose (2D); cost density * chord length, variance varDensity * length. */
class DiscCost : public DeformationCostFunction {
 public:
  DiscCost(const std::string& name, double cx, double cy, double r, double density,
           double varDensity = 0)
      : DeformationCostFunction(name, r, 2, translation(cx, cy)),
        density_(density),
        varDensity_(varDensity) {}
  static Eigen::Isometry3d translation(double x, double y) {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.translation() = Eigen::Vector3d(x, y, 0);
    return p;
  }
  /** Length of the 2D segment a -> b inside the disc. */
  double chord(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
    Eigen::Vector2d p = (pose().inverse() * a).head<2>();
    Eigen::Vector2d d = (pose().inverse() * b).head<2>() - p;
    const double A = d.squaredNorm(), B = 2 * p.dot(d), C = p.squaredNorm() - radius() * radius();
    if (A == 0) return 0;
    const double disc = B * B - 4 * A * C;
    if (disc <= 0) return 0;
    const double t1 = (-B - std::sqrt(disc)) / (2 * A), t2 = (-B + std::sqrt(disc)) / (2 * A);
    const double lo = std::max(0.0, t1), hi = std::min(1.0, t2);
    return hi > lo ? (hi - lo) * std::sqrt(A) : 0.0;
  }
  ompl_deform::gp::Prediction segmentCost(const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b) const override {
    calls.fetch_add(1, std::memory_order_relaxed);
    const double l = chord(a, b);
    return {density_ * l, varDensity_ * l};
  }
  /** Number of segmentCost evaluations (to check that re-combining evaluates nothing). */
  mutable std::atomic<long> calls{0};

 private:
  double density_, varDensity_;
};

/** Direction-dependent disc (an asymmetric Eq. 6.2 stand-in): charges the DiscCost of a motion
    only if it moves in +x (b.x > a.x, world frame); motions in -x or along y are free. */
class DirectedDiscCost : public DiscCost {
 public:
  using DiscCost::DiscCost;
  ompl_deform::gp::Prediction segmentCost(const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b) const override {
    const ompl_deform::gp::Prediction p = DiscCost::segmentCost(a, b);  // counts the call
    return b.x() > a.x() ? p : ompl_deform::gp::Prediction{0, 0};
  }
};

struct Rect {
  double x0, y0, x1, y1;
  bool contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

/** Rigid walls; the independent truth is free(x, y). isValid() tests the walls grown by a
    margin of half the motion-check step: discrete motion checking with samples at most one step
    apart is then provably sound (every point of a segment is within half a step of a sample),
    where plain walls let segments clip corners between two samples. */
class WallChecker : public ob::StateValidityChecker {
 public:
  WallChecker(const ob::SpaceInformationPtr& si, std::vector<Rect> walls)
      : ob::StateValidityChecker(si), walls_(std::move(walls)) {}
  bool free(double x, double y, double margin = 0) const {
    if (x < 0 || x > 10 || y < 0 || y > 10) return false;
    for (const Rect& r : walls_)
      if (Rect{r.x0 - margin, r.y0 - margin, r.x1 + margin, r.y1 + margin}.contains(x, y))
        return false;
    return true;
  }
  bool isValid(const ob::State* s) const override {
    const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
    return free(r->values[0], r->values[1], margin_);
  }
  void setMargin(double m) { margin_ = m; }
  const std::vector<Rect>& walls() const { return walls_; }

 private:
  std::vector<Rect> walls_;
  double margin_ = 0;
};

/** The test world: walls, deformables, objective. */
struct World {
  std::shared_ptr<ob::RealVectorStateSpace> space;
  ob::SpaceInformationPtr si;
  std::shared_ptr<WallChecker> checker;
  std::vector<std::shared_ptr<DiscCost>> discs;
  std::shared_ptr<DeformationCostObjective> objective;
};

/** Wall at x in [4.6, 5.4] with two gaps (y in [2, 3] and [6, 8]); a costly disc in the wide
    gap and a second one on the left. */
inline World makeWorld(double alpha = 0.5, std::vector<Rect> walls = {},
                       std::vector<std::shared_ptr<DiscCost>> discs = {}) {
  World w;
  w.space = std::make_shared<ob::RealVectorStateSpace>(2);
  w.space->setBounds(0, 10);
  w.si = std::make_shared<ob::SpaceInformation>(w.space);
  if (walls.empty()) walls = {{4.6, 0, 5.4, 2}, {4.6, 3, 5.4, 6}, {4.6, 8, 5.4, 10}, {7, 4, 8, 5}};
  if (discs.empty())
    discs = {std::make_shared<DiscCost>("gap", 5, 7, 1.3, 3.0, 0.5),
             std::make_shared<DiscCost>("left", 2.5, 5, 1.0, 1.0, 0.2)};
  w.checker = std::make_shared<WallChecker>(w.si, walls);
  w.si->setStateValidityChecker(w.checker);
  w.si->setStateValidityCheckingResolution(0.002);
  w.si->setup();
  w.checker->setMargin(0.5 * w.space->getLongestValidSegmentLength() * (1 + 1e-9));
  w.discs = discs;
  std::vector<ompl_deform::planning::DeformationCostFunctionPtr> objs(discs.begin(), discs.end());
  w.objective = std::make_shared<DeformationCostObjective>(w.si, objs, alpha);
  return w;
}

inline ob::ProblemDefinitionPtr makeQuery(const World& w, double sx, double sy, double gx,
                                          double gy, ob::OptimizationObjectivePtr opt = nullptr) {
  auto pdef = std::make_shared<ob::ProblemDefinition>(w.si);
  ob::ScopedState<> s(w.space), g(w.space);
  s[0] = sx;
  s[1] = sy;
  g[0] = gx;
  g[1] = gy;
  pdef->setStartAndGoalStates(s, g, 1e-9);
  pdef->setOptimizationObjective(opt ? opt : w.objective);
  return pdef;
}

inline double x(const ob::State* s) {
  return s->as<ob::RealVectorStateSpace::StateType>()->values[0];
}
inline double y(const ob::State* s) {
  return s->as<ob::RealVectorStateSpace::StateType>()->values[1];
}

/** Independent edge truth: alpha * max(0, sum mean + k sum std) + (1 - alpha) * distance. */
inline double truthWeight(const World& w, const ob::State* a, const ob::State* b) {
  const double k = w.objective->riskFactor();
  const Eigen::Vector3d pa(x(a), y(a), 0), pb(x(b), y(b), 0);
  double mean = 0, sd = 0;
  for (const auto& d : w.discs) {
    const auto p = d->segmentCost(pa, pb);
    mean += p.mean;
    sd += std::sqrt(p.variance);
  }
  const double def = std::max(0.0, mean + k * sd);
  const double alpha = w.objective->alpha();
  return alpha * def + (1 - alpha) * std::hypot(x(a) - x(b), y(a) - y(b));
}

/** Plain Dijkstra over an adjacency list; returns the distance from src to the nearest of
    goals (infinity if unreachable). */
inline double dijkstra(const std::vector<std::vector<std::pair<std::size_t, double>>>& adj,
                       std::size_t src, const std::vector<char>& isGoal) {
  std::vector<double> dist(adj.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  dist[src] = 0;
  q.push({0, src});
  while (!q.empty()) {
    auto [d, u] = q.top();
    q.pop();
    if (d > dist[u]) continue;
    if (isGoal[u]) return d;
    for (auto [v, w] : adj[u])
      if (d + w < dist[v]) {
        dist[v] = d + w;
        q.push({dist[v], v});
      }
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace prm_test
