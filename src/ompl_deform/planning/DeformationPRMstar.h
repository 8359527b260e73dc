#pragma once
#include <ompl/base/Planner.h>
#include <ompl/base/ValidStateSampler.h>
#include <ompl/datastructures/NearestNeighbors.h>

#include <Eigen/Geometry>
#include <atomic>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ompl_deform/planning/DeformationCostObjective.h"
#include "ompl_deform/planning/RoadmapFile.h"

namespace ompl_deform::planning {

/** \brief PRM* over C_free + C_def (thesis 6.1) with cached, separately stored travel and
    deformation costs for both directions of every edge; an asymptotically optimal planner that
    follows OMPL's contract for optimizing planners and doubles as a multi-query roadmap.

    solve(ptc) adds the query's start and goal milestones, searches the roadmap it has, and
    then grows it (each valid sample connected to its k nearest milestones, k = ceil(e (1 +
    1/d) log n) or max_nearest_neighbors, by si->checkMotion), costing the new edges in
    parallel (`threads` workers that call only const methods of the objective) and searching
    again after each batch. It returns when the objective's cost threshold is satisfied
    (OptimizationObjective::isSatisfied: a threshold of infinity stops at the first solution)
    or when the termination condition fires; edge costing checks the condition between edges,
    so solve() does not overrun it by more than one edge's cost. Every better path found is
    added to the problem definition; repeated solve() calls on the same query keep growing the
    same roadmap and never return a worse cost.

    Multi-query use: build the roadmap first (growRoadmap, constructRoadmap or readRoadmap),
    then answer each query at once with solve(ob::exactSolnPlannerTerminationCondition(pdef))
    (or a cost threshold of infinity): the first search of a connected roadmap is its optimum.
    clearQuery() removes the query milestones and their edges; the roadmap stays.

    Eq. 6.2 depends on the direction of motion (DeformationCostObjective::isSymmetric() is
    false): the graph is undirected (one edge {u, v} per connected pair, which edgeCount()
    counts), but every edge caches the costs of u -> v and v -> u, and the search charges the
    direction it traverses. With a DeformationCostObjective each direction keeps C_travel, the
    summed weighted deformation mean and standard deviation, so alpha and the risk factor only
    re-combine cached parts (weight = alpha * riskAdjusted(mean, sd, k) + (1 - alpha) *
    travel); changed object weights or poses re-cost the edges they affect at the next call.
    Any other objective: weight = motionCost of that direction (the reverse evaluated only if
    the objective is not symmetric), combined along paths with the objective's combineCosts
    and compared with isCostBetterThan, so additive and minimax objectives (e.g. OMPL's
    MaximizeMinClearanceObjective) are both optimised; an objective whose combined cost gets
    better along an edge (a negative cost) is reported as an error. A path's cost is the
    objective's cost of the returned path. Solutions ranked under other parameters (alpha,
    risk, weights, poses, objective) are removed from the problem definition before a new
    search. */
class DeformationPRMstar : public ompl::base::Planner {
 public:
  /** \brief Cached costs of one undirected roadmap edge {u, v} (for tests, benchmarks and
      export): the plain fields are those of the motion u -> v, the ...Reverse fields those of
      v -> u. */
  struct EdgeCosts {
    /** \brief Milestone indices (0 .. milestoneCount() - 1) of the ends. */
    std::size_t u = 0, v = 0;
    /** \brief False while the edge waits for costing (after an interrupted solve() or a
        change of objective, weights or poses); its cost fields are then stale. */
    bool costed = true;
    /** \brief C_travel, or the motion cost u -> v of a non-deformation objective. */
    double travel = 0;
    /** \brief Summed deformation mean over the objects, u -> v. */
    double deformationMean = 0;
    /** \brief Summed per-object deformation standard deviation, u -> v. */
    double deformationStddev = 0;
    /** \brief C_def = max(0, mean + risk * stddev) of u -> v (0 for other objectives). */
    double deformation = 0;
    /** \brief Combined weight A* charges for u -> v. */
    double weight = 0;
    /** \brief C_travel of v -> u (equals travel for a DeformationCostObjective). */
    double travelReverse = 0;
    /** \brief Summed deformation mean, v -> u. */
    double deformationMeanReverse = 0;
    /** \brief Summed per-object deformation standard deviation, v -> u. */
    double deformationStddevReverse = 0;
    /** \brief C_def of v -> u. */
    double deformationReverse = 0;
    /** \brief Combined weight A* charges for v -> u. */
    double weightReverse = 0;
  };

  /** \brief Planner over \p si. */
  explicit DeformationPRMstar(const ompl::base::SpaceInformationPtr& si);
  /** \brief Frees the milestone states. */
  ~DeformationPRMstar() override;

  /** \brief Set up the sampler and the nearest-neighbor structure. */
  void setup() override;
  using ompl::base::Planner::solve;
  /** \brief Answer the query of the problem definition, improving it until \p ptc or the
      objective's cost threshold (see class comment). */
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  /** \brief Drop the roadmap and the query. */
  void clear() override;
  /** \brief Remove the query's start and goal milestones and their edges. */
  void clearQuery() override;
  /** \brief Set the problem; clears the previous query. */
  void setProblemDefinition(const ompl::base::ProblemDefinitionPtr& pdef) override;
  /** \brief Milestones (query start / goal marked) and both directed arcs of every costed
      edge, each with its own combined weight (u -> v and v -> u differ in general), so
      PlannerDataStorage and benchmarks keep the costs. */
  void getPlannerData(ompl::base::PlannerData& data) const override;

  /** \brief Grow the roadmap until \p ptc, then cost all uncosted edges (not bounded by
      \p ptc: a build step before queries). */
  void constructRoadmap(const ompl::base::PlannerTerminationCondition& ptc);
  /** \brief Add \p milestones valid milestones, then cost the new edges; throws
      PlanningError if no valid state can be sampled. */
  void growRoadmap(unsigned milestones);

  /** \brief Weight alpha in [0, 1] of Eq. 6.1; also sets the objective's alpha and
      re-combines the weights (no cost evaluation). */
  void setAlpha(double alpha);
  /** \brief Effective alpha (the objective's if it is a DeformationCostObjective). */
  double getAlpha() const;
  /** \brief Risk factor k >= 0 of mean + k * stddev; also sets the objective's and
      re-combines the weights. */
  void setRiskFactor(double k);
  /** \brief Effective risk factor. */
  double getRiskFactor() const;
  /** \brief Fixed number of neighbors; 0 = PRM* rule. */
  void setMaxNearestNeighbors(unsigned k) { maxNearestNeighbors_ = k; }
  /** \brief Fixed number of neighbors; 0 = PRM* rule. */
  unsigned getMaxNearestNeighbors() const { return maxNearestNeighbors_; }
  /** \brief Worker threads for edge costing and roadmap validation; 0 = hardware
      concurrency; throws std::invalid_argument (which OMPL's setParam reports as a refused value)
     above kMaxThreads. */
  void setThreads(unsigned n);
  /** \brief Worker threads for edge costing; 0 = hardware concurrency. */
  unsigned getThreads() const { return threads_; }

  /** \brief Call after moving cost function \p objectIndex of the objective with setPose()
      away from \p oldPose: re-costs (both directions of) exactly the edges whose segment may
      touch the object at the old or the new pose (DeformationCostFunction::mayAffect) and
      returns their number.
      Not thread safe (like setPose). Throws PlanningError without a DeformationCostObjective
      or for a bad index. */
  std::size_t objectMoved(std::size_t objectIndex, const Eigen::Isometry3d& oldPose);
  /** \brief Re-cost both directions of every edge (e.g. after changing cost models);
      returns the (undirected) edge count. */
  std::size_t recostAllEdges();

  /** \brief Save the roadmap (without query milestones) and the costs of both directions
      of every edge to \p path atomically in the RoadmapFile format. */
  void writeRoadmap(const std::string& path);
  /** \brief Replace the roadmap by the one in \p path (costs taken from the file, adopted by
      the current objective if it has the same kind and objects). Every milestone and edge is
      re-validated against the current validity checker (rigid scene): milestones that are
      invalid or outside the space's bounds and edges whose motion is invalid are dropped,
      with a warning giving their numbers (see lastReadDropped()). PlanningError naming the
      file if it is unreadable, corrupt, truncated, of an older format version, of another
      state space, or holds non-finite coordinates. */
  void readRoadmap(const std::string& path);
  /** \brief Milestones and edges dropped by the last readRoadmap as invalid in this scene. */
  std::pair<std::size_t, std::size_t> lastReadDropped() const { return lastLoadDropped_; }

  /** \brief Undirected edges in the graph (roadmap plus current query); each is two
      directed arcs in getPlannerData. */
  std::size_t edgeCount() const;
  /** \brief Milestones in the graph (roadmap plus current query). */
  std::size_t milestoneCount() const;
  /** \brief Wall time in s of the last edge-costing batch. */
  double edgeCostSeconds() const { return edgeCostSeconds_; }
  /** \brief State of milestone \p i (index as in EdgeCosts). */
  const ompl::base::State* milestoneState(std::size_t i) const;
  /** \brief Costs of both directions of every edge, one entry per undirected edge (edges
      left uncosted by an interrupted solve() have costed == false). */
  std::vector<EdgeCosts> edgeCosts() const;
  /** \brief Cost of the best solution of the current query under the current parameters
      (infinity if none). */
  double lastSolutionCost() const { return bestCost_.value(); }

 private:
  /** Costs of one direction of an edge. */
  struct ArcCosts {
    double travel = 0, mean = 0, stddev = 0, weight = 0;
  };
  struct Milestone {
    ompl::base::State* state = nullptr;
    bool query = false;              // start or goal milestone of the current query
    std::vector<std::size_t> edges;  // incident edge ids
  };
  struct EdgeRecord {
    std::size_t from = 0, to = 0;  // dir[0] is from -> to, dir[1] to -> from
    ArcCosts dir[2];
    bool costed = false;
  };
  /** What the cached costs and weights were computed for. */
  struct CostKey {
    const ompl::base::OptimizationObjective* objective = nullptr;
    std::vector<double> weights;
    std::vector<Eigen::Isometry3d> poses;
    double alpha = -1, risk = -1;
    int pieces = 1;
    /** True if both rank paths the same: same objective, weights, poses, alpha, risk and
        edge pieces. */
    bool operator==(const CostKey& o) const;
  };

  std::size_t addMilestone(ompl::base::State* state, bool query,
                           const ompl::base::PlannerTerminationCondition* ptc = nullptr);
  bool sampleMilestone();
  std::size_t grow(std::size_t milestones, const ompl::base::PlannerTerminationCondition& ptc);
  bool costPending(const ompl::base::PlannerTerminationCondition& ptc);
  void costEdge(EdgeRecord& e) const;
  void recombine();
  double combined(const ArcCosts& c) const;
  bool sameObjects(const DeformationCostObjective& d) const;
  void syncObjective();
  CostKey currentKey() const;
  void markAllUncosted();
  void markUncosted(const std::vector<std::size_t>& edges);
  std::vector<std::size_t> edgesAffectedBy(std::size_t object, const Eigen::Isometry3d& a,
                                           const Eigen::Isometry3d& b) const;
  ompl::base::OptimizationObjectivePtr objective() const;
  void compact();
  std::size_t findSet(std::size_t i);
  std::size_t componentOf(std::size_t i) const;
  void unite(std::size_t a, std::size_t b);
  bool connected();
  bool search(std::vector<std::size_t>& path, ompl::base::Cost& cost);
  bool improveSolution();
  bool queryMatchesProblem() const;
  void freeGraph();
  void rebuildNearestNeighbors();

  std::vector<Milestone> milestones_;
  std::vector<EdgeRecord> edges_;
  std::unique_ptr<ompl::NearestNeighbors<std::size_t>> nn_;
  ompl::base::ValidStateSamplerPtr sampler_;
  std::vector<std::size_t> startM_, goalM_;
  std::vector<std::size_t> pending_;  // edges not yet costed
  std::vector<std::size_t> parent_;   // union-find over milestones

  ompl::base::OptimizationObjectivePtr defaultObjective_;
  ompl::base::OptimizationObjectivePtr costedWith_;  // objective the cached costs belong to
  CostKey key_;                                      // parameters of the cached weights
  bool costedDeformation_ = true;  // cached costs are deformation parts (file kind)
  bool adoptCosts_ = false;        // loaded costs: adopt the next objective of the same kind
  DeformationCostObjective* dobj_ = nullptr;        // costedWith_ as deformation objective
  std::vector<RoadmapFile::Object> loadedObjects_;  // objects of the loaded costs

  double alpha_ = -1, riskFactor_ = -1;  // < 0: take the objective's
  unsigned maxNearestNeighbors_ = 0, threads_ = 0;
  double edgeCostSeconds_ = 0;
  std::pair<std::size_t, std::size_t> lastLoadDropped_{0, 0};

  ompl::base::Cost bestCost_;                                  // best solution of the current query
  const ompl::base::ProblemDefinition* solvedPdef_ = nullptr;  // pdef of bestCost_
  CostKey solvedKey_;                       // parameters bestCost_ was ranked under
  std::atomic<std::size_t> iterations_{0};  // progress properties
  std::atomic<double> bestCostProgress_;
};

/** \brief Shared pointer to a DeformationPRMstar. */
using DeformationPRMstarPtr = std::shared_ptr<DeformationPRMstar>;

}  // namespace ompl_deform::planning
