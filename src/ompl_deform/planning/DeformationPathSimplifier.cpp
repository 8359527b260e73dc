#include "ompl_deform/planning/DeformationPathSimplifier.h"
#include "ompl_deform/planning/PlanningError.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_deform::planning {

namespace {
// A change must gain more than this fraction of the stretch's cost: floating-point noise in
// re-evaluated costs must not count as an improvement.
constexpr double kRelativeGain = 1e-9;
}  // namespace

DeformationPathSimplifier::DeformationPathSimplifier(ob::SpaceInformationPtr si,
                                                     ob::OptimizationObjectivePtr objective)
    : si_(std::move(si)), objective_(std::move(objective)) {
  if (!si_ || !objective_)
    throw PlanningError("DeformationPathSimplifier: null space information or objective");
}

bool DeformationPathSimplifier::better(ob::Cost a, ob::Cost b) const {
  if (!objective_->isCostBetterThan(a, b)) return false;
  const double margin = kRelativeGain * std::max(std::abs(a.value()), std::abs(b.value()));
  return std::abs(a.value() - b.value()) > margin || !std::isfinite(b.value());
}

std::vector<ob::Cost> DeformationPathSimplifier::motionCosts(const og::PathGeometric& path) const {
  std::vector<ob::Cost> c;
  for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    c.push_back(objective_->motionCost(path.getState(i), path.getState(i + 1)));
  return c;
}

ob::Cost DeformationPathSimplifier::combined(const std::vector<ob::Cost>& costs, std::size_t from,
                                             std::size_t to) const {
  ob::Cost sum = objective_->identityCost();
  for (std::size_t i = from; i < to; ++i) sum = objective_->combineCosts(sum, costs[i]);
  return sum;
}

ob::Cost DeformationPathSimplifier::cost(const og::PathGeometric& path) const {
  return path.cost(objective_);
}

bool DeformationPathSimplifier::reduceVertices(og::PathGeometric& path, unsigned maxSteps,
                                               unsigned maxEmptySteps) {
  std::vector<ob::State*>& s = path.getStates();
  if (s.size() < 3) return false;
  if (maxSteps == 0) maxSteps = static_cast<unsigned>(s.size());
  if (maxEmptySteps == 0) maxEmptySteps = static_cast<unsigned>(s.size());
  std::vector<ob::Cost> seg = motionCosts(path);
  bool changed = false;
  for (unsigned step = 0, empty = 0; step < maxSteps && empty < maxEmptySteps && s.size() >= 3;
       ++step) {
    const int n = static_cast<int>(s.size());
    int i = rng_.uniformInt(0, n - 1), j = rng_.uniformInt(0, n - 1);
    if (i > j) std::swap(i, j);
    if (j - i < 2) {
      ++empty;
      continue;
    }
    const ob::Cost direct = objective_->motionCost(s[i], s[j]);
    if (!better(direct, combined(seg, i, j)) || !si_->checkMotion(s[i], s[j])) {
      ++empty;
      continue;
    }
    for (int k = i + 1; k < j; ++k) si_->freeState(s[k]);
    s.erase(s.begin() + i + 1, s.begin() + j);
    seg.erase(seg.begin() + i + 1, seg.begin() + j);
    seg[i] = direct;
    changed = true;
    empty = 0;
  }
  return changed;
}

bool DeformationPathSimplifier::shortcutPath(og::PathGeometric& path, unsigned maxSteps,
                                             unsigned maxEmptySteps, double rangeRatio) {
  std::vector<ob::State*>& s = path.getStates();
  if (s.size() < 2) return false;
  if (maxSteps == 0) maxSteps = static_cast<unsigned>(s.size());
  if (maxEmptySteps == 0) maxEmptySteps = static_cast<unsigned>(s.size());
  ob::State* a = si_->allocState();
  ob::State* b = si_->allocState();
  bool changed = false;
  for (unsigned step = 0, empty = 0; step < maxSteps && empty < maxEmptySteps; ++step) {
    // Cumulative lengths locate a point on the path by its distance from the start.
    std::vector<double> at(s.size(), 0.0);
    for (std::size_t i = 1; i < s.size(); ++i) at[i] = at[i - 1] + si_->distance(s[i - 1], s[i]);
    const double length = at.back();
    if (!(length > 0)) break;
    double p = rng_.uniformReal(0, length);
    double q = std::clamp(p + rng_.uniformReal(-rangeRatio, rangeRatio) * length, 0.0, length);
    if (p > q) std::swap(p, q);
    const std::size_t ia = std::upper_bound(at.begin(), at.end(), p) - at.begin() - 1;
    const std::size_t ib = std::min<std::size_t>(
        std::upper_bound(at.begin(), at.end(), q) - at.begin() - 1, s.size() - 2);
    if (ia >= s.size() - 1 || ib <= ia) {  // both points on one segment: nothing to gain
      ++empty;
      continue;
    }
    auto point = [&](std::size_t i, double d, ob::State* out) {
      const double len = at[i + 1] - at[i];
      si_->getStateSpace()->interpolate(s[i], s[i + 1], len > 0 ? (d - at[i]) / len : 0.0, out);
    };
    point(ia, p, a);
    point(ib, q, b);
    // The stretch s[ia] .. s[ib + 1] is replaced by s[ia] -> a -> b -> s[ib + 1].
    std::vector<ob::Cost> seg;
    for (std::size_t i = ia; i <= ib; ++i) seg.push_back(objective_->motionCost(s[i], s[i + 1]));
    ob::Cost replacement = objective_->motionCost(s[ia], a);
    replacement = objective_->combineCosts(replacement, objective_->motionCost(a, b));
    replacement = objective_->combineCosts(replacement, objective_->motionCost(b, s[ib + 1]));
    if (!better(replacement, combined(seg, 0, seg.size())) || !si_->checkMotion(a, b) ||
        !si_->checkMotion(s[ia], a) || !si_->checkMotion(b, s[ib + 1])) {
      ++empty;
      continue;
    }
    for (std::size_t k = ia + 1; k <= ib; ++k) si_->freeState(s[k]);
    s.erase(s.begin() + ia + 1, s.begin() + ib + 1);
    // A point that falls on its segment's end vertex is that vertex: no duplicate state.
    std::vector<ob::State*> inserted;
    if (si_->distance(s[ia], a) > 0) inserted.push_back(si_->cloneState(a));
    if (si_->distance(b, s[ib + 1]) > 0) inserted.push_back(si_->cloneState(b));
    s.insert(s.begin() + ia + 1, inserted.begin(), inserted.end());
    changed = true;
    empty = 0;
  }
  si_->freeState(a);
  si_->freeState(b);
  return changed;
}

bool DeformationPathSimplifier::simplify(og::PathGeometric& path,
                                         const ob::PlannerTerminationCondition& ptc) {
  const ob::Cost before = cost(path);
  bool more = true;
  while (more && !ptc) {
    more = reduceVertices(path);
    if (ptc) break;
    more = shortcutPath(path) || more;
  }
  return better(cost(path), before);
}

bool DeformationPathSimplifier::simplify(og::PathGeometric& path, double maxTime) {
  return simplify(path, ob::timedPlannerTerminationCondition(maxTime));
}

}  // namespace ompl_deform::planning
