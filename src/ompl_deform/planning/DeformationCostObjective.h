#pragma once
#include <ompl/base/OptimizationObjective.h>
#include <algorithm>
#include <memory>
#include <vector>

#include "ompl_deform/planning/DeformationCostFunction.h"
#include "ompl_deform/planning/StateGeometry.h"

namespace ompl_deform::planning {

/** \brief OMPL optimisation objective of thesis Eq. 6.1:
    motionCost(s1, s2) = alpha * C_def(s1, s2) + (1 - alpha) * C_travel(s1, s2),
    C_travel the state-space distance, C_def the sum over objects of their segment cost
    (Eq. 6.2) plus riskFactor times its standard deviation (risk-averse plans; 0 = mean only),
    each times its object weight (1 J = 1 unit of cost by default).
    Objects whose bounding sphere the segment misses are skipped by a line-sphere test.

    motionCostHeuristic and costToGo are (1 - alpha) * distance, admissible since C_def >= 0.
    Works with any OMPL planner (PRMstar, RRTstar, BITstar, ...) and with DeformationPRMstar,
    which uses travelCost/deformationCost directly to cache them per edge. All const methods
    are thread safe. */
class DeformationCostObjective : public ompl::base::OptimizationObjective {
 public:
  /** \brief Objective over \p si with the deformable objects \p objects, weight \p alpha in
      [0, 1] (throws PlanningError outside) and robot reference point from \p geometry
      (nullptr: built from si's state space, plane height 0). */
  DeformationCostObjective(const ompl::base::SpaceInformationPtr& si,
                           std::vector<DeformationCostFunctionPtr> objects, double alpha = 0.5,
                           StateGeometryConstPtr geometry = nullptr);

  /** \brief Eq. 6.1 for the straight motion s1 -> s2. */
  ompl::base::Cost motionCost(const ompl::base::State* s1,
                              const ompl::base::State* s2) const override;
  /** \brief Zero cost: the objective is a cost of motions only. */
  ompl::base::Cost stateCost(const ompl::base::State* s) const override;
  /** \brief (1 - alpha) * distance(s1, s2): a lower bound of motionCost. */
  ompl::base::Cost motionCostHeuristic(const ompl::base::State* s1,
                                       const ompl::base::State* s2) const override;

  /** \brief False: Eq. 6.2 depends on the direction of a motion, so planners (RRTstar's
      rewiring) must not reuse the cost of s1 -> s2 for s2 -> s1. */
  bool isSymmetric() const override { return false; }
  /** \brief C_travel: distance(s1, s2) in the state space. */
  double travelCost(const ompl::base::State* s1, const ompl::base::State* s2) const;
  /** \brief C_def: riskAdjusted(sum of weighted means, sum of weighted stddevs, riskFactor)
      of the segment. */
  double deformationCost(const ompl::base::State* s1, const ompl::base::State* s2) const;
  /** \brief Weighted per-object mean and variance of the segment s1 -> s2, summed (variances
      add). */
  gp::Prediction deformationPrediction(const ompl::base::State* s1,
                                       const ompl::base::State* s2) const;
  /** \brief Weighted per-object sums of the world segment \p a -> \p b: mean, standard
      deviation (summed, as the risk term adds k sd per object) and variance (summed). */
  struct DeformationParts {
    /** \brief Sum of weight * mean. */
    double mean = 0;
    /** \brief Sum of weight * stddev. */
    double stddev = 0;
    /** \brief Sum of weight^2 * variance. */
    double variance = 0;
  };
  /** \brief The sums over objects behind deformationCost and deformationPrediction, for the
      robot reference point moving from \p a to \p b (world frame); objects whose bounding
      sphere the segment misses, or whose weight is 0, are skipped. */
  DeformationParts deformationParts(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;
  /** \brief The priced deformation of a segment, max(0, mean + k sd): GP means may be
      negative, costs may not. The one rule the objective, DeformationPRMstar and
      PathEvaluator apply. */
  static double riskAdjusted(double mean, double stddev, double k) {
    return std::max(0.0, k > 0 ? mean + k * stddev : mean);
  }
  /** \brief Combine precomputed parts: alpha * deformation + (1 - alpha) * travel. */
  double combine(double deformation, double travel) const {
    return alpha_ * deformation + (1 - alpha_) * travel;
  }
  /** \brief True if the segment s1 -> s2 may touch object \p index (bounding-sphere test). */
  bool affects(std::size_t index, const ompl::base::State* s1, const ompl::base::State* s2) const;

  /** \brief Weight of the deformation cost. */
  double alpha() const { return alpha_; }
  /** \brief Set alpha in [0, 1] (not thread safe: call while no planner runs). */
  void setAlpha(double alpha);
  /** \brief k of mean + k * stddev. */
  double riskFactor() const { return riskFactor_; }
  /** \brief Set k >= 0 (not thread safe). */
  void setRiskFactor(double k);
  /** \brief Price of object \p index's deformation per J (default 1): its segment cost
      counts weight * (mean + k stddev). Lets a scene make a duck dearer than a curtain. */
  double objectWeight(std::size_t index) const { return weights_.at(index); }
  /** \brief Set the price of object \p index, >= 0 (not thread safe). */
  void setObjectWeight(std::size_t index, double weight);
  /** \brief The objects. */
  const std::vector<DeformationCostFunctionPtr>& objects() const { return objects_; }
  /** \brief Robot reference point of states. */
  const StateGeometry& geometry() const { return *geometry_; }

 private:
  std::vector<DeformationCostFunctionPtr> objects_;
  std::vector<double> weights_;
  double alpha_ = 0.5, riskFactor_ = 0;
  StateGeometryConstPtr geometry_;
};

/** \brief Shared pointer to a deformation cost objective. */
using DeformationCostObjectivePtr = std::shared_ptr<DeformationCostObjective>;

}  // namespace ompl_deform::planning
