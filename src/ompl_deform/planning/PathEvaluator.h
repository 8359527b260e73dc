#pragma once
#include <ompl/base/State.h>
#include <ompl/base/StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "ompl_deform/gp/Prediction.h"
#include "ompl_deform/planning/DeformationCostFunction.h"
#include "ompl_deform/planning/RobotGeometry.h"
#include "ompl_deform/planning/SimulatedDeformationCost.h"
#include "ompl_deform/planning/StateGeometry.h"

namespace ompl_deform::planning {

/** \brief Costs of one object along a path. */
struct ObjectPathCost {
  /** \brief Instance name. */
  std::string name;
  /** \brief Sum over the path's segments of the predicted segmentCost (mean and variance). */
  gp::Prediction predicted;
  /** \brief Segments whose bounding-sphere test passed. */
  int segmentsAffected = 0;
  /** \brief True if the object had a simulator. */
  bool simulated = false;
  /** \brief Deformation cost of the whole path simulated continuously
      (ContactSimulator::simulatePath, the object's state carried across segments), counted as
      the data sets count a chord's cost (docs/dataset-format.md): only while the robot is
      inside the object's bounding circle (dimension 2) or sphere (3), each step's normalised
      elastic energy weighted by the fraction of the step inside it (1 for all steps of a
      chord). So it measures what predicted predicts; 0 unless simulated. */
  double simulatedCost = 0;
  /** \brief The same simulation counted over all steps: also the energy after the robot has
      left the bounding circle while the object is still pushed or swings back. 0 unless
      simulated. */
  double simulatedWholePath = 0;
};

/** \brief Costs of a path: travel, deformation as predicted and as simulated. */
struct PathCost {
  /** \brief C_travel: sum of state-space distances of the path's segments (Eq. 6.1). */
  double travelLength = 0;
  /** \brief Euclidean length of the robot reference point's polyline (world frame). */
  double workspaceLength = 0;
  /** \brief Sum over objects of ObjectPathCost::predicted (variances add). */
  gp::Prediction predicted;
  /** \brief True if every object was simulated. */
  bool simulated = false;
  /** \brief Sum over the simulated objects of ObjectPathCost::simulatedCost (energy inside the
      bounding circles, what predicted predicts). */
  double simulatedCost = 0;
  /** \brief Sum over the simulated objects of ObjectPathCost::simulatedWholePath. */
  double simulatedWholePath = 0;
  /** \brief Per-object breakdown, in the order of the evaluator's objects. */
  std::vector<ObjectPathCost> objects;
  /** \brief C_def as DeformationCostObjective charges it, summed over the path's segments:
      per segment max(0, sum_i w_i mean_i + k sum_i w_i sd_i) with the evaluator's object
      weights w_i and risk factor k. */
  double pricedDeformation = 0;
  /** \brief alpha * pricedDeformation + (1 - alpha) * travelLength: Eq. 6.1 summed over the
      path, the DeformationCostObjective's cost of the path with the same weights and risk. */
  double predictedObjective(double alpha) const {
    return alpha * pricedDeformation + (1 - alpha) * travelLength;
  }
};

/** \brief How predicted deformation is priced in PathCost::pricedDeformation, as in
    DeformationCostObjective. */
struct PathPricing {
  /** \brief Price per J of each object (empty: 1 for all). */
  std::vector<double> weights;
  /** \brief k of max(0, mean + k sd). */
  double riskFactor = 0;
  /** \brief Polyline pieces per body point and path segment, as the objective's edgePieces()
      (used for robots with several body points or more than one piece). */
  int edgePieces = 1;
};

/** \brief Reports a plan's cost as predicted (the planner's cost functions summed over the
    path's straight segments, Eq. 6.2) and as measured by simulating each object along the
    whole path continuously (cost::ContactSimulator::simulatePath in the object's frame, the
    object's state carried from segment to segment), with a per-object breakdown. The
    simulated cost counts the energy while the robot is inside the object's bounding circle or
    sphere, as a data set's chord does; the whole-path figure is reported beside it.

    The simulation of object i uses simulators[i] (its pose and simulator); for dimension 2
    objects the path's points are projected onto the object frame's z = 0 plane, where the 2D
    data sets' trajectories lie.

    A robot with a contact body (RobotGeometry::contactBody(), an arm's link capsules) is
    simulated as that body: evaluate() poses its shapes at the path's configurations
    interpolated at the body resolution (BodyPath) and simulates them through the whole path
    (ContactSimulator::simulateBody); simulatedCost and simulatedWholePath are then both the
    whole motion's cost (no bounding sphere: every link may push). For a robot with several
    body points the predicted cost of a segment is Eq. 6.3, as the objective charges it: that
    of the body point whose polyline through the segment's edgePieces + 1 interpolated
    configurations has the largest weighted mean. The workspace length is that of body point 0
    (the end effector). evaluatePoints() has no configurations and simulates the simulators'
    own robot shape along the points.

    Immutable after construction; evaluate() is thread safe if the cost functions are (all of
    this module's are). */
class PathEvaluator {
 public:
  /** \brief Evaluator of paths whose states \p geometry maps to the world, with predictors
      \p objects, either no simulators or one per object (nullptr: that object is not
      simulated), and \p pricing. Throws PlanningError for a null geometry or object,
      a simulator or weight list of another length, a negative weight or risk factor, or a
      \p bodyResolution (state-space distance between the configurations a contact body is
      posed at, BodyPath) that is not > 0. */
  PathEvaluator(RobotGeometryConstPtr geometry, std::vector<DeformationCostFunctionPtr> objects,
                std::vector<SimulatedDeformationCostPtr> simulators = {}, PathPricing pricing = {},
                double bodyResolution = 0.05);

  /** \brief Costs of \p path (travel from its space information's distance). */
  PathCost evaluate(const ompl::geometric::PathGeometric& path) const;
  /** \brief Costs of the path through \p states (travel from \p space's distance). */
  PathCost evaluate(const std::vector<const ompl::base::State*>& states,
                    const ompl::base::StateSpace& space) const;
  /** \brief Costs of the world polyline \p points; \p travelLength is taken as given (pass
      the workspace length for point robots). */
  PathCost evaluatePoints(const std::vector<Eigen::Vector3d>& points, double travelLength) const;
  /** \brief Simulated cost of object \p index along the world polyline \p points, counted
      inside its bounding circle or sphere (ObjectPathCost::simulatedCost); \p wholePath, if
      given, receives the sum over all steps (throws PlanningError if the object has
      no simulator). */
  double simulateObject(std::size_t index, const std::vector<Eigen::Vector3d>& points,
                        double* wholePath = nullptr) const;

  /** \brief Simulated cost of object \p index for the robot's contact body moving through
      the world shape poses \p shapePoses (BodyPath::shapePoses), from rest (throws
      PlanningError if the object has no simulator or the robot no contact body). */
  double simulateObjectBody(std::size_t index,
                            const std::vector<std::vector<Eigen::Isometry3d>>& shapePoses) const;
  /** \brief The body resolution. */
  double bodyResolution() const { return bodyResolution_; }
  /** \brief The predictors. */
  const std::vector<DeformationCostFunctionPtr>& objects() const { return objects_; }
  /** \brief The simulators (empty or one per object). */
  const std::vector<SimulatedDeformationCostPtr>& simulators() const { return simulators_; }

 private:
  const SimulatedDeformationCost& simulatorOf(std::size_t index) const;
  /** Per path segment, per body point, the polyline that body point traces. */
  using SegmentPolylines = std::vector<std::vector<std::vector<Eigen::Vector3d>>>;
  SegmentPolylines bodyPolylines(const std::vector<const ompl::base::State*>& states,
                                 const ompl::base::StateSpace& space) const;
  PathCost evaluateWith(const std::vector<Eigen::Vector3d>& points, double travelLength,
                        const std::vector<std::vector<Eigen::Isometry3d>>* shapePoses,
                        const SegmentPolylines* polylines) const;
  RobotGeometryConstPtr geometry_;
  std::vector<DeformationCostFunctionPtr> objects_;
  std::vector<SimulatedDeformationCostPtr> simulators_;
  PathPricing pricing_;
  double bodyResolution_ = 0.05;
};

/** \brief Shared pointer to a path evaluator. */
using PathEvaluatorConstPtr = std::shared_ptr<const PathEvaluator>;

}  // namespace ompl_deform::planning
