#include "ompl_deform/planning/PathEvaluator.h"
#include "ompl_deform/planning/PlanningError.h"

#include <ompl/base/SpaceInformation.h>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ompl_deform/planning/BodyPath.h"
#include "ompl_deform/planning/DeformationCostObjective.h"

namespace ompl_deform::planning {

namespace {

// Fraction of the segment a -> b inside the ball of radius r about the origin.
double fractionInside(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r) {
  const Eigen::Vector3d d = b - a;
  const double dd = d.squaredNorm();
  const double slack = 1e-9 * r;  // a chord's end points lie on the circle up to rounding
  if (!(dd > 0)) return a.norm() <= r + slack ? 1.0 : 0.0;
  // |a + t d| = r + slack: t = (-ad +- sqrt(ad^2 - dd (aa - R^2))) / dd.
  const double ad = a.dot(d), rr = (r + slack) * (r + slack);
  const double disc = ad * ad - dd * (a.squaredNorm() - rr);
  if (disc <= 0) return 0.0;
  const double root = std::sqrt(disc);
  const double t0 = std::max(0.0, (-ad - root) / dd), t1 = std::min(1.0, (-ad + root) / dd);
  return std::max(0.0, t1 - t0);
}

}  // namespace

PathEvaluator::PathEvaluator(RobotGeometryConstPtr geometry,
                             std::vector<DeformationCostFunctionPtr> objects,
                             std::vector<SimulatedDeformationCostPtr> simulators,
                             PathPricing pricing, double bodyResolution)
    : geometry_(std::move(geometry)),
      objects_(std::move(objects)),
      simulators_(std::move(simulators)),
      pricing_(std::move(pricing)),
      bodyResolution_(bodyResolution) {
  if (!geometry_) throw PlanningError("PathEvaluator: state geometry is null");
  for (size_t i = 0; i < objects_.size(); ++i)
    if (!objects_[i])
      throw PlanningError("PathEvaluator: cost function " + std::to_string(i) + " is null");
  if (!simulators_.empty() && simulators_.size() != objects_.size())
    throw PlanningError("PathEvaluator: " + std::to_string(simulators_.size()) +
                        " simulators for " + std::to_string(objects_.size()) +
                        " objects (need none or one per object)");
  if (pricing_.weights.empty()) pricing_.weights.assign(objects_.size(), 1.0);
  if (pricing_.weights.size() != objects_.size())
    throw PlanningError("PathEvaluator: " + std::to_string(pricing_.weights.size()) +
                        " weights for " + std::to_string(objects_.size()) + " objects");
  for (double w : pricing_.weights)
    if (!(w >= 0) || !std::isfinite(w))
      throw PlanningError("PathEvaluator: object weights must be finite and >= 0");
  if (!(pricing_.riskFactor >= 0) || !std::isfinite(pricing_.riskFactor))
    throw PlanningError("PathEvaluator: the risk factor must be finite and >= 0");
  if (!(bodyResolution_ > 0) || !std::isfinite(bodyResolution_))
    throw PlanningError("PathEvaluator: the body resolution must be finite and > 0");
  if (pricing_.edgePieces < 1) throw PlanningError("PathEvaluator: edge pieces must be >= 1");
}

PathCost PathEvaluator::evaluate(const ompl::geometric::PathGeometric& path) const {
  std::vector<const ompl::base::State*> states;
  for (std::size_t i = 0; i < path.getStateCount(); ++i) states.push_back(path.getState(i));
  return evaluate(states, *path.getSpaceInformation()->getStateSpace());
}

PathCost PathEvaluator::evaluate(const std::vector<const ompl::base::State*>& states,
                                 const ompl::base::StateSpace& space) const {
  std::vector<Eigen::Vector3d> points, bodyPoints(geometry_->numBodyPoints());
  points.reserve(states.size());
  double travel = 0;
  for (size_t i = 0; i < states.size(); ++i) {
    geometry_->bodyPoints(states[i], bodyPoints.data());
    points.push_back(bodyPoints[0]);
    if (i > 0) travel += space.distance(states[i - 1], states[i]);
  }
  SegmentPolylines polylines;
  const bool eq63 = geometry_->numBodyPoints() > 1 || pricing_.edgePieces > 1;
  if (eq63) polylines = bodyPolylines(states, space);
  if (!geometry_->contactBody() || simulators_.empty() || states.size() < 2)
    return evaluateWith(points, travel, nullptr, eq63 ? &polylines : nullptr);
  const auto poses = BodyPath::shapePoses(*geometry_, space, states, bodyResolution_);
  return evaluateWith(points, travel, &poses, eq63 ? &polylines : nullptr);
}

PathEvaluator::SegmentPolylines PathEvaluator::bodyPolylines(
    const std::vector<const ompl::base::State*>& states,
    const ompl::base::StateSpace& space) const {
  const int m = geometry_->numBodyPoints(), pieces = pricing_.edgePieces;
  SegmentPolylines out(states.size() > 1 ? states.size() - 1 : 0,
                       std::vector<std::vector<Eigen::Vector3d>>(m));
  std::vector<Eigen::Vector3d> at(m);
  ompl::base::State* t = space.allocState();
  for (std::size_t i = 0; i + 1 < states.size(); ++i)
    for (int k = 0; k <= pieces; ++k) {
      const bool inner = k > 0 && k < pieces;  // the ends are the path's own states
      if (inner) space.interpolate(states[i], states[i + 1], static_cast<double>(k) / pieces, t);
      geometry_->bodyPoints(inner ? t : k == 0 ? states[i] : states[i + 1], at.data());
      for (int b = 0; b < m; ++b) out[i][b].push_back(at[b]);
    }
  space.freeState(t);
  return out;
}

const SimulatedDeformationCost& PathEvaluator::simulatorOf(std::size_t index) const {
  const SimulatedDeformationCostPtr& sim = simulators_.empty() ? nullptr : simulators_.at(index);
  if (!sim)
    throw PlanningError("PathEvaluator: object '" + objects_.at(index)->name() +
                        "' has no simulator");
  return *sim;
}

double PathEvaluator::simulateObjectBody(
    std::size_t index, const std::vector<std::vector<Eigen::Isometry3d>>& shapePoses) const {
  const SimulatedDeformationCost& sim = simulatorOf(index);
  const cost::MovingBodyConstPtr body = geometry_->contactBody();
  if (!body) throw PlanningError("PathEvaluator: the robot has no contact body");
  return sim.simulateBody(*body, shapePoses).cost;
}

double PathEvaluator::simulateObject(std::size_t index, const std::vector<Eigen::Vector3d>& points,
                                     double* wholePath) const {
  if (wholePath) *wholePath = 0;
  const SimulatedDeformationCost* sim = &simulatorOf(index);
  if (points.size() < 2) return 0;
  const Eigen::Isometry3d inv = sim->pose().inverse();
  std::vector<Eigen::Vector3d> local;
  local.reserve(points.size());
  for (const auto& p : points) {
    Eigen::Vector3d q = inv * p;
    if (sim->dimension() == 2) q.z() = 0;
    // Repeated points add nothing but zero-length segments.
    if (local.empty() || q != local.back()) local.push_back(q);
  }
  if (local.size() < 2) return 0;
  const cost::ContactSimulator& simulator = sim->simulator();
  const cost::TrajectoryResult r = simulator.simulatePath(local);
  if (wholePath) *wholePath = r.cost;
  // A chord's steps all lie inside the circle (sphere): weight each step's energy by the
  // fraction of the step inside it (the points are in the object frame, z = 0 in 2D).
  const std::vector<Eigen::Vector3d> at = simulator.stepPoints(local);
  double inside = 0, previous = 0;
  for (std::size_t k = 0; k < r.cumulativeCost.size(); ++k) {
    const double energy = r.cumulativeCost[k] - previous;
    previous = r.cumulativeCost[k];
    if (energy != 0)
      inside += energy * fractionInside(k > 0 ? at[k - 1] : local.front(), at[k], sim->radius());
  }
  return inside;
}

PathCost PathEvaluator::evaluatePoints(const std::vector<Eigen::Vector3d>& points,
                                       double travelLength) const {
  return evaluateWith(points, travelLength, nullptr, nullptr);
}

PathCost PathEvaluator::evaluateWith(const std::vector<Eigen::Vector3d>& points,
                                     double travelLength,
                                     const std::vector<std::vector<Eigen::Isometry3d>>* shapePoses,
                                     const SegmentPolylines* polylines) const {
  PathCost c;
  c.travelLength = travelLength;
  for (size_t i = 1; i < points.size(); ++i)
    c.workspaceLength += (points[i] - points[i - 1]).norm();
  c.simulated = !objects_.empty() && !simulators_.empty();
  const size_t n = objects_.size();
  c.objects.resize(n);
  for (size_t k = 0; k < n; ++k) c.objects[k].name = objects_[k]->name();
  // Per segment, the candidate polylines (one per body point; the chord of points without
  // polylines) and the one whose weighted mean is largest (Eq. 6.3), priced as the objective.
  struct Candidate {
    std::vector<gp::Prediction> perObject;
    std::vector<int> affected;
    double mean = 0, stddev = 0;
  };
  for (size_t i = 1; i < points.size(); ++i) {
    std::vector<std::vector<Eigen::Vector3d>> chord;  // only without polylines
    if (!polylines) chord = {{points[i - 1], points[i]}};
    const auto& candidates = polylines ? (*polylines)[i - 1] : chord;
    Candidate best;
    for (size_t b = 0; b < candidates.size(); ++b) {
      const std::vector<Eigen::Vector3d>& line = candidates[b];
      Candidate cand{std::vector<gp::Prediction>(n), std::vector<int>(n, 0)};
      for (size_t k = 0; k < n; ++k) {
        const DeformationCostFunction& f = *objects_[k];
        const double w = pricing_.weights[k];
        for (size_t j = 1; j < line.size(); ++j) {
          if (!f.mayAffect(line[j - 1], line[j])) continue;
          const gp::Prediction p = f.segmentCost(line[j - 1], line[j]);
          cand.perObject[k].mean += p.mean;
          cand.perObject[k].variance += p.variance;
          cand.affected[k] = 1;
          if (w == 0) continue;  // as the objective: an object of weight 0 is not evaluated
          cand.mean += w * p.mean;
          cand.stddev += w * std::sqrt(std::max(0.0, p.variance));
        }
      }
      if (b == 0 || cand.mean > best.mean) best = std::move(cand);
    }
    for (size_t k = 0; k < n; ++k) {
      c.objects[k].predicted.mean += best.perObject[k].mean;
      c.objects[k].predicted.variance += best.perObject[k].variance;
      c.objects[k].segmentsAffected += best.affected[k];
    }
    if (best.mean != 0 || best.stddev != 0)
      c.pricedDeformation +=
          DeformationCostObjective::riskAdjusted(best.mean, best.stddev, pricing_.riskFactor);
  }
  for (size_t k = 0; k < n; ++k) {
    ObjectPathCost& o = c.objects[k];
    c.predicted.mean += o.predicted.mean;
    c.predicted.variance += o.predicted.variance;
    if (!simulators_.empty() && simulators_[k]) {
      o.simulated = true;
      if (shapePoses)
        o.simulatedCost = o.simulatedWholePath = simulateObjectBody(k, *shapePoses);
      else
        o.simulatedCost = simulateObject(k, points, &o.simulatedWholePath);
      c.simulatedCost += o.simulatedCost;
      c.simulatedWholePath += o.simulatedWholePath;
    } else {
      c.simulated = false;
    }
  }
  return c;
}

}  // namespace ompl_deform::planning
