#include "ompl_deform/planning/DeformationCostObjective.h"
#include "ompl_deform/planning/BodyPath.h"
#include "ompl_deform/planning/PlanningError.h"
#include "ompl_deform/planning/StateGeometry.h"

#include <ompl/base/SpaceInformation.h>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ob = ompl::base;

namespace ompl_deform::planning {

namespace {
void checkAlpha(double alpha) {
  if (!(alpha >= 0 && alpha <= 1))
    throw PlanningError("DeformationCostObjective: alpha must be in [0, 1], got " +
                        std::to_string(alpha));
}
}  // namespace

DeformationCostObjective::DeformationCostObjective(const ob::SpaceInformationPtr& si,
                                                   std::vector<DeformationCostFunctionPtr> objects,
                                                   double alpha, RobotGeometryConstPtr geometry)
    : ob::OptimizationObjective(si),
      objects_(std::move(objects)),
      alpha_(alpha),
      geometry_(std::move(geometry)) {
  checkAlpha(alpha);
  for (const auto& o : objects_)
    if (!o) throw PlanningError("DeformationCostObjective: null cost function");
  weights_.assign(objects_.size(), 1.0);
  if (!geometry_) geometry_ = std::make_shared<StateGeometry>(si->getStateSpace().get());
  if (geometry_->numBodyPoints() < 1)
    throw PlanningError("DeformationCostObjective: the robot has no body points");
  body_ = geometry_->contactBody();
  for (const auto& o : objects_) {
    bodyObjects_.push_back(body_ && o->simulatesBodies() ? 1 : 0);
    anyBodyObject_ = anyBodyObject_ || bodyObjects_.back();
  }
  description_ = "Deformation cost (alpha * C_def + (1 - alpha) * C_travel)";
  setCostToGoHeuristic([this](const ob::State* s, const ob::Goal* goal) {
    return ob::Cost((1 - alpha_) * ob::goalRegionCostToGo(s, goal).value());
  });
}

ob::Cost DeformationCostObjective::motionCost(const ob::State* s1, const ob::State* s2) const {
  const double travel = travelCost(s1, s2);
  if (alpha_ == 0) return ob::Cost(travel);
  return ob::Cost(combine(deformationCost(s1, s2), travel));
}

ob::Cost DeformationCostObjective::stateCost(const ob::State*) const { return identityCost(); }

ob::Cost DeformationCostObjective::motionCostHeuristic(const ob::State* s1,
                                                       const ob::State* s2) const {
  return ob::Cost((1 - alpha_) * travelCost(s1, s2));
}

double DeformationCostObjective::travelCost(const ob::State* s1, const ob::State* s2) const {
  return si_->distance(s1, s2);
}

DeformationCostObjective::DeformationParts DeformationCostObjective::deformationParts(
    const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  DeformationParts sum;
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    const double w = weights_[i];
    if (w == 0 || bodyObjects_[i] || !objects_[i]->mayAffect(a, b)) continue;
    const gp::Prediction p = objects_[i]->segmentCost(a, b);
    sum.mean += w * p.mean;
    sum.stddev += w * std::sqrt(std::max(0.0, p.variance));
    sum.variance += w * w * p.variance;
  }
  return sum;
}

gp::Prediction DeformationCostObjective::deformationPrediction(const ob::State* s1,
                                                               const ob::State* s2) const {
  if (objects_.empty()) return {};
  const DeformationParts p = edgeParts(s1, s2);
  return {p.mean, p.variance};
}

double DeformationCostObjective::deformationCost(const ob::State* s1, const ob::State* s2) const {
  if (objects_.empty()) return 0;
  const DeformationParts p = edgeParts(s1, s2);
  return riskAdjusted(p.mean, p.stddev, riskFactor_);
}

std::vector<Eigen::Vector3d> DeformationCostObjective::edgePoints(const ob::State* s1,
                                                                  const ob::State* s2) const {
  const int m = geometry_->numBodyPoints();
  std::vector<Eigen::Vector3d> pts(static_cast<std::size_t>(pieces_ + 1) * m);
  geometry_->bodyPoints(s1, pts.data());
  geometry_->bodyPoints(s2, pts.data() + static_cast<std::size_t>(pieces_) * m);
  if (pieces_ > 1) {
    ob::State* t = si_->allocState();
    for (int k = 1; k < pieces_; ++k) {
      si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(k) / pieces_, t);
      geometry_->bodyPoints(t, pts.data() + static_cast<std::size_t>(k) * m);
    }
    si_->freeState(t);
  }
  return pts;
}

DeformationCostObjective::DeformationParts DeformationCostObjective::edgeParts(
    const ob::State* s1, const ob::State* s2) const {
  DeformationParts forward, reverse;
  edgeParts(s1, s2, forward, reverse);
  return forward;
}

void DeformationCostObjective::edgeParts(const ob::State* s1, const ob::State* s2,
                                         DeformationParts& forward,
                                         DeformationParts& reverse) const {
  const int m = geometry_->numBodyPoints();
  if (m == 1 && pieces_ == 1) {  // Eq. 6.2 of the reference point's chord
    Eigen::Vector3d a, b;
    geometry_->bodyPoints(s1, &a);
    geometry_->bodyPoints(s2, &b);
    forward = deformationParts(a, b);
    reverse = deformationParts(b, a);
    if (anyBodyObject_) addBodyParts(s1, s2, forward, reverse);
    return;
  }
  const std::vector<Eigen::Vector3d> pts = edgePoints(s1, s2);
  const auto at = [&](int k, int b) -> const Eigen::Vector3d& {
    return pts[static_cast<std::size_t>(k) * m + b];
  };
  const auto add = [](DeformationParts& sum, const DeformationParts& p) {
    sum.mean += p.mean;
    sum.stddev += p.stddev;
    sum.variance += p.variance;
  };
  forward = reverse = DeformationParts{};
  for (int b = 0; b < m; ++b) {
    DeformationParts f, r;
    for (int k = 0; k < pieces_; ++k) {
      add(f, deformationParts(at(k, b), at(k + 1, b)));
      add(r, deformationParts(at(pieces_ - k, b), at(pieces_ - k - 1, b)));
    }
    if (b == 0 || f.mean > forward.mean) forward = f;
    if (b == 0 || r.mean > reverse.mean) reverse = r;
  }
  if (anyBodyObject_) addBodyParts(s1, s2, forward, reverse);
}

void DeformationCostObjective::addBodyParts(const ob::State* s1, const ob::State* s2,
                                            DeformationParts& forward,
                                            DeformationParts& reverse) const {
  std::vector<std::vector<Eigen::Isometry3d>> poses =
      BodyPath::shapePoses(*geometry_, *si_->getStateSpace(), {s1, s2}, bodyResolution_);
  std::vector<std::vector<Eigen::Isometry3d>> back(poses.rbegin(), poses.rend());
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    const double w = weights_[i];
    if (!bodyObjects_[i] || w == 0) continue;
    forward.mean += w * objects_[i]->bodyMotionCost(*body_, poses).mean;
    reverse.mean += w * objects_[i]->bodyMotionCost(*body_, back).mean;
  }
}

bool DeformationCostObjective::affects(std::size_t index, const ob::State* s1,
                                       const ob::State* s2) const {
  return affectsAt(index, objects_.at(index)->pose(), s1, s2);
}

bool DeformationCostObjective::affectsAt(std::size_t index, const Eigen::Isometry3d& pose,
                                         const ob::State* s1, const ob::State* s2) const {
  const DeformationCostFunction& f = *objects_.at(index);
  if (bodyObjects_[index] && bodyTouches(f, pose, s1, s2)) return true;
  const int m = geometry_->numBodyPoints();
  if (m == 1 && pieces_ == 1) {
    Eigen::Vector3d a, b;
    geometry_->bodyPoints(s1, &a);
    geometry_->bodyPoints(s2, &b);
    return f.mayAffectAt(pose, a, b);
  }
  const std::vector<Eigen::Vector3d> pts = edgePoints(s1, s2);
  for (int k = 0; k < pieces_; ++k)
    for (int b = 0; b < m; ++b)
      if (f.mayAffectAt(pose, pts[static_cast<std::size_t>(k) * m + b],
                        pts[static_cast<std::size_t>(k + 1) * m + b]))
        return true;
  return false;
}

bool DeformationCostObjective::bodyTouches(const DeformationCostFunction& f,
                                           const Eigen::Isometry3d& pose, const ob::State* s1,
                                           const ob::State* s2) const {
  // Each shape's centre between consecutive poses, inflated by the shape's bounding radius and
  // the centre's step (the centre's true path between the poses is not straight).
  const std::vector<std::vector<Eigen::Isometry3d>> poses =
      BodyPath::shapePoses(*geometry_, *si_->getStateSpace(), {s1, s2}, bodyResolution_);
  for (std::size_t k = 1; k < poses.size(); ++k)
    for (int j = 0; j < body_->numShapes(); ++j) {
      const Eigen::Vector3d &a = poses[k - 1][j].translation(), &b = poses[k][j].translation();
      if (f.mayAffectAt(pose, a, b, body_->shape(j).boundingRadius() + (b - a).norm())) return true;
    }
  return false;
}

void DeformationCostObjective::setEdgePieces(int pieces) {
  if (pieces < 1)
    throw PlanningError("DeformationCostObjective: edge pieces must be >= 1, got " +
                        std::to_string(pieces));
  pieces_ = pieces;
}

void DeformationCostObjective::setBodyResolution(double resolution) {
  if (!(resolution > 0) || !std::isfinite(resolution))
    throw PlanningError("DeformationCostObjective: body resolution must be finite and > 0");
  bodyResolution_ = resolution;
}

void DeformationCostObjective::setAlpha(double alpha) {
  checkAlpha(alpha);
  alpha_ = alpha;
}

void DeformationCostObjective::setObjectWeight(std::size_t index, double weight) {
  if (!(weight >= 0) || !std::isfinite(weight))
    throw PlanningError("DeformationCostObjective: weight of object " + std::to_string(index) +
                        " must be finite and >= 0");
  weights_.at(index) = weight;
}

void DeformationCostObjective::setRiskFactor(double k) {
  if (!(k >= 0))
    throw PlanningError("DeformationCostObjective: risk factor must be >= 0, got " +
                        std::to_string(k));
  riskFactor_ = k;
}

}  // namespace ompl_deform::planning
