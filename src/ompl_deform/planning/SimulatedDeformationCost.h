#pragma once
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <cstdint>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "ompl_deform/cost/ContactSimulator.h"
#include "ompl_deform/cost/TrajectoryParametrisation.h"
#include "ompl_deform/gp/CostModel.h"
#include "ompl_deform/planning/DeformationCostFunction.h"

namespace ompl_deform::planning {

class SimulatedDeformationCost;
/** \brief Shared pointer to a simulated deformation cost. */
using SimulatedDeformationCostPtr = std::shared_ptr<SimulatedDeformationCost>;

/** \brief Deformation cost of one placed object computed by contact simulation: the
    "simulate online" baseline and the accuracy reference of GpDeformationCost.

    segmentCost(a, b) clips a -> b like GpDeformationCost (same radius and dimension), runs
    cost::ContactSimulator::simulate on the chord s -> e in the object frame (from outside the
    object, at rest) and returns costAt(l1) - costAt(l2): the quantity the GP was trained on
    (DataSetGenerator records costAt(l) of such chords). The variance is 0.

    Cache: with cacheCapacity > 0 the chord's end points are rounded to a grid of
    cacheQuantum metres and the rounded chord is simulated, so the result is a pure function
    of the grid cell and all segments of one straight line share one simulation (their costs
    telescope exactly). Least recently used entries are dropped beyond the capacity. With
    capacity 0 the exact chord is simulated for every query. segmentCost() is thread safe: the
    simulator is const, the cache is mutex protected and no lock is held while simulating (two
    threads may simulate the same new chord; both get the same result).

    Robots of several links (RobotGeometry::contactBody(), an arm) are costed as a whole body:
    bodyMotionCost() simulates the body's shapes through the motion's poses from rest
    (ContactSimulator::simulateBody in the object frame) and returns the whole motion's cost,
    uncached and unclipped (no bounding sphere: any link may push the object). The simulator's
    own RobotShape is not used then. */
class SimulatedDeformationCost : public DeformationCostFunction {
 public:
  /** \brief Cost of \p simulator's object placed as \p name at world \p pose, clipped with
      the bounding circle (\p dim 2, the object frame's xy plane) or sphere (\p dim 3) of
      \p radius. \p cacheCapacity chords are cached (0: none). Throws PlanningError
      for a null simulator, a bad dim or radius. */
  SimulatedDeformationCost(cost::ContactSimulatorConstPtr simulator, int dim, double radius,
                           std::string name,
                           const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity(),
                           std::size_t cacheCapacity = 4096);
  /** \brief Simulator of \p object pushed by \p robot with \p settings, otherwise as the
      constructor. */
  static SimulatedDeformationCostPtr create(
      cost::DeformableObjectConstPtr object, const cost::RobotShape& robot,
      const cost::ContactSettings& settings, int dim, double radius, std::string name,
      const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity(),
      std::size_t cacheCapacity = 4096);
  /** \brief As create(), with the dimension and radius of \p model so that the simulated and
      the predicted cost clip segments identically. Throws PlanningError if the model
      describes another object than \p object (by name). */
  static SimulatedDeformationCostPtr forModel(
      const gp::CostModel& model, cost::DeformableObjectConstPtr object,
      const cost::RobotShape& robot, const cost::ContactSettings& settings, std::string name,
      const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity(),
      std::size_t cacheCapacity = 4096);

  /** \brief costAt(l1) - costAt(l2) of the simulated chord; exactly {0, 0} if it misses. */
  gp::Prediction segmentCost(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const override;
  /** \brief True: whole robot bodies can be simulated. */
  bool simulatesBodies() const override { return true; }
  /** \brief {simulateBody(body, shapePoses).cost, 0}. */
  gp::Prediction bodyMotionCost(
      const cost::MovingBody& body,
      const std::vector<std::vector<Eigen::Isometry3d>>& shapePoses) const override;
  /** \brief \p body moving through the world poses \p shapePoses (shapePoses[w][i]: shape i at
      waypoint w, e.g. BodyPath::shapePoses()) simulated from rest in the object frame. Throws
      as ContactSimulator::simulateBody(). */
  cost::TrajectoryResult simulateBody(
      const cost::MovingBody& body,
      const std::vector<std::vector<Eigen::Isometry3d>>& shapePoses) const;
  /** \brief The simulator (object frame). */
  const cost::ContactSimulator& simulator() const { return *simulator_; }
  /** \brief The parametrisation (dimension, radius, plane z = 0). */
  const cost::TrajectoryParametrisation& parametrisation() const { return param_; }
  /** \brief Grid of the cache keys in m (default 1e-6). Not thread safe; clears the cache. */
  void setCacheQuantum(double metres);
  /** \brief Grid of the cache keys in m. */
  double cacheQuantum() const { return quantum_; }
  /** \brief Chords (cache misses) and body motions simulated so far. */
  std::size_t simulations() const;
  /** \brief Queries answered from the cache. */
  std::size_t cacheHits() const;

 private:
  using Key = std::array<std::int64_t, 6>;
  struct KeyHash {
    std::size_t operator()(const Key& k) const;
  };
  using ResultConstPtr = std::shared_ptr<const cost::TrajectoryResult>;
  ResultConstPtr chordResult(const Eigen::Vector3d& s, const Eigen::Vector3d& e) const;

  cost::ContactSimulatorConstPtr simulator_;
  cost::TrajectoryParametrisation param_;
  std::size_t capacity_ = 4096;
  double quantum_ = 1e-6;
  mutable std::mutex mutex_;
  mutable std::list<std::pair<Key, ResultConstPtr>> lru_;  // most recent first
  mutable std::unordered_map<Key, std::list<std::pair<Key, ResultConstPtr>>::iterator, KeyHash>
      map_;
  mutable std::size_t simulations_ = 0, hits_ = 0;
};

}  // namespace ompl_deform::planning
