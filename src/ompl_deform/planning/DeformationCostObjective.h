#pragma once
#include <ompl/base/OptimizationObjective.h>
#include <algorithm>
#include <memory>
#include <vector>

#include "ompl_deform/planning/DeformationCostFunction.h"
#include "ompl_deform/planning/RobotGeometry.h"

namespace ompl_deform::planning {

/** \brief OMPL optimisation objective of thesis Eq. 6.1:
    motionCost(s1, s2) = alpha * C_def(s1, s2) + (1 - alpha) * C_travel(s1, s2),
    C_travel the state-space distance, C_def the sum over objects of their segment cost
    (Eq. 6.2) plus riskFactor times its standard deviation (risk-averse plans; 0 = mean only),
    each times its object weight (1 J = 1 unit of cost by default).
    Objects whose bounding sphere the segment misses are skipped by a line-sphere test.

    A robot of several body points (RobotGeometry, e.g. an arm) is costed by Eq. 6.3: each
    body point's workspace curve is the polyline through edgePieces() + 1 configurations
    interpolated along the motion (1: the chord), costed by Eq. 6.2 per piece and summed; the
    motion's C_def is that of the body point of the largest summed mean, with that point's
    standard deviation and variance. One body point and one piece is Eq. 6.2 itself.

    If the robot has a contact body (RobotGeometry::contactBody(), an arm's link capsules),
    objects that simulate bodies (SimulatedDeformationCost, the online-simulation baseline)
    are not costed by body points: their C_def is the simulated cost of the whole body moving
    through the motion's configurations, interpolated at bodyResolution() (BodyPath), added to
    the body-point part. Point, disc and box robots have no contact body.

    motionCostHeuristic and costToGo are (1 - alpha) * distance, admissible since C_def >= 0.
    Works with any OMPL planner (PRMstar, RRTstar, BITstar, ...) and with DeformationPRMstar,
    which uses travelCost/deformationCost directly to cache them per edge. All const methods
    are thread safe. */
class DeformationCostObjective : public ompl::base::OptimizationObjective {
 public:
  /** \brief Objective over \p si with the deformable objects \p objects, weight \p alpha in
      [0, 1] (throws PlanningError outside) and robot body points from \p geometry
      (nullptr: a StateGeometry of si's state space, plane height 0). */
  DeformationCostObjective(const ompl::base::SpaceInformationPtr& si,
                           std::vector<DeformationCostFunctionPtr> objects, double alpha = 0.5,
                           RobotGeometryConstPtr geometry = nullptr);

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
  /** \brief Eq. 6.3 parts of the motion s1 -> s2: those of the body point whose polyline
      has the largest summed mean (see the class comment). */
  DeformationParts edgeParts(const ompl::base::State* s1, const ompl::base::State* s2) const;
  /** \brief Eq. 6.3 parts of s1 -> s2 (\p forward) and of s2 -> s1 (\p reverse, the same
      polylines walked backwards). */
  void edgeParts(const ompl::base::State* s1, const ompl::base::State* s2,
                 DeformationParts& forward, DeformationParts& reverse) const;
  /** \brief World positions of the body points at the edgePieces() + 1 configurations of the
      motion s1 -> s2: entry k * numBodyPoints() + b is body point b at configuration k. */
  std::vector<Eigen::Vector3d> edgePoints(const ompl::base::State* s1,
                                          const ompl::base::State* s2) const;
  /** \brief True if the motion s1 -> s2 may touch object \p index (bounding-sphere test of
      every body point's polyline and, for an object costed by simulating the contact body, of
      every body shape's centre inflated by its bounding radius). */
  bool affects(std::size_t index, const ompl::base::State* s1, const ompl::base::State* s2) const;
  /** \brief As affects(), with object \p index placed at \p pose. */
  bool affectsAt(std::size_t index, const Eigen::Isometry3d& pose, const ompl::base::State* s1,
                 const ompl::base::State* s2) const;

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
  /** \brief Number of polyline pieces per body point and motion (1 = the chord). */
  int edgePieces() const { return pieces_; }
  /** \brief Set the number of pieces, >= 1 (not thread safe). */
  void setEdgePieces(int pieces);
  /** \brief Largest state-space distance between the configurations at which a contact body
      is posed for simulation (see the class comment; default 0.05). */
  double bodyResolution() const { return bodyResolution_; }
  /** \brief Set the body resolution, > 0 (not thread safe). */
  void setBodyResolution(double resolution);
  /** \brief True if object \p index is costed by simulating the robot's contact body. */
  bool costsBody(std::size_t index) const { return bodyObjects_.at(index) != 0; }
  /** \brief Body points of states. */
  const RobotGeometry& geometry() const { return *geometry_; }

 private:
  std::vector<DeformationCostFunctionPtr> objects_;
  std::vector<double> weights_;
  double alpha_ = 0.5, riskFactor_ = 0;
  void addBodyParts(const ompl::base::State* s1, const ompl::base::State* s2,
                    DeformationParts& forward, DeformationParts& reverse) const;
  int pieces_ = 1;
  RobotGeometryConstPtr geometry_;
  bool bodyTouches(const DeformationCostFunction& f, const Eigen::Isometry3d& pose,
                   const ompl::base::State* s1, const ompl::base::State* s2) const;
  cost::MovingBodyConstPtr body_;  // the robot's contact body, if any
  std::vector<char> bodyObjects_;  // per object: costed by simulating body_
  bool anyBodyObject_ = false;
  double bodyResolution_ = 0.05;
};

/** \brief Shared pointer to a deformation cost objective. */
using DeformationCostObjectivePtr = std::shared_ptr<DeformationCostObjective>;

}  // namespace ompl_deform::planning
