#include "ompl_deform/planning/DeformationPRMstar.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/config/SelfConfig.h>

#include <algorithm>
#include <atomic>
#include <boost/graph/exception.hpp>
#include <boost/math/constants/constants.hpp>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <thread>

#include "ompl_deform/planning/PlanningError.h"
#include "ompl_deform/planning/RoadmapFile.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_deform::planning {

namespace {

// Goal milestones added at once from a sampleable goal region (GoalStates: all of them).
constexpr std::size_t kInitialGoals = 10;
// Growth iterations between attempts to add one more goal milestone.
constexpr std::size_t kGoalPeriod = 50;

}  // namespace

DeformationPRMstar::DeformationPRMstar(const ob::SpaceInformationPtr& si)
    : ob::Planner(si, "DeformationPRMstar"),
      defaultObjective_(std::make_shared<ob::PathLengthOptimizationObjective>(si)),
      lastSolutionCost_(std::numeric_limits<double>::infinity()) {
  specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
  specs_.approximateSolutions = false;
  specs_.optimizingPaths = true;
  specs_.multithreaded = true;
  declareParam<double>("alpha", this, &DeformationPRMstar::setAlpha, &DeformationPRMstar::getAlpha,
                       "0.:0.05:1.");
  declareParam<double>("risk_factor", this, &DeformationPRMstar::setRiskFactor,
                       &DeformationPRMstar::getRiskFactor, "0.:0.5:5.");
  declareParam<unsigned>("max_nearest_neighbors", this, &DeformationPRMstar::setMaxNearestNeighbors,
                         &DeformationPRMstar::getMaxNearestNeighbors, "0:1:100");
  declareParam<unsigned>("threads", this, &DeformationPRMstar::setThreads,
                         &DeformationPRMstar::getThreads, "0:1:64");
  declareParam<bool>("grow_until_timeout", this, &DeformationPRMstar::setGrowUntilTimeout,
                     &DeformationPRMstar::getGrowUntilTimeout, "0,1");
}

DeformationPRMstar::~DeformationPRMstar() { freeGraph(); }

void DeformationPRMstar::setup() {
  ob::Planner::setup();
  if (!nn_) {
    nn_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Vertex>(this));
    nn_->setDistanceFunction(
        [this](const Vertex a, const Vertex b) { return si_->distance(g_[a].state, g_[b].state); });
  }
  if (!sampler_) sampler_ = si_->allocValidStateSampler();
}

void DeformationPRMstar::freeGraph() {
  for (auto v : boost::make_iterator_range(boost::vertices(g_)))
    if (g_[v].state) si_->freeState(g_[v].state);
  g_.clear();
  pending_.clear();
  parent_.clear();
  byIndex_.clear();
  startM_.clear();
  goalM_.clear();
}

void DeformationPRMstar::clear() {
  ob::Planner::clear();
  freeGraph();
  if (nn_) nn_->clear();
  // The sampler is kept: clear() leaves the planner set up (Benchmark calls clear() between
  // runs and then solve() without setup()).
  costedWith_.reset();
  dobj_ = nullptr;
  adoptCosts_ = false;
  lastSolutionCost_ = std::numeric_limits<double>::infinity();
}

void DeformationPRMstar::setProblemDefinition(const ob::ProblemDefinitionPtr& pdef) {
  ob::Planner::setProblemDefinition(pdef);
  clearQuery();
}

void DeformationPRMstar::clearQuery() {
  // Not ob::Planner::clearQuery(): in OMPL 1.5 it calls clear(), dropping the roadmap.
  pis_.clear();
  if (pdef_) pis_.use(pdef_);
  lastSolutionCost_ = std::numeric_limits<double>::infinity();
  if (startM_.empty() && goalM_.empty()) return;
  pending_.erase(std::remove_if(pending_.begin(), pending_.end(),
                                [this](const Edge& e) {
                                  return g_[boost::source(e, g_)].query ||
                                         g_[boost::target(e, g_)].query;
                                }),
                 pending_.end());
  std::vector<Vertex> query = startM_;
  query.insert(query.end(), goalM_.begin(), goalM_.end());
  for (Vertex v : query) {
    if (nn_) nn_->remove(v);
    boost::clear_vertex(v, g_);
    si_->freeState(g_[v].state);
    boost::remove_vertex(v, g_);
  }
  startM_.clear();
  goalM_.clear();
  renumber();
}

void DeformationPRMstar::renumber() {
  std::size_t i = 0;
  byIndex_.clear();
  for (auto v : boost::make_iterator_range(boost::vertices(g_))) {
    g_[v].index = i++;
    byIndex_.push_back(v);
  }
  parent_.resize(i);
  std::iota(parent_.begin(), parent_.end(), std::size_t{0});
  for (auto e : boost::make_iterator_range(boost::edges(g_)))
    unite(g_[boost::source(e, g_)].index, g_[boost::target(e, g_)].index);
}

std::size_t DeformationPRMstar::findSet(std::size_t i) {
  while (parent_[i] != i) {
    parent_[i] = parent_[parent_[i]];
    i = parent_[i];
  }
  return i;
}

std::size_t DeformationPRMstar::componentOf(std::size_t i) const {
  while (parent_[i] != i) i = parent_[i];
  return i;
}

void DeformationPRMstar::unite(std::size_t a, std::size_t b) {
  a = findSet(a);
  b = findSet(b);
  if (a != b) parent_[std::max(a, b)] = std::min(a, b);
}

ob::OptimizationObjectivePtr DeformationPRMstar::objective() const {
  if (pdef_ && pdef_->hasOptimizationObjective()) return pdef_->getOptimizationObjective();
  return defaultObjective_;
}

namespace {
RoadmapFile::Object describe(const DeformationCostFunction& f) {
  RoadmapFile::Object o;
  o.name = f.name();
  o.radius = f.radius();
  o.dimension = f.dimension();
  const Eigen::Matrix3d r = f.pose().linear();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) o.pose.push_back(r(i, j));
  for (int i = 0; i < 3; ++i) o.pose.push_back(f.pose().translation()(i));
  return o;
}
}  // namespace

bool DeformationPRMstar::sameObjects(const DeformationCostObjective& d) const {
  if (d.objects().size() != loadedObjects_.size()) return false;
  for (std::size_t i = 0; i < loadedObjects_.size(); ++i) {
    const RoadmapFile::Object o = describe(*d.objects()[i]);
    const RoadmapFile::Object& l = loadedObjects_[i];
    if (o.name != l.name || o.radius != l.radius || o.dimension != l.dimension || o.pose != l.pose)
      return false;
  }
  return true;
}

bool DeformationPRMstar::syncObjective() {
  ob::OptimizationObjectivePtr opt = objective();
  if (opt == costedWith_) {
    recombine();
    return false;
  }
  auto* d = dynamic_cast<DeformationCostObjective*>(opt.get());
  if (d) {  // a new deformation objective takes the planner's alpha and risk if set
    if (alpha_ >= 0) d->setAlpha(alpha_);
    if (riskFactor_ >= 0) d->setRiskFactor(riskFactor_);
  }
  const bool kind = d != nullptr;
  bool adopt = adoptCosts_ && kind == costedDeformation_;
  if (adopt && d && !sameObjects(*d)) {
    OMPL_WARN("%s: the loaded roadmap was costed with other deformable objects or poses",
              getName().c_str());
    adopt = false;
  }
  adoptCosts_ = false;
  costedWith_ = opt;
  dobj_ = d;
  costedDeformation_ = kind;
  if (!adopt && boost::num_edges(g_) > 0) {
    OMPL_INFORM("%s: objective changed, re-costing %zu edges", getName().c_str(),
                boost::num_edges(g_));
    costAllEdges();
    return true;
  }
  recombine();
  return false;
}

double DeformationPRMstar::combined(const ArcCosts& c) const {
  if (!dobj_) return c.travel;
  const double k = dobj_->riskFactor();
  const double def = std::max(0.0, k > 0 ? c.mean + k * c.stddev : c.mean);
  return dobj_->combine(def, c.travel);
}

std::size_t DeformationPRMstar::direction(const Edge& e) const {
  // Out-edges of an undirected graph have the vertex they leave as source.
  return boost::source(e, g_) == g_[e].from ? 0 : 1;
}

DeformationPRMstar::Vertex DeformationPRMstar::otherEnd(const Edge& e) const {
  return boost::source(e, g_) == g_[e].from ? boost::target(e, g_) : boost::source(e, g_);
}

void DeformationPRMstar::recombine() {
  for (auto e : boost::make_iterator_range(boost::edges(g_)))
    if (g_[e].costed)
      for (ArcCosts& c : g_[e].dir) c.weight = combined(c);
}

void DeformationPRMstar::costEdges(const std::vector<Edge>& edges) {
  const auto t0 = std::chrono::steady_clock::now();
  const DeformationCostObjective* d = dobj_;
  const ob::OptimizationObjective* opt = costedWith_ ? costedWith_.get() : objective().get();
  const bool symmetric = !d && opt->isSymmetric();
  // Workers read states and const objective methods and write only their own edge's props;
  // one worker costs both directions of an edge, in a fixed order (bitwise deterministic).
  auto costOne = [&](const Edge& e) {
    EdgeProps& p = g_[e];
    const Vertex from = p.from;
    const Vertex to = otherEnd(e);
    const ob::State* a = g_[from].state;
    const ob::State* b = g_[to].state;
    ArcCosts& fwd = p.dir[0];
    ArcCosts& rev = p.dir[1];
    fwd.mean = fwd.stddev = rev.mean = rev.stddev = 0;
    if (d) {
      fwd.travel = rev.travel = d->travelCost(a, b);  // the distance is symmetric
      if (!d->objects().empty()) {
        const Eigen::Vector3d pa = d->geometry().position(a), pb = d->geometry().position(b);
        const auto f = d->deformationParts(pa, pb), r = d->deformationParts(pb, pa);  // directed
        fwd.mean = f.mean;
        fwd.stddev = f.stddev;
        rev.mean = r.mean;
        rev.stddev = r.stddev;
      }
    } else {
      fwd.travel = opt->motionCost(a, b).value();
      rev.travel = symmetric ? fwd.travel : opt->motionCost(b, a).value();
    }
  };
  unsigned workers = threads_ ? threads_ : std::max(1u, std::thread::hardware_concurrency());
  workers = static_cast<unsigned>(std::min<std::size_t>(workers, edges.size()));
  if (workers <= 1) {
    for (const Edge& e : edges) costOne(e);
  } else {
    std::atomic<std::size_t> next{0};
    std::exception_ptr error;
    std::mutex errorMutex;
    auto run = [&] {
      try {
        for (std::size_t i; (i = next.fetch_add(1)) < edges.size();) costOne(edges[i]);
      } catch (...) {
        std::lock_guard<std::mutex> lock(errorMutex);
        if (!error) error = std::current_exception();
        next = edges.size();
      }
    };
    std::vector<std::thread> pool;
    pool.reserve(workers);
    for (unsigned i = 0; i < workers; ++i) pool.emplace_back(run);
    for (auto& t : pool) t.join();
    if (error) std::rethrow_exception(error);
  }
  for (const Edge& e : edges) {
    g_[e].costed = true;
    for (ArcCosts& c : g_[e].dir) c.weight = combined(c);
  }
  edgeCostSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  edgeCostBatch_ = edges.size();
}

void DeformationPRMstar::costPendingEdges() {
  if (pending_.empty()) return;
  std::vector<Edge> batch;
  batch.swap(pending_);
  try {
    costEdges(batch);
  } catch (...) {  // keep them pending (a cost function threw)
    pending_.swap(batch);
    throw;
  }
}

DeformationPRMstar::Vertex DeformationPRMstar::addMilestone(ob::State* state, bool query) {
  std::size_t k = maxNearestNeighbors_;
  if (k == 0) {
    const double e = boost::math::constants::e<double>();
    const double n = static_cast<double>(nn_->size() + 1);
    k = static_cast<std::size_t>(
        std::ceil((e + e / static_cast<double>(si_->getStateDimension())) * std::log(n)));
  }
  const Vertex v = boost::add_vertex(g_);
  g_[v].state = state;
  g_[v].index = boost::num_vertices(g_) - 1;
  g_[v].query = query;
  parent_.push_back(g_[v].index);
  byIndex_.push_back(v);
  std::vector<Vertex> nbh;
  if (nn_->size() > 0 && k > 0) nn_->nearestK(v, k, nbh);
  for (Vertex n : nbh) {
    if (!si_->checkMotion(state, g_[n].state)) continue;
    // Both directions are costed, so the orientation (new milestone -> neighbour) is a label.
    const Edge e = boost::add_edge(v, n, g_).first;
    g_[e].from = v;
    pending_.push_back(e);
    unite(g_[v].index, g_[n].index);
  }
  nn_->add(v);
  return v;
}

bool DeformationPRMstar::sampleMilestone() {
  ob::State* s = si_->allocState();
  if (!sampler_->sample(s)) {
    si_->freeState(s);
    return false;
  }
  addMilestone(s, false);
  return true;
}

void DeformationPRMstar::growRoadmap(unsigned milestones) {
  if (!setup_) setup();
  syncObjective();
  const std::size_t maxFailures = 100 + 10 * static_cast<std::size_t>(milestones);
  std::size_t failures = 0;
  for (unsigned added = 0; added < milestones;) {
    if (sampleMilestone()) {
      ++added;
    } else if (++failures > maxFailures) {
      costPendingEdges();
      throw PlanningError("DeformationPRMstar::growRoadmap: no valid state found in " +
                          std::to_string(failures) + " sampling rounds (added " +
                          std::to_string(added) + " of " + std::to_string(milestones) +
                          " milestones)");
    }
  }
  costPendingEdges();
}

void DeformationPRMstar::constructRoadmap(const ob::PlannerTerminationCondition& ptc) {
  if (!setup_) setup();
  syncObjective();
  while (!ptc) sampleMilestone();
  costPendingEdges();
}

bool DeformationPRMstar::connected() {
  for (Vertex s : startM_)
    for (Vertex g : goalM_)
      if (findSet(g_[s].index) == findSet(g_[g].index)) return true;
  return false;
}

bool DeformationPRMstar::search(std::vector<Vertex>& path, double& cost) {
  // Plain A* over the out-edges: boost::astar_search (its relax()) also relaxes an undirected
  // edge backwards with the forward weight, which is wrong for direction-dependent costs.
  const std::size_t n = boost::num_vertices(g_);
  const double inf = std::numeric_limits<double>::infinity();
  const ob::OptimizationObjective* opt = costedWith_.get();
  std::vector<char> isGoal(n, 0), closed(n, 0);
  for (Vertex g : goalM_) isGoal[g_[g].index] = 1;
  std::vector<double> dist(n, inf), h(n, -1);
  std::vector<std::size_t> pred(n, n);
  auto heuristic = [&](std::size_t i) {
    if (h[i] < 0) {
      double best = inf;
      for (Vertex g : goalM_)
        best = std::min(best, opt->motionCostHeuristic(g_[byIndex_[i]].state, g_[g].state).value());
      h[i] = best;
    }
    return h[i];
  };
  using Item = std::pair<double, std::size_t>;  // (f = g + h, index); ties by index
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  for (Vertex s : startM_) {
    const std::size_t i = g_[s].index;
    bool reachable = false;
    for (Vertex g : goalM_) reachable = reachable || findSet(i) == findSet(g_[g].index);
    if (!reachable || dist[i] == 0) continue;
    dist[i] = 0;
    pred[i] = i;
    open.push({heuristic(i), i});
  }
  while (!open.empty()) {
    const auto [f, i] = open.top();
    open.pop();
    if (closed[i] || f != dist[i] + h[i]) continue;  // stale entry
    if (isGoal[i]) {
      cost = dist[i];
      path.clear();
      for (std::size_t x = i;; x = pred[x]) {
        path.push_back(byIndex_[x]);
        if (pred[x] == x) break;
      }
      std::reverse(path.begin(), path.end());
      return true;
    }
    closed[i] = 1;
    for (auto e : boost::make_iterator_range(boost::out_edges(byIndex_[i], g_))) {
      const double w = arc(e).weight;  // the direction i -> j
      if (w < 0) throw boost::negative_edge();
      const std::size_t j = g_[boost::target(e, g_)].index;
      const double d = dist[i] + w;
      if (d < dist[j]) {  // reopens j if closed (heuristics need not be consistent)
        dist[j] = d;
        pred[j] = i;
        closed[j] = 0;
        open.push({d + heuristic(j), j});
      }
    }
  }
  cost = inf;
  return false;
}

ob::PlannerStatus DeformationPRMstar::solve(const ob::PlannerTerminationCondition& ptc) {
  if (!setup_) setup();
  checkValidity();
  auto* goal = dynamic_cast<ob::GoalSampleableRegion*>(pdef_->getGoal().get());
  if (!goal) {
    OMPL_ERROR("%s: unknown goal type (a GoalSampleableRegion is required)", getName().c_str());
    return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
  }
  syncObjective();
  costPendingEdges();

  while (const ob::State* st = pis_.nextStart())
    startM_.push_back(addMilestone(si_->cloneState(st), true));
  if (startM_.empty()) {
    OMPL_ERROR("%s: no valid start state", getName().c_str());
    return ob::PlannerStatus::INVALID_START;
  }
  auto addGoal = [&](const ob::State* st) {
    if (st) goalM_.push_back(addMilestone(si_->cloneState(st), true));
    return st != nullptr;
  };
  if (goalM_.empty()) addGoal(pis_.nextGoal(ptc));
  while (goalM_.size() < kInitialGoals && pis_.haveMoreGoalStates() && addGoal(pis_.nextGoal())) {
  }
  if (goalM_.empty()) {
    OMPL_ERROR("%s: no valid goal state", getName().c_str());
    return ob::PlannerStatus::INVALID_GOAL;
  }

  std::size_t iterations = 0;
  while (growUntilTimeout_ ? !ptc : !connected()) {
    if (ptc) {
      costPendingEdges();  // keep the grown roadmap fully costed
      OMPL_INFORM("%s: start and goal not connected (%zu milestones, %zu edges)", getName().c_str(),
                  milestoneCount(), edgeCount());
      return ob::PlannerStatus::TIMEOUT;
    }
    sampleMilestone();
    if (++iterations % kGoalPeriod == 0 && pis_.haveMoreGoalStates()) addGoal(pis_.nextGoal());
  }
  costPendingEdges();
  if (!connected()) {  // only with grow_until_timeout
    OMPL_INFORM("%s: start and goal not connected (%zu milestones, %zu edges)", getName().c_str(),
                milestoneCount(), edgeCount());
    return ob::PlannerStatus::TIMEOUT;
  }

  std::vector<Vertex> vertices;
  double cost = 0;
  try {
    if (!search(vertices, cost)) {  // cannot happen: connected() said a start reaches a goal
      OMPL_ERROR("%s: A* found no path between connected milestones", getName().c_str());
      return ob::PlannerStatus::CRASH;
    }
  } catch (const boost::negative_edge&) {
    OMPL_ERROR("%s: negative edge weight; the objective's motion costs must be >= 0",
               getName().c_str());
    return ob::PlannerStatus::CRASH;
  }
  auto path = std::make_shared<og::PathGeometric>(si_);
  for (Vertex v : vertices) path->append(g_[v].state);
  lastSolutionCost_ = cost;
  ob::PlannerSolution psol(path);
  psol.setPlannerName(getName());
  psol.setOptimized(costedWith_, ob::Cost(cost), costedWith_->isSatisfied(ob::Cost(cost)));
  pdef_->addSolutionPath(psol);
  return ob::PlannerStatus::EXACT_SOLUTION;
}

void DeformationPRMstar::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  std::vector<unsigned> id(boost::num_vertices(g_));
  std::vector<char> start(id.size(), 0), goal(id.size(), 0);
  for (Vertex v : startM_) start[g_[v].index] = 1;
  for (Vertex v : goalM_) goal[g_[v].index] = 1;
  for (auto v : boost::make_iterator_range(boost::vertices(g_))) {
    const std::size_t i = g_[v].index;
    const ob::PlannerDataVertex pv(g_[v].state, static_cast<int>(componentOf(i)));
    id[i] = start[i]  ? data.addStartVertex(pv)
            : goal[i] ? data.addGoalVertex(pv)
                      : data.addVertex(pv);
  }
  for (auto e : boost::make_iterator_range(boost::edges(g_))) {
    const std::size_t d = direction(e);  // the arc source -> target is dir[d]
    const unsigned a = id[g_[boost::source(e, g_)].index], b = id[g_[boost::target(e, g_)].index];
    data.addEdge(a, b, ob::PlannerDataEdge(), ob::Cost(g_[e].dir[d].weight));
    data.addEdge(b, a, ob::PlannerDataEdge(), ob::Cost(g_[e].dir[1 - d].weight));
  }
}

void DeformationPRMstar::setAlpha(double alpha) {
  if (!(alpha >= 0 && alpha <= 1))
    throw std::invalid_argument("DeformationPRMstar: alpha must be in [0, 1], got " +
                                std::to_string(alpha));
  alpha_ = alpha;
  if (auto* d = dynamic_cast<DeformationCostObjective*>(objective().get())) d->setAlpha(alpha);
  if (dobj_) recombine();
}

double DeformationPRMstar::getAlpha() const {
  if (auto* d = dynamic_cast<DeformationCostObjective*>(objective().get())) return d->alpha();
  return alpha_ >= 0 ? alpha_ : 0.5;
}

void DeformationPRMstar::setRiskFactor(double k) {
  if (!(k >= 0))
    throw std::invalid_argument("DeformationPRMstar: risk factor must be >= 0, got " +
                                std::to_string(k));
  riskFactor_ = k;
  if (auto* d = dynamic_cast<DeformationCostObjective*>(objective().get())) d->setRiskFactor(k);
  if (dobj_) recombine();
}

double DeformationPRMstar::getRiskFactor() const {
  if (auto* d = dynamic_cast<DeformationCostObjective*>(objective().get())) return d->riskFactor();
  return riskFactor_ >= 0 ? riskFactor_ : 0.0;
}

std::size_t DeformationPRMstar::objectMoved(std::size_t objectIndex,
                                            const Eigen::Isometry3d& oldPose) {
  syncObjective();
  costPendingEdges();
  if (!dobj_)
    throw PlanningError(
        "DeformationPRMstar::objectMoved: the objective is not a DeformationCostObjective");
  if (objectIndex >= dobj_->objects().size())
    throw PlanningError("DeformationPRMstar::objectMoved: object index " +
                        std::to_string(objectIndex) + " out of range (the objective has " +
                        std::to_string(dobj_->objects().size()) + " objects)");
  DeformationCostFunction& object = *dobj_->objects()[objectIndex];
  const Eigen::Isometry3d newPose = object.pose();
  std::vector<Edge> all;
  all.reserve(boost::num_edges(g_));
  for (auto e : boost::make_iterator_range(boost::edges(g_))) all.push_back(e);
  std::vector<char> touched(all.size(), 0);
  auto mark = [&] {
    for (std::size_t i = 0; i < all.size(); ++i)
      if (!touched[i] && dobj_->affects(objectIndex, g_[boost::source(all[i], g_)].state,
                                        g_[boost::target(all[i], g_)].state))
        touched[i] = 1;
  };
  object.setPose(oldPose);
  mark();
  object.setPose(newPose);
  mark();
  std::vector<Edge> batch;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (touched[i]) batch.push_back(all[i]);
  costEdges(batch);
  return batch.size();
}

std::size_t DeformationPRMstar::recostAllEdges() {
  if (!setup_) setup();
  if (!syncObjective()) costAllEdges();
  return boost::num_edges(g_);
}

void DeformationPRMstar::costAllEdges() {
  pending_.clear();
  std::vector<Edge> all;
  all.reserve(boost::num_edges(g_));
  for (auto e : boost::make_iterator_range(boost::edges(g_))) all.push_back(e);
  costEdges(all);
}

void DeformationPRMstar::saveRoadmap(const std::string& path) {
  if (!setup_) setup();
  syncObjective();
  costPendingEdges();
  const ob::StateSpacePtr& space = si_->getStateSpace();
  RoadmapFile f;
  f.spaceName = space->getName();
  f.dimension = space->getDimension();
  f.realsPerState = space->getValueLocations().size();
  f.deformationCosts = costedDeformation_;
  if (dobj_)
    for (const auto& o : dobj_->objects()) f.objects.push_back(describe(*o));
  std::vector<std::size_t> fileIndex(boost::num_vertices(g_), 0);
  for (auto v : boost::make_iterator_range(boost::vertices(g_))) {
    if (g_[v].query) continue;
    fileIndex[g_[v].index] = f.vertices.size();
    std::vector<double> reals;
    space->copyToReals(reals, g_[v].state);
    f.vertices.push_back(std::move(reals));
  }
  for (auto e : boost::make_iterator_range(boost::edges(g_))) {
    const EdgeProps& p = g_[e];
    const Vertex to = otherEnd(e);
    const auto& a = g_[p.from];
    const auto& b = g_[to];
    if (a.query || b.query) continue;
    RoadmapFile::Edge fe;
    fe.u = fileIndex[a.index];
    fe.v = fileIndex[b.index];
    fe.travel = p.dir[0].travel;
    fe.mean = p.dir[0].mean;
    fe.stddev = p.dir[0].stddev;
    fe.travelReverse = p.dir[1].travel;
    fe.meanReverse = p.dir[1].mean;
    fe.stddevReverse = p.dir[1].stddev;
    f.edges.push_back(fe);
  }
  f.write(path);
}

void DeformationPRMstar::loadRoadmap(const std::string& path) {
  if (!setup_) setup();
  RoadmapFile f = RoadmapFile::read(path);
  const ob::StateSpacePtr& space = si_->getStateSpace();
  const std::size_t reals = space->getValueLocations().size();
  if (f.spaceName != space->getName() || f.dimension != space->getDimension() ||
      f.realsPerState != reals)
    throw PlanningError(path + ": roadmap of state space '" + f.spaceName + "' (dimension " +
                        std::to_string(f.dimension) + ", " + std::to_string(f.realsPerState) +
                        " reals per state), but the planner's space is '" + space->getName() +
                        "' (dimension " + std::to_string(space->getDimension()) + ", " +
                        std::to_string(reals) + " reals per state)");
  // Replace the graph only now that the file is known to be good.
  pis_.clear();
  if (pdef_) pis_.use(pdef_);
  freeGraph();
  nn_->clear();
  std::vector<Vertex> vs;
  vs.reserve(f.vertices.size());
  for (const auto& r : f.vertices) {
    ob::State* s = si_->allocState();
    space->copyFromReals(s, r);
    const Vertex v = boost::add_vertex(g_);
    g_[v].state = s;
    vs.push_back(v);
  }
  for (const auto& e : f.edges) {
    const Edge ed = boost::add_edge(vs[e.u], vs[e.v], g_).first;
    EdgeProps& p = g_[ed];
    p.from = vs[e.u];
    p.dir[0].travel = e.travel;
    p.dir[0].mean = e.mean;
    p.dir[0].stddev = e.stddev;
    p.dir[1].travel = e.travelReverse;
    p.dir[1].mean = e.meanReverse;
    p.dir[1].stddev = e.stddevReverse;
    p.costed = true;
  }
  nn_->add(vs);
  renumber();
  costedWith_.reset();
  dobj_ = nullptr;
  costedDeformation_ = f.deformationCosts;
  loadedObjects_ = std::move(f.objects);
  adoptCosts_ = true;
  lastSolutionCost_ = std::numeric_limits<double>::infinity();
  if (pdef_ && pdef_->hasOptimizationObjective()) syncObjective();
}

std::size_t DeformationPRMstar::edgeCount() const { return boost::num_edges(g_); }

std::size_t DeformationPRMstar::milestoneCount() const { return boost::num_vertices(g_); }

const ob::State* DeformationPRMstar::milestoneState(std::size_t i) const {
  if (i < byIndex_.size()) return g_[byIndex_[i]].state;
  throw PlanningError("DeformationPRMstar::milestoneState: index " + std::to_string(i) +
                      " out of range (" + std::to_string(milestoneCount()) + " milestones)");
}

std::vector<DeformationPRMstar::EdgeCosts> DeformationPRMstar::edgeCosts() const {
  std::vector<EdgeCosts> out;
  out.reserve(boost::num_edges(g_));
  const double k = dobj_ ? dobj_->riskFactor() : 0.0;
  auto deformation = [&](const ArcCosts& a) {
    return dobj_ ? std::max(0.0, k > 0 ? a.mean + k * a.stddev : a.mean) : 0.0;
  };
  for (auto e : boost::make_iterator_range(boost::edges(g_))) {
    const EdgeProps& p = g_[e];
    const Vertex to = otherEnd(e);
    EdgeCosts c;
    c.u = g_[p.from].index;
    c.v = g_[to].index;
    c.travel = p.dir[0].travel;
    c.deformationMean = p.dir[0].mean;
    c.deformationStddev = p.dir[0].stddev;
    c.deformation = deformation(p.dir[0]);
    c.weight = p.dir[0].weight;
    c.travelReverse = p.dir[1].travel;
    c.deformationMeanReverse = p.dir[1].mean;
    c.deformationStddevReverse = p.dir[1].stddev;
    c.deformationReverse = deformation(p.dir[1]);
    c.weightReverse = p.dir[1].weight;
    out.push_back(c);
  }
  return out;
}

}  // namespace ompl_deform::planning
