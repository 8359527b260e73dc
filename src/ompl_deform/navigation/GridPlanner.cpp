#include "ompl_deform/navigation/GridPlanner.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <queue>

#include "ompl_deform/navigation/NavigationError.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_deform::navigation {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

GridPlanner::GridPlanner(const ob::SpaceInformationPtr& si, OccupancyGridConstPtr map,
                         double robotRadius)
    : ob::Planner(si, "GridPlanner"), map_(std::move(map)), robotRadius_(robotRadius) {
  if (!map_) throw NavigationError("GridPlanner: no map");
  if (!(robotRadius >= 0) || !std::isfinite(robotRadius))
    throw NavigationError("GridPlanner: robot radius must be >= 0");
  try {
    geometry_ = std::make_shared<planning::StateGeometry>(si->getStateSpace().get());
  } catch (const std::exception& e) {
    throw NavigationError(std::string("GridPlanner: ") + e.what());
  }
  if (geometry_->dimension() != 2) throw NavigationError("GridPlanner: plans in R^2 or SE(2) only");
  specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
  specs_.approximateSolutions = false;
  specs_.optimizingPaths = true;
  specs_.directed = true;
  declareParam<double>("alpha", this, &GridPlanner::setAlpha, &GridPlanner::getAlpha, "0.:0.05:1.");
  declareParam<double>("risk_factor", this, &GridPlanner::setRiskFactor,
                       &GridPlanner::getRiskFactor, "0.:0.5:10.");
  declareParam<unsigned>("connectivity", this, &GridPlanner::setConnectivity,
                         &GridPlanner::getConnectivity, "4,8");
}

GridPlanner::~GridPlanner() {
  freeNodes();
  clearQuery();
}

void GridPlanner::freeNodes() {
  for (Node& n : nodes_) si_->freeState(n.state);
  nodes_.clear();
  nodeOfCell_.clear();
  edges_.clear();
  nextToCost_ = 0;
}

void GridPlanner::setConnectivity(unsigned connectivity) {
  if (connectivity != 4 && connectivity != 8)
    throw NavigationError("GridPlanner: connectivity must be 4 or 8 (got " +
                          std::to_string(connectivity) + ")");
  if (connectivity != connectivity_) {
    connectivity_ = connectivity;
    freeNodes();
    setup_ = false;
  }
}

void GridPlanner::setAlpha(double alpha) {
  if (!(alpha >= 0 && alpha <= 1)) throw std::invalid_argument("alpha must lie in [0, 1]");
  alpha_ = alpha;
  if (dobj_) {
    dobj_->setAlpha(alpha);
    recombine();
  }
}

double GridPlanner::getAlpha() const { return dobj_ ? dobj_->alpha() : std::max(alpha_, 0.0); }

void GridPlanner::setRiskFactor(double k) {
  if (!(k >= 0) || !std::isfinite(k)) throw std::invalid_argument("risk factor must be >= 0");
  riskFactor_ = k;
  if (dobj_) {
    dobj_->setRiskFactor(k);
    recombine();
  }
}

double GridPlanner::getRiskFactor() const {
  return dobj_ ? dobj_->riskFactor() : std::max(riskFactor_, 0.0);
}

long GridPlanner::nodeAt(long ix, long iy) const {
  if (!inflated_.inside(ix, iy) || nodeOfCell_.empty()) return -1;
  return nodeOfCell_[inflated_.index(static_cast<unsigned>(ix), static_cast<unsigned>(iy))];
}

void GridPlanner::setup() {
  ob::Planner::setup();
  if (!nodes_.empty()) return;
  inflated_ = map_->inflated(robotRadius_);
  nodeOfCell_.assign(inflated_.cells().size(), -1);
  const double z = geometry_->planeHeight();
  for (unsigned iy = 0; iy < inflated_.height(); ++iy)
    for (unsigned ix = 0; ix < inflated_.width(); ++ix) {
      if (!inflated_.isFree(ix, iy)) continue;
      ob::State* s = si_->allocState();
      const Eigen::Vector2d c = inflated_.cellCentre(ix, iy);
      geometry_->setPosition(s, {c.x(), c.y(), z});
      if (!si_->satisfiesBounds(s) || !si_->isValid(s)) {
        si_->freeState(s);
        continue;
      }
      nodeOfCell_[inflated_.index(ix, iy)] = static_cast<long>(nodes_.size());
      nodes_.push_back(Node{ix, iy, s, {}});
    }
  // Edges to the right, up and (8-connectivity) the two upper diagonals of every node.
  const int offsets[4][2] = {{1, 0}, {0, 1}, {1, 1}, {-1, 1}};
  const int used = connectivity_ == 8 ? 4 : 2;
  for (std::size_t u = 0; u < nodes_.size(); ++u) {
    const long ix = nodes_[u].ix, iy = nodes_[u].iy;
    for (int k = 0; k < used; ++k) {
      const long v = nodeAt(ix + offsets[k][0], iy + offsets[k][1]);
      if (v < 0) continue;
      if (k >= 2 && (nodeAt(ix + offsets[k][0], iy) < 0 || nodeAt(ix, iy + 1) < 0)) continue;
      if (!si_->checkMotion(nodes_[u].state, nodes_[v].state) ||
          !si_->checkMotion(nodes_[v].state, nodes_[u].state))
        continue;
      const std::size_t id = edges_.size();
      edges_.push_back(Edge{u, static_cast<std::size_t>(v), {}, false});
      nodes_[u].arcs.emplace_back(id, 0);
      nodes_[v].arcs.emplace_back(id, 1);
    }
  }
  nextToCost_ = 0;
}

void GridPlanner::clear() {
  ob::Planner::clear();
  freeNodes();
  clearQuery();
  objective_.reset();
  dobj_ = nullptr;
  key_ = CostKey{};
  lastCost_ = kInf;
  setup_ = false;
}

void GridPlanner::setProblemDefinition(const ob::ProblemDefinitionPtr& pdef) {
  ob::Planner::setProblemDefinition(pdef);
  clearQuery();
}

void GridPlanner::clearQuery() {
  if (queryStart_) si_->freeState(queryStart_);
  if (queryGoal_) si_->freeState(queryGoal_);
  queryStart_ = queryGoal_ = nullptr;
  pis_.restart();
}

GridPlanner::CostKey GridPlanner::currentKey() const {
  CostKey k;
  k.objective = objective_.get();
  if (dobj_)
    for (std::size_t i = 0; i < dobj_->objects().size(); ++i) {
      k.weights.push_back(dobj_->objectWeight(i));
      k.poses.push_back(dobj_->objects()[i]->pose().matrix());
    }
  return k;
}

void GridPlanner::invalidateCosts() {
  for (Edge& e : edges_) e.costed = false;
  nextToCost_ = 0;
}

void GridPlanner::syncObjective() {
  const ob::OptimizationObjectivePtr obj =
      pdef_ && pdef_->hasOptimizationObjective()
          ? pdef_->getOptimizationObjective()
          : std::make_shared<ob::PathLengthOptimizationObjective>(si_);
  if (obj != objective_) {
    objective_ = obj;
    dobj_ = dynamic_cast<planning::DeformationCostObjective*>(objective_.get());
  }
  if (dobj_) {
    if (alpha_ >= 0) dobj_->setAlpha(alpha_);
    if (riskFactor_ >= 0) dobj_->setRiskFactor(riskFactor_);
  }
  const CostKey k = currentKey();
  if (!(k == key_)) {
    key_ = k;
    invalidateCosts();
  }
  recombine();
}

void GridPlanner::costArc(const Edge& e, int dir, ArcCosts& out) const {
  const ob::State* a = nodes_[dir == 0 ? e.u : e.v].state;
  const ob::State* b = nodes_[dir == 0 ? e.v : e.u].state;
  if (dobj_) {
    out.travel = dobj_->travelCost(a, b);
    const auto parts = dobj_->deformationParts(geometry_->position(a), geometry_->position(b));
    out.mean = parts.mean;
    out.stddev = parts.stddev;
  } else {
    out.travel = objective_->motionCost(a, b).value();
    out.mean = out.stddev = 0;
  }
}

double GridPlanner::combined(const ArcCosts& c) const {
  if (!dobj_) return c.travel;
  return dobj_->combine(
      planning::DeformationCostObjective::riskAdjusted(c.mean, c.stddev, dobj_->riskFactor()),
      c.travel);
}

void GridPlanner::recombine() {
  for (std::size_t i = 0; i < nextToCost_; ++i)
    for (ArcCosts& c : edges_[i].dir) c.weight = combined(c);
}

long GridPlanner::queryNode(const ob::State* s) const {
  const Eigen::Vector3d p = geometry_->position(s);
  long ix = 0, iy = 0;
  if (!inflated_.cellOf(p.head<2>(), ix, iy)) return -1;
  const long n = nodeAt(ix, iy);
  if (n < 0 || !si_->checkMotion(s, nodes_[n].state)) return -1;
  return n;
}

ob::PlannerStatus GridPlanner::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  syncObjective();
  // Edge costing, resumable.
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t before = nextToCost_;
  const bool symmetric = !dobj_ && objective_->isSymmetric();
  while (nextToCost_ < edges_.size()) {
    if ((nextToCost_ - before) % 64 == 0 && ptc()) break;
    Edge& e = edges_[nextToCost_];
    costArc(e, 0, e.dir[0]);
    if (symmetric)
      e.dir[1] = e.dir[0];
    else
      costArc(e, 1, e.dir[1]);
    for (ArcCosts& c : e.dir) c.weight = combined(c);
    e.costed = true;
    ++nextToCost_;
  }
  edgesCostedLast_ = nextToCost_ - before;
  if (edgesCostedLast_ > 0) edgeCostSeconds_ = seconds(t0);
  if (nextToCost_ < edges_.size()) return ob::PlannerStatus::TIMEOUT;

  // The query.
  if (!queryStart_) {
    if (const ob::State* s = pis_.nextStart()) queryStart_ = si_->cloneState(s);
  }
  if (!queryStart_) {
    OMPL_ERROR("%s: no valid start state", getName().c_str());
    return ob::PlannerStatus::INVALID_START;
  }
  const long startNode = queryNode(queryStart_);
  if (startNode < 0) {
    OMPL_ERROR("%s: the start lies outside the free cells of the inflated map", getName().c_str());
    return ob::PlannerStatus::INVALID_START;
  }
  if (!queryGoal_) {
    if (const ob::State* g = pis_.nextGoal(ptc)) queryGoal_ = si_->cloneState(g);
  }
  if (!queryGoal_) {
    OMPL_ERROR("%s: no valid goal state", getName().c_str());
    return ob::PlannerStatus::INVALID_GOAL;
  }
  const long goalNode = queryNode(queryGoal_);
  if (goalNode < 0) {
    OMPL_ERROR("%s: the goal lies outside the free cells of the inflated map", getName().c_str());
    return ob::PlannerStatus::INVALID_GOAL;
  }

  // A* from the start node; the motions start -> its node and goal node -> goal are
  // charged exactly.
  const auto t1 = std::chrono::steady_clock::now();
  const ob::OptimizationObjective& obj = *objective_;
  const std::size_t n = nodes_.size();
  std::vector<ob::Cost> g(n, obj.infiniteCost());
  std::vector<long> parent(n, -1);
  std::vector<char> closed(n, 0);
  std::vector<double> h(n, -1);
  auto heuristic = [&](std::size_t i) {
    if (h[i] < 0) h[i] = obj.motionCostHeuristic(nodes_[i].state, queryGoal_).value();
    return h[i];
  };
  using Entry = std::pair<ob::Cost, std::size_t>;  // (f, node)
  auto worse = [&obj](const Entry& a, const Entry& b) {
    return obj.isCostBetterThan(b.first, a.first);
  };
  std::priority_queue<Entry, std::vector<Entry>, decltype(worse)> open(worse);
  const ob::Cost toGoal = obj.motionCost(nodes_[goalNode].state, queryGoal_);
  g[startNode] = obj.motionCost(queryStart_, nodes_[startNode].state);
  open.emplace(obj.combineCosts(g[startNode], ob::Cost(heuristic(startNode))), startNode);
  expandedLast_ = 0;
  bool found = false;
  while (!open.empty()) {
    const auto [f, u] = open.top();
    open.pop();
    if (closed[u]) continue;
    closed[u] = 1;
    ++expandedLast_;
    if (static_cast<long>(u) == goalNode) {
      found = true;
      break;
    }
    if (expandedLast_ % 1024 == 0 && ptc()) break;
    for (const auto& [edge, dir] : nodes_[u].arcs) {
      const Edge& e = edges_[edge];
      const std::size_t v = dir == 0 ? e.v : e.u;
      if (closed[v]) continue;
      const ob::Cost w(e.dir[dir].weight);
      if (std::isnan(w.value())) continue;
      const ob::Cost c = obj.combineCosts(g[u], w);
      if (obj.isCostBetterThan(c, g[v])) {
        g[v] = c;
        parent[v] = static_cast<long>(u);
        open.emplace(obj.combineCosts(c, ob::Cost(heuristic(v))), v);
      }
    }
  }
  searchSeconds_ = seconds(t1);
  if (!found) {
    lastCost_ = kInf;
    return ob::PlannerStatus::TIMEOUT;
  }
  std::vector<std::size_t> chain;
  for (long v = goalNode; v >= 0; v = parent[v]) chain.push_back(static_cast<std::size_t>(v));
  auto path = std::make_shared<og::PathGeometric>(si_);
  path->append(queryStart_);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) path->append(nodes_[*it].state);
  path->append(queryGoal_);
  const ob::Cost cost = obj.combineCosts(g[goalNode], toGoal);
  lastCost_ = cost.value();
  ob::PlannerSolution solution(path);
  solution.setPlannerName(getName());
  solution.setOptimized(objective_, cost, obj.isSatisfied(cost));
  pdef_->addSolutionPath(solution);
  return ob::PlannerStatus::EXACT_SOLUTION;
}

void GridPlanner::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  std::vector<unsigned> index(nodes_.size());
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    index[i] = data.addVertex(ob::PlannerDataVertex(nodes_[i].state));
  for (const Edge& e : edges_) {
    if (!e.costed) continue;
    const unsigned u = index[e.u], v = index[e.v];
    data.addEdge(u, v, ob::PlannerDataEdge(), ob::Cost(e.dir[0].weight));
    data.addEdge(v, u, ob::PlannerDataEdge(), ob::Cost(e.dir[1].weight));
  }
  if (queryStart_) data.addStartVertex(ob::PlannerDataVertex(queryStart_, 1));
  if (queryGoal_) data.addGoalVertex(ob::PlannerDataVertex(queryGoal_, 2));
}

}  // namespace ompl_deform::navigation
