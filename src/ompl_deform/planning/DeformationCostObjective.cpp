#include "ompl_deform/planning/DeformationCostObjective.h"
#include "ompl_deform/planning/PlanningError.h"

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
                                                   double alpha, StateGeometryConstPtr geometry)
    : ob::OptimizationObjective(si),
      objects_(std::move(objects)),
      alpha_(alpha),
      geometry_(std::move(geometry)) {
  checkAlpha(alpha);
  for (const auto& o : objects_)
    if (!o) throw PlanningError("DeformationCostObjective: null cost function");
  weights_.assign(objects_.size(), 1.0);
  if (!geometry_) geometry_ = std::make_shared<StateGeometry>(si->getStateSpace().get());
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
    if (w == 0 || !objects_[i]->mayAffect(a, b)) continue;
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
  const DeformationParts p = deformationParts(geometry_->position(s1), geometry_->position(s2));
  return {p.mean, p.variance};
}

double DeformationCostObjective::deformationCost(const ob::State* s1, const ob::State* s2) const {
  if (objects_.empty()) return 0;
  const DeformationParts p = deformationParts(geometry_->position(s1), geometry_->position(s2));
  return riskAdjusted(p.mean, p.stddev, riskFactor_);
}

bool DeformationCostObjective::affects(std::size_t index, const ob::State* s1,
                                       const ob::State* s2) const {
  return objects_.at(index)->mayAffect(geometry_->position(s1), geometry_->position(s2));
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
