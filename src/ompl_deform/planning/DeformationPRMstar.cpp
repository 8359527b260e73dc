#include "ompl_deform/planning/DeformationPRMstar.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/config/SelfConfig.h>

#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <stdexcept>

#include "ompl_deform/planning/ParallelFor.h"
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
// Milestones grown between two searches: at least kMinBatch, else a tenth of the roadmap,
// so that searching costs a bounded share of the time.
constexpr std::size_t kMinBatch = 16;

const ob::PlannerTerminationCondition& never() {
  static const ob::PlannerTerminationCondition p = ob::plannerNonTerminatingCondition();
  return p;
}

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

bool samePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return a.matrix() == b.matrix();
}

}  // namespace

DeformationPRMstar::DeformationPRMstar(const ob::SpaceInformationPtr& si)
    : ob::Planner(si, "DeformationPRMstar"),
      defaultObjective_(std::make_shared<ob::PathLengthOptimizationObjective>(si)),
      bestCost_(std::numeric_limits<double>::infinity()),
      bestCostProgress_(std::numeric_limits<double>::infinity()) {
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
  addPlannerProgressProperty("iterations INTEGER",
                             [this] { return std::to_string(iterations_.load()); });
  addPlannerProgressProperty("best cost REAL",
                             [this] { return std::to_string(bestCostProgress_.load()); });
}

DeformationPRMstar::~DeformationPRMstar() { freeGraph(); }

void DeformationPRMstar::setup() {
  ob::Planner::setup();
  if (!nn_) {
    nn_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<std::size_t>(this));
    nn_->setDistanceFunction([this](std::size_t a, std::size_t b) {
      return si_->distance(milestones_[a].state, milestones_[b].state);
    });
  }
  if (!sampler_) sampler_ = si_->allocValidStateSampler();
}

// The setters behind declareParam throw std::invalid_argument: OMPL's setParam reports that as
// a refused value instead of letting it escape.
void DeformationPRMstar::setThreads(unsigned n) {
  if (n > kMaxThreads)
    throw std::invalid_argument("DeformationPRMstar: threads must be in [0, " +
                                std::to_string(kMaxThreads) + "], got " + std::to_string(n));
  threads_ = n;
}

void DeformationPRMstar::freeGraph() {
  for (Milestone& m : milestones_)
    if (m.state) si_->freeState(m.state);
  milestones_.clear();
  edges_.clear();
  pending_.clear();
  parent_.clear();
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
  key_ = CostKey();
  adoptCosts_ = false;
  bestCost_ = ob::Cost(std::numeric_limits<double>::infinity());
  bestCostProgress_ = bestCost_.value();
  solvedPdef_ = nullptr;
  iterations_ = 0;
}

void DeformationPRMstar::setProblemDefinition(const ob::ProblemDefinitionPtr& pdef) {
  ob::Planner::setProblemDefinition(pdef);
  clearQuery();
}

void DeformationPRMstar::clearQuery() {
  // Not ob::Planner::clearQuery(): in OMPL 1.5 it calls clear(), dropping the roadmap.
  pis_.clear();
  if (pdef_) pis_.use(pdef_);
  // The problem definition's solutions stay; solve() removes them if they were ranked under
  // other parameters (solvedPdef_ and solvedKey_ are kept for that).
  bestCost_ = ob::Cost(std::numeric_limits<double>::infinity());
  bestCostProgress_ = bestCost_.value();
  if (startM_.empty() && goalM_.empty()) return;
  bool removed = true;
  for (std::size_t v : startM_) removed = nn_->remove(v) && removed;
  for (std::size_t v : goalM_) removed = nn_->remove(v) && removed;
  startM_.clear();
  goalM_.clear();
  compact();
  // A state the distance cannot place (e.g. NaN) may stay in the structure; rebuild it then.
  if (!removed || nn_->size() != milestones_.size()) rebuildNearestNeighbors();
}

void DeformationPRMstar::rebuildNearestNeighbors() {
  nn_->clear();
  std::vector<std::size_t> all(milestones_.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  nn_->add(all);
}

void DeformationPRMstar::compact() {
  // Drops query milestones and their edges; the others keep their relative order.
  const std::size_t none = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> newIndex(milestones_.size(), none);
  std::size_t n = 0;
  for (std::size_t i = 0; i < milestones_.size(); ++i) {
    if (milestones_[i].query) {
      si_->freeState(milestones_[i].state);
      continue;
    }
    newIndex[i] = n;
    if (n != i) milestones_[n] = std::move(milestones_[i]);
    milestones_[n].edges.clear();
    ++n;
  }
  milestones_.resize(n);
  std::vector<std::size_t> newEdge(edges_.size(), none);
  std::size_t m = 0;
  for (std::size_t k = 0; k < edges_.size(); ++k) {
    EdgeRecord e = edges_[k];
    if (newIndex[e.from] == none || newIndex[e.to] == none) continue;
    e.from = newIndex[e.from];
    e.to = newIndex[e.to];
    newEdge[k] = m;
    edges_[m] = e;
    milestones_[e.from].edges.push_back(m);
    milestones_[e.to].edges.push_back(m);
    ++m;
  }
  edges_.resize(m);
  std::vector<std::size_t> pending;
  for (std::size_t k : pending_)
    if (newEdge[k] != none) pending.push_back(newEdge[k]);
  pending_.swap(pending);
  // The nearest-neighbor structure stores indices: renumber by rebuilding it only if some
  // survivor moved.
  bool moved = false;
  for (std::size_t i = 0; i < newIndex.size() && !moved; ++i)
    moved = newIndex[i] != none && newIndex[i] != i;
  if (moved) rebuildNearestNeighbors();
  parent_.resize(n);
  std::iota(parent_.begin(), parent_.end(), std::size_t{0});
  for (const EdgeRecord& e : edges_) unite(e.from, e.to);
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

DeformationPRMstar::CostKey DeformationPRMstar::currentKey() const {
  CostKey k;
  k.objective = costedWith_.get();
  if (dobj_) {
    for (std::size_t i = 0; i < dobj_->objects().size(); ++i) {
      k.weights.push_back(dobj_->objectWeight(i));
      k.poses.push_back(dobj_->objects()[i]->pose());
    }
    k.alpha = dobj_->alpha();
    k.risk = dobj_->riskFactor();
    k.pieces = dobj_->edgePieces();
  }
  return k;
}

bool DeformationPRMstar::CostKey::operator==(const CostKey& o) const {
  return objective == o.objective && weights == o.weights && alpha == o.alpha && risk == o.risk &&
         pieces == o.pieces &&
         std::equal(poses.begin(), poses.end(), o.poses.begin(), o.poses.end(), samePose);
}

void DeformationPRMstar::markAllUncosted() {
  pending_.clear();
  for (std::size_t k = 0; k < edges_.size(); ++k) {
    edges_[k].costed = false;
    pending_.push_back(k);
  }
}

void DeformationPRMstar::markUncosted(const std::vector<std::size_t>& edges) {
  for (std::size_t k : edges)
    if (edges_[k].costed) {
      edges_[k].costed = false;
      pending_.push_back(k);
    }
}

std::vector<std::size_t> DeformationPRMstar::edgesAffectedBy(std::size_t object,
                                                             const Eigen::Isometry3d& a,
                                                             const Eigen::Isometry3d& b) const {
  // Edges whose segment may touch the object at pose a or at pose b.
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < edges_.size(); ++k) {
    const ob::State* p = milestones_[edges_[k].from].state;
    const ob::State* q = milestones_[edges_[k].to].state;
    if (dobj_->affectsAt(object, a, p, q) || dobj_->affectsAt(object, b, p, q)) out.push_back(k);
  }
  return out;
}

void DeformationPRMstar::syncObjective() {
  ob::OptimizationObjectivePtr opt = objective();
  if (opt != costedWith_) {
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
    if (!adopt && !edges_.empty()) {
      OMPL_INFORM("%s: objective changed, re-costing %zu edges", getName().c_str(), edges_.size());
      markAllUncosted();
    }
    key_ = currentKey();
    recombine();
    return;
  }
  const CostKey now = currentKey();
  if (dobj_) {
    if (now.weights != key_.weights || now.pieces != key_.pieces) {
      markAllUncosted();
    } else {
      for (std::size_t i = 0; i < now.poses.size(); ++i)
        if (!samePose(now.poses[i], key_.poses[i]))
          markUncosted(edgesAffectedBy(i, key_.poses[i], now.poses[i]));
    }
    const bool reweigh = now.alpha != key_.alpha || now.risk != key_.risk;
    key_ = now;
    if (reweigh) recombine();
  }
  key_ = now;
}

double DeformationPRMstar::combined(const ArcCosts& c) const {
  if (!dobj_) return c.travel;
  return dobj_->combine(
      DeformationCostObjective::riskAdjusted(c.mean, c.stddev, dobj_->riskFactor()), c.travel);
}

void DeformationPRMstar::recombine() {
  for (EdgeRecord& e : edges_)
    if (e.costed)
      for (ArcCosts& c : e.dir) c.weight = combined(c);
}

void DeformationPRMstar::costEdge(EdgeRecord& e) const {
  // Called from workers: reads states and const objective methods, writes only e.
  const ob::State* a = milestones_[e.from].state;
  const ob::State* b = milestones_[e.to].state;
  ArcCosts& fwd = e.dir[0];
  ArcCosts& rev = e.dir[1];
  fwd.mean = fwd.stddev = rev.mean = rev.stddev = 0;
  if (dobj_) {
    fwd.travel = rev.travel = dobj_->travelCost(a, b);  // the distance is symmetric
    if (!dobj_->objects().empty()) {
      DeformationCostObjective::DeformationParts f, r;
      dobj_->edgeParts(a, b, f, r);
      fwd.mean = f.mean;
      fwd.stddev = f.stddev;
      rev.mean = r.mean;
      rev.stddev = r.stddev;
    }
  } else {
    const ob::OptimizationObjective& opt = *costedWith_;
    fwd.travel = opt.motionCost(a, b).value();
    rev.travel = opt.isSymmetric() ? fwd.travel : opt.motionCost(b, a).value();
  }
  fwd.weight = combined(fwd);
  rev.weight = combined(rev);
}

bool DeformationPRMstar::costPending(const ob::PlannerTerminationCondition& ptc) {
  if (pending_.empty()) return true;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::size_t> batch;
  batch.swap(pending_);
  std::size_t started = 0;
  try {
    started = parallelFor(
        batch.size(), threads_, [&](std::size_t i) { costEdge(edges_[batch[i]]); },
        [&] { return ptc(); });
  } catch (...) {  // a cost function threw: keep every edge of the batch pending
    pending_.swap(batch);
    throw;
  }
  for (std::size_t i = 0; i < started; ++i) edges_[batch[i]].costed = true;
  pending_.assign(batch.begin() + static_cast<std::ptrdiff_t>(started), batch.end());
  edgeCostSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return pending_.empty();
}

std::size_t DeformationPRMstar::addMilestone(ob::State* state, bool query,
                                             const ob::PlannerTerminationCondition* ptc) {
  std::size_t k = maxNearestNeighbors_;
  if (k == 0) {
    const double e = boost::math::constants::e<double>();
    const double n = static_cast<double>(nn_->size() + 1);
    k = static_cast<std::size_t>(
        std::ceil((e + e / static_cast<double>(si_->getStateDimension())) * std::log(n)));
  }
  const std::size_t v = milestones_.size();
  milestones_.push_back(Milestone{state, query, {}});
  parent_.push_back(v);
  std::vector<std::size_t> nbh;
  if (nn_->size() > 0 && k > 0) nn_->nearestK(v, k, nbh);
  for (std::size_t n : nbh) {
    if (ptc && (*ptc)()) break;  // a query milestone must not hold up the limit
    if (!si_->checkMotion(state, milestones_[n].state)) continue;
    const std::size_t id = edges_.size();
    edges_.push_back(EdgeRecord{v, n, {}, false});
    milestones_[v].edges.push_back(id);
    milestones_[n].edges.push_back(id);
    pending_.push_back(id);
    unite(v, n);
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

std::size_t DeformationPRMstar::grow(std::size_t milestones,
                                     const ob::PlannerTerminationCondition& ptc) {
  std::size_t added = 0;
  while (added < milestones && !ptc) {
    if (sampleMilestone()) ++added;
    const std::size_t it = ++iterations_;
    if (it % kGoalPeriod == 0 && pdef_ && pis_.haveMoreGoalStates())
      if (const ob::State* g = pis_.nextGoal())
        goalM_.push_back(addMilestone(si_->cloneState(g), true, &ptc));
  }
  return added;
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
      costPending(never());
      throw PlanningError("DeformationPRMstar::growRoadmap: no valid state found in " +
                          std::to_string(failures) + " sampling rounds (added " +
                          std::to_string(added) + " of " + std::to_string(milestones) +
                          " milestones)");
    }
  }
  costPending(never());
}

void DeformationPRMstar::constructRoadmap(const ob::PlannerTerminationCondition& ptc) {
  if (!setup_) setup();
  syncObjective();
  while (!ptc) sampleMilestone();
  costPending(never());
}

bool DeformationPRMstar::connected() {
  for (std::size_t s : startM_)
    for (std::size_t g : goalM_)
      if (findSet(s) == findSet(g)) return true;
  return false;
}

bool DeformationPRMstar::search(std::vector<std::size_t>& path, ob::Cost& cost) {
  // A* over the costed edges with the objective's own cost algebra. Each undirected edge is
  // charged in the direction it is traversed (boost::astar_search would relax an undirected
  // edge backwards with the forward weight).
  const ob::OptimizationObjective& opt = *costedWith_;
  const std::size_t n = milestones_.size();
  const ob::Cost inf = opt.infiniteCost();
  std::vector<char> isGoal(n, 0), hasH(n, 0);
  for (std::size_t g : goalM_) isGoal[g] = 1;
  std::vector<ob::Cost> dist(n, inf), h(n, opt.identityCost());
  std::vector<std::size_t> pred(n, n);
  auto heuristic = [&](std::size_t i) {
    if (!hasH[i]) {
      ob::Cost best = inf;
      for (std::size_t g : goalM_) {
        const ob::Cost c = opt.motionCostHeuristic(milestones_[i].state, milestones_[g].state);
        if (opt.isCostBetterThan(c, best)) best = c;
      }
      h[i] = isGoal[i] ? opt.identityCost() : best;
      hasH[i] = 1;
    }
    return h[i];
  };
  struct Item {
    ob::Cost f, g;
    std::size_t i;
  };
  auto worse = [&opt](const Item& a, const Item& b) {  // priority: best f first, then index
    if (opt.isCostBetterThan(b.f, a.f)) return true;
    if (opt.isCostBetterThan(a.f, b.f)) return false;
    return a.i > b.i;
  };
  std::priority_queue<Item, std::vector<Item>, decltype(worse)> open(worse);
  for (std::size_t s : startM_) {
    bool reachable = false;
    for (std::size_t g : goalM_) reachable = reachable || findSet(s) == findSet(g);
    if (!reachable || pred[s] == s) continue;
    dist[s] = opt.identityCost();
    pred[s] = s;
    open.push({opt.combineCosts(dist[s], heuristic(s)), dist[s], s});
  }
  while (!open.empty()) {
    const Item top = open.top();
    open.pop();
    const std::size_t i = top.i;
    if (top.g.value() != dist[i].value()) continue;  // stale entry
    if (isGoal[i]) {
      cost = dist[i];
      path.clear();
      for (std::size_t x = i;; x = pred[x]) {
        path.push_back(x);
        if (pred[x] == x) break;
      }
      std::reverse(path.begin(), path.end());
      return true;
    }
    for (std::size_t k : milestones_[i].edges) {
      const EdgeRecord& e = edges_[k];
      if (!e.costed) continue;
      const bool forward = e.from == i;
      const std::size_t j = forward ? e.to : e.from;
      const ob::Cost w(e.dir[forward ? 0 : 1].weight);
      const ob::Cost d = opt.combineCosts(dist[i], w);
      if (opt.isCostBetterThan(d, dist[i]) || std::isnan(w.value()))
        throw PlanningError(getName() + ": the objective's cost improves along an edge (" +
                            std::to_string(w.value()) +
                            "); motion costs must not make a path better, e.g. no negative "
                            "costs with an additive objective");
      if (opt.isCostBetterThan(d, dist[j])) {  // reopens j (heuristics need not be consistent)
        dist[j] = d;
        pred[j] = i;
        open.push({opt.combineCosts(d, heuristic(j)), d, j});
      }
    }
  }
  cost = inf;
  return false;
}

bool DeformationPRMstar::improveSolution() {
  // Searches the costed roadmap; adds the path to the problem definition if it beats the best.
  if (!connected()) return false;
  std::vector<std::size_t> vertices;
  ob::Cost cost;
  if (!search(vertices, cost)) return false;
  const ob::OptimizationObjective& opt = *costedWith_;
  if (!opt.isCostBetterThan(cost, bestCost_)) return false;
  auto path = std::make_shared<og::PathGeometric>(si_);
  for (std::size_t v : vertices) path->append(milestones_[v].state);
  bestCost_ = cost;
  bestCostProgress_ = cost.value();
  ob::PlannerSolution psol(path);
  psol.setPlannerName(getName());
  psol.setOptimized(costedWith_, cost, opt.isSatisfied(cost));
  pdef_->addSolutionPath(psol);
  return true;
}

bool DeformationPRMstar::queryMatchesProblem() const {
  for (std::size_t v : startM_) {
    bool found = false;
    for (unsigned i = 0; i < pdef_->getStartStateCount() && !found; ++i)
      found = si_->equalStates(milestones_[v].state, pdef_->getStartState(i));
    if (!found) return false;
  }
  const ob::Goal& goal = *pdef_->getGoal();
  for (std::size_t v : goalM_)
    if (!goal.isSatisfied(milestones_[v].state)) return false;
  return true;
}

ob::PlannerStatus DeformationPRMstar::solve(const ob::PlannerTerminationCondition& ptc) {
  if (!setup_) setup();
  checkValidity();
  auto* goal = dynamic_cast<ob::GoalSampleableRegion*>(pdef_->getGoal().get());
  if (!goal) {
    OMPL_ERROR("%s: unknown goal type (a GoalSampleableRegion is required)", getName().c_str());
    return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
  }
  // A query whose start or goal changed in the problem definition (SimpleSetup's
  // setStartAndGoalStates does not tell the planner) starts afresh.
  if (!queryMatchesProblem()) clearQuery();
  syncObjective();
  // Solutions ranked under other costs are stale: the problem definition would keep returning
  // them by their old cost.
  const CostKey key = currentKey();
  if (solvedPdef_ != pdef_.get() || !(key == solvedKey_)) {
    if (solvedPdef_ == pdef_.get()) pdef_->clearSolutionPaths();
    bestCost_ = costedWith_->infiniteCost();
    bestCostProgress_ = bestCost_.value();
  }
  solvedPdef_ = pdef_.get();
  solvedKey_ = key;

  while (const ob::State* st = pis_.nextStart())
    startM_.push_back(addMilestone(si_->cloneState(st), true, &ptc));
  if (startM_.empty()) {
    OMPL_ERROR("%s: no valid start state", getName().c_str());
    return ob::PlannerStatus::INVALID_START;
  }
  auto addGoal = [&](const ob::State* st) {
    if (st) goalM_.push_back(addMilestone(si_->cloneState(st), true, &ptc));
    return st != nullptr;
  };
  if (goalM_.empty()) addGoal(pis_.nextGoal(ptc));
  while (goalM_.size() < kInitialGoals && pis_.haveMoreGoalStates() && addGoal(pis_.nextGoal())) {
  }
  if (goalM_.empty()) {
    OMPL_ERROR("%s: no valid goal state", getName().c_str());
    return ob::PlannerStatus::INVALID_GOAL;
  }

  const ob::OptimizationObjective& opt = *costedWith_;
  try {
    for (;;) {
      costPending(ptc);
      improveSolution();
      if (opt.isCostBetterThan(bestCost_, opt.infiniteCost()) && opt.isSatisfied(bestCost_)) break;
      if (ptc) break;
      grow(std::max(kMinBatch, milestones_.size() / 10), ptc);
    }
  } catch (const PlanningError& e) {
    OMPL_ERROR("%s", e.what());
    return ob::PlannerStatus::CRASH;
  }
  if (opt.isCostBetterThan(bestCost_, opt.infiniteCost()) || pdef_->hasExactSolution())
    return ob::PlannerStatus::EXACT_SOLUTION;
  OMPL_INFORM("%s: start and goal not connected (%zu milestones, %zu edges)", getName().c_str(),
              milestoneCount(), edgeCount());
  return ob::PlannerStatus::TIMEOUT;
}

void DeformationPRMstar::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  std::vector<unsigned> id(milestones_.size());
  std::vector<char> start(id.size(), 0), goal(id.size(), 0);
  for (std::size_t v : startM_) start[v] = 1;
  for (std::size_t v : goalM_) goal[v] = 1;
  for (std::size_t i = 0; i < milestones_.size(); ++i) {
    const ob::PlannerDataVertex pv(milestones_[i].state, static_cast<int>(componentOf(i)));
    id[i] = start[i]  ? data.addStartVertex(pv)
            : goal[i] ? data.addGoalVertex(pv)
                      : data.addVertex(pv);
  }
  for (const EdgeRecord& e : edges_) {
    if (!e.costed) continue;
    data.addEdge(id[e.from], id[e.to], ob::PlannerDataEdge(), ob::Cost(e.dir[0].weight));
    data.addEdge(id[e.to], id[e.from], ob::PlannerDataEdge(), ob::Cost(e.dir[1].weight));
  }
  data.properties["milestone count INTEGER"] = std::to_string(milestones_.size());
  data.properties["edge count INTEGER"] = std::to_string(edges_.size());
}

void DeformationPRMstar::setAlpha(double alpha) {
  if (!(alpha >= 0 && alpha <= 1))
    throw std::invalid_argument("DeformationPRMstar: alpha must be in [0, 1], got " +
                                std::to_string(alpha));
  alpha_ = alpha;
  if (auto* d = dynamic_cast<DeformationCostObjective*>(objective().get())) d->setAlpha(alpha);
  if (dobj_) syncObjective();  // re-combine the cached costs now
}

double DeformationPRMstar::getAlpha() const {
  if (auto* d = dynamic_cast<DeformationCostObjective*>(objective().get())) return d->alpha();
  return alpha_ >= 0 ? alpha_ : 0.5;
}

void DeformationPRMstar::setRiskFactor(double k) {
  if (!(k >= 0) || !std::isfinite(k))
    throw std::invalid_argument("DeformationPRMstar: risk factor must be finite and >= 0, got " +
                                std::to_string(k));
  riskFactor_ = k;
  if (auto* d = dynamic_cast<DeformationCostObjective*>(objective().get())) d->setRiskFactor(k);
  if (dobj_) syncObjective();
}

double DeformationPRMstar::getRiskFactor() const {
  if (auto* d = dynamic_cast<DeformationCostObjective*>(objective().get())) return d->riskFactor();
  return riskFactor_ >= 0 ? riskFactor_ : 0.0;
}

std::size_t DeformationPRMstar::objectMoved(std::size_t objectIndex,
                                            const Eigen::Isometry3d& oldPose) {
  if (!setup_) setup();
  syncObjective();  // marks the edges touched by pose changes since the last costing
  if (!dobj_)
    throw PlanningError(
        "DeformationPRMstar::objectMoved: the objective is not a DeformationCostObjective");
  if (objectIndex >= dobj_->objects().size())
    throw PlanningError("DeformationPRMstar::objectMoved: object index " +
                        std::to_string(objectIndex) + " out of range (the objective has " +
                        std::to_string(dobj_->objects().size()) + " objects)");
  // Edges already marked by syncObjective() are not marked twice, so each is costed once.
  const Eigen::Isometry3d newPose = dobj_->objects()[objectIndex]->pose();
  const std::vector<std::size_t> batch = edgesAffectedBy(objectIndex, oldPose, newPose);
  markUncosted(batch);
  costPending(never());
  return batch.size();
}

std::size_t DeformationPRMstar::recostAllEdges() {
  if (!setup_) setup();
  syncObjective();
  markAllUncosted();
  costPending(never());
  return edges_.size();
}

void DeformationPRMstar::writeRoadmap(const std::string& path) {
  if (!setup_) setup();
  syncObjective();
  costPending(never());
  const ob::StateSpacePtr& space = si_->getStateSpace();
  RoadmapFile f;
  f.spaceName = space->getName();
  f.dimension = space->getDimension();
  f.realsPerState = space->getValueLocations().size();
  f.deformationCosts = costedDeformation_;
  if (dobj_)
    for (const auto& o : dobj_->objects()) f.objects.push_back(describe(*o));
  std::vector<std::size_t> fileIndex(milestones_.size(), 0);
  for (std::size_t i = 0; i < milestones_.size(); ++i) {
    if (milestones_[i].query) continue;
    fileIndex[i] = f.vertices.size();
    std::vector<double> reals;
    space->copyToReals(reals, milestones_[i].state);
    f.vertices.push_back(std::move(reals));
  }
  for (const EdgeRecord& e : edges_) {
    if (milestones_[e.from].query || milestones_[e.to].query) continue;
    RoadmapFile::Edge fe;
    fe.u = fileIndex[e.from];
    fe.v = fileIndex[e.to];
    fe.travel = e.dir[0].travel;
    fe.mean = e.dir[0].mean;
    fe.stddev = e.dir[0].stddev;
    fe.travelReverse = e.dir[1].travel;
    fe.meanReverse = e.dir[1].mean;
    fe.stddevReverse = e.dir[1].stddev;
    f.edges.push_back(fe);
  }
  f.write(path);
}

void DeformationPRMstar::readRoadmap(const std::string& path) {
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
  for (std::size_t i = 0; i < f.vertices.size(); ++i)
    for (double x : f.vertices[i])
      if (!std::isfinite(x))
        throw PlanningError(path + ": milestone " + std::to_string(i) +
                            " has a non-finite coordinate");
  // Re-validate against this planner's scene: milestones out of bounds or invalid, and edges
  // whose motion is invalid, are dropped (the file may come from another scene).
  std::vector<ob::State*> states(f.vertices.size(), nullptr);
  std::vector<char> keep(f.vertices.size(), 0);
  for (std::size_t i = 0; i < f.vertices.size(); ++i) {
    states[i] = si_->allocState();
    space->copyFromReals(states[i], f.vertices[i]);
  }
  parallelFor(states.size(), threads_, [&](std::size_t i) {
    keep[i] = space->satisfiesBounds(states[i]) && si_->isValid(states[i]);
  });
  std::vector<char> keepEdge(f.edges.size(), 0);
  parallelFor(f.edges.size(), threads_, [&](std::size_t k) {
    const auto& e = f.edges[k];
    keepEdge[k] = keep[e.u] && keep[e.v] && si_->checkMotion(states[e.u], states[e.v]);
  });
  // Replace the graph only now that the file is known to be good.
  pis_.clear();
  if (pdef_) pis_.use(pdef_);
  freeGraph();
  nn_->clear();
  const std::size_t none = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> index(states.size(), none);
  for (std::size_t i = 0; i < states.size(); ++i) {
    if (!keep[i]) {
      si_->freeState(states[i]);
      continue;
    }
    index[i] = milestones_.size();
    milestones_.push_back(Milestone{states[i], false, {}});
  }
  for (std::size_t k = 0; k < f.edges.size(); ++k) {
    if (!keepEdge[k]) continue;
    const auto& e = f.edges[k];
    EdgeRecord r;
    r.from = index[e.u];
    r.to = index[e.v];
    r.dir[0].travel = e.travel;
    r.dir[0].mean = e.mean;
    r.dir[0].stddev = e.stddev;
    r.dir[1].travel = e.travelReverse;
    r.dir[1].mean = e.meanReverse;
    r.dir[1].stddev = e.stddevReverse;
    r.costed = true;
    milestones_[r.from].edges.push_back(edges_.size());
    milestones_[r.to].edges.push_back(edges_.size());
    edges_.push_back(r);
  }
  rebuildNearestNeighbors();
  parent_.resize(milestones_.size());
  std::iota(parent_.begin(), parent_.end(), std::size_t{0});
  for (const EdgeRecord& e : edges_) unite(e.from, e.to);
  lastLoadDropped_ = {f.vertices.size() - milestones_.size(), f.edges.size() - edges_.size()};
  if (lastLoadDropped_.first > 0 || lastLoadDropped_.second > 0)
    OMPL_WARN(
        "%s: %s: dropped %zu of %zu milestones and %zu of %zu edges that are invalid in "
        "this scene",
        getName().c_str(), path.c_str(), lastLoadDropped_.first, f.vertices.size(),
        lastLoadDropped_.second, f.edges.size());
  costedWith_.reset();
  dobj_ = nullptr;
  key_ = CostKey();
  costedDeformation_ = f.deformationCosts;
  loadedObjects_ = std::move(f.objects);
  adoptCosts_ = true;
  bestCost_ = ob::Cost(std::numeric_limits<double>::infinity());
  bestCostProgress_ = bestCost_.value();
  solvedPdef_ = nullptr;
  if (pdef_ && pdef_->hasOptimizationObjective()) {
    syncObjective();
    costPending(never());
  }
}

std::size_t DeformationPRMstar::edgeCount() const { return edges_.size(); }

std::size_t DeformationPRMstar::milestoneCount() const { return milestones_.size(); }

const ob::State* DeformationPRMstar::milestoneState(std::size_t i) const {
  if (i < milestones_.size()) return milestones_[i].state;
  throw PlanningError("DeformationPRMstar::milestoneState: index " + std::to_string(i) +
                      " out of range (" + std::to_string(milestoneCount()) + " milestones)");
}

std::vector<DeformationPRMstar::EdgeCosts> DeformationPRMstar::edgeCosts() const {
  std::vector<EdgeCosts> out;
  out.reserve(edges_.size());
  const double k = dobj_ ? dobj_->riskFactor() : 0.0;
  auto deformation = [&](const ArcCosts& a) {
    return dobj_ ? DeformationCostObjective::riskAdjusted(a.mean, a.stddev, k) : 0.0;
  };
  for (const EdgeRecord& e : edges_) {
    EdgeCosts c;
    c.u = e.from;
    c.v = e.to;
    c.costed = e.costed;
    c.travel = e.dir[0].travel;
    c.deformationMean = e.dir[0].mean;
    c.deformationStddev = e.dir[0].stddev;
    c.deformation = deformation(e.dir[0]);
    c.weight = e.dir[0].weight;
    c.travelReverse = e.dir[1].travel;
    c.deformationMeanReverse = e.dir[1].mean;
    c.deformationStddevReverse = e.dir[1].stddev;
    c.deformationReverse = deformation(e.dir[1]);
    c.weightReverse = e.dir[1].weight;
    out.push_back(c);
  }
  return out;
}

}  // namespace ompl_deform::planning
