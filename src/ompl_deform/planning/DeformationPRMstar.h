#pragma once
#include <ompl/base/Planner.h>
#include <ompl/base/ValidStateSampler.h>
#include <ompl/datastructures/NearestNeighbors.h>

#include <Eigen/Geometry>
#include <boost/graph/adjacency_list.hpp>
#include <memory>
#include <string>
#include <vector>

#include "ompl_deform/planning/DeformationCostObjective.h"
#include "ompl_deform/planning/RoadmapFile.h"

namespace ompl_deform::planning {

/** \brief Multi-query PRM* over C_free + C_def (thesis 6.1) with cached, separately stored
    travel and deformation costs for both directions of every edge.

    The roadmap of the static world is grown once (constructRoadmap, growRoadmap, or solve()
    while start and goal are disconnected): each valid sample is connected to its k nearest
    milestones, k = ceil(e (1 + 1/d) log n) (or max_nearest_neighbors), by si->checkMotion.
    New edges are costed in one batch after growth, in parallel (`threads` workers that only
    call const methods of the objective, its geometry and its cost functions).

    Eq. 6.2 depends on the direction of motion (DeformationCostObjective::isSymmetric() is
    false), so the roadmap is direction-aware: the graph is undirected (one edge {u, v} per
    connected pair, which is what edgeCount() counts), but every edge caches its costs for
    u -> v and v -> u, and A* charges the direction it traverses. With a
    DeformationCostObjective each direction keeps C_travel (the distance, shared), the summed
    deformation mean and the summed per-object standard deviation (each times the objective's
    object weight; change weights before costing or call recostAllEdges() after), so
    setAlpha / setRiskFactor only re-combine: weight = alpha * max(0, mean + risk * stddev) +
    (1 - alpha) * travel (negative GP means are clamped to 0 so that A* stays valid). Any other
    objective: weight = motionCost of that direction (assumed additive and non-negative; the
    reverse is evaluated only if the objective is not symmetric). Costs of an edge are computed
    once (both directions by the same worker, so parallel costing is bitwise the serial one); a
    change of objective re-costs all edges, objectMoved() only the touched ones. A solution's
    cost is the sum of the forward-direction motion costs along its path (up to the clamp).
    The search is a plain A* over out-edges, not boost::astar_search: boost's relax() also
    relaxes an undirected edge backwards with the forward weight.

    A query adds its start and goal states as milestones (only their new edges are costed),
    runs A* with the objective's motionCostHeuristic, and returns an exact solution, or
    TIMEOUT when they stay disconnected until the termination condition (no approximate
    solutions). clearQuery() removes the query milestones and their edges. solve() returns as
    soon as start and goal are connected (multi-query use: build first, then query), or with
    grow_until_timeout keeps growing until the termination condition. */
class DeformationPRMstar : public ompl::base::Planner {
 public:
  /** \brief Cached costs of one undirected roadmap edge {u, v} (for tests, benchmarks and
      export): the plain fields are those of the motion u -> v, the ...Reverse fields those of
      v -> u. */
  struct EdgeCosts {
    /** \brief Milestone indices (0 .. milestoneCount() - 1) of the ends. */
    std::size_t u = 0, v = 0;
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

  /** \brief Set up the sampler and the nearest-neighbour structure. */
  void setup() override;
  /** \brief Answer the query of the problem definition (see class comment). */
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  /** \brief Drop the roadmap and the query. */
  void clear() override;
  /** \brief Remove the query's start and goal milestones and their edges. */
  void clearQuery() override;
  /** \brief Set the problem; clears the previous query. */
  void setProblemDefinition(const ompl::base::ProblemDefinitionPtr& pdef) override;
  /** \brief Milestones (query start / goal marked) and both directed arcs of every edge,
      each WITH its own combined weight (u -> v and v -> u differ in general), so
      PlannerDataStorage and benchmarks keep the costs. */
  void getPlannerData(ompl::base::PlannerData& data) const override;

  /** \brief Grow the roadmap until \p ptc, then cost the new edges. */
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
  /** \brief Fixed number of neighbours; 0 = PRM* rule. */
  void setMaxNearestNeighbors(unsigned k) { maxNearestNeighbors_ = k; }
  /** \brief Fixed number of neighbours; 0 = PRM* rule. */
  unsigned getMaxNearestNeighbors() const { return maxNearestNeighbors_; }
  /** \brief Worker threads for edge costing; 0 = hardware concurrency. */
  void setThreads(unsigned n) { threads_ = n; }
  /** \brief Worker threads for edge costing; 0 = hardware concurrency. */
  unsigned getThreads() const { return threads_; }

  /** \brief If true, solve() grows the roadmap until the termination condition (PRM*-like,
      for single-query benchmarks) and then searches; false (default): it stops growing as
      soon as start and goal are connected (multi-query use). */
  void setGrowUntilTimeout(bool grow) { growUntilTimeout_ = grow; }
  /** \brief See setGrowUntilTimeout. */
  bool getGrowUntilTimeout() const { return growUntilTimeout_; }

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
  void saveRoadmap(const std::string& path);
  /** \brief Replace the roadmap by the one in \p path (costs taken from the file, adopted by
      the current objective if it has the same kind); PlanningError naming the file if it is
      unreadable, corrupt, truncated, of an older format version (one-direction costs) or of
      another state space. */
  void loadRoadmap(const std::string& path);

  /** \brief Undirected edges in the graph (roadmap plus current query); each is two
      directed arcs in getPlannerData. */
  std::size_t edgeCount() const;
  /** \brief Milestones in the graph (roadmap plus current query). */
  std::size_t milestoneCount() const;
  /** \brief Wall time in s of the last edge-costing batch. */
  double edgeCostSeconds() const { return edgeCostSeconds_; }
  /** \brief Edges costed in the last batch (each in both directions). */
  std::size_t edgeCostBatchSize() const { return edgeCostBatch_; }
  /** \brief State of milestone \p i (index as in EdgeCosts). */
  const ompl::base::State* milestoneState(std::size_t i) const;
  /** \brief Costs of both directions of every edge, one entry per undirected edge (pending
      edges are costed first by the growth calls, so all are final outside solve()). */
  std::vector<EdgeCosts> edgeCosts() const;
  /** \brief Combined cost of the last solution (infinity if none). */
  double lastSolutionCost() const { return lastSolutionCost_; }

 private:
  struct VertexProps {
    ompl::base::State* state = nullptr;
    std::size_t index = 0;  // dense index 0 .. n-1 (renumbered after removals)
    bool query = false;     // start or goal milestone of the current query
  };
  /** Costs of one direction of an edge. */
  struct ArcCosts {
    double travel = 0, mean = 0, stddev = 0, weight = 0;
  };
  using Traits = boost::adjacency_list_traits<boost::listS, boost::listS, boost::undirectedS>;
  struct EdgeProps {
    Traits::vertex_descriptor from{};  // end the edge was added from: dir[0] is from -> other
    ArcCosts dir[2];
    bool costed = false;
  };
  using Graph =
      boost::adjacency_list<boost::listS, boost::listS, boost::undirectedS, VertexProps, EdgeProps>;
  using Vertex = Graph::vertex_descriptor;
  using Edge = Graph::edge_descriptor;

  Vertex addMilestone(ompl::base::State* state, bool query);
  Vertex otherEnd(const Edge& e) const;  // the end that is not g_[e].from
  bool sampleMilestone();
  void costEdges(const std::vector<Edge>& edges);
  void costPendingEdges();
  void recombine();
  double combined(const ArcCosts& c) const;
  std::size_t direction(const Edge& e) const;  // index into dir[] of traversing e source -> target
  const ArcCosts& arc(const Edge& e) const { return g_[e].dir[direction(e)]; }
  bool sameObjects(const DeformationCostObjective& d) const;
  bool syncObjective();  // true if it re-costed all edges
  void costAllEdges();
  ompl::base::OptimizationObjectivePtr objective() const;
  void renumber();
  std::size_t findSet(std::size_t i);
  std::size_t componentOf(std::size_t i) const;
  void unite(std::size_t a, std::size_t b);
  bool connected();
  bool search(std::vector<Vertex>& path, double& cost);
  void freeGraph();

  Graph g_;
  std::unique_ptr<ompl::NearestNeighbors<Vertex>> nn_;
  ompl::base::ValidStateSamplerPtr sampler_;
  std::vector<Vertex> startM_, goalM_;
  std::vector<Edge> pending_;
  std::vector<std::size_t> parent_;  // union-find over vertex indices
  std::vector<Vertex> byIndex_;      // vertex of each index

  ompl::base::OptimizationObjectivePtr defaultObjective_;
  ompl::base::OptimizationObjectivePtr costedWith_;  // objective the cached costs belong to
  bool costedDeformation_ = true;  // cached costs are deformation parts (file kind)
  bool adoptCosts_ = false;        // loaded costs: adopt the next objective of the same kind
  DeformationCostObjective* dobj_ = nullptr;        // costedWith_ as deformation objective
  std::vector<RoadmapFile::Object> loadedObjects_;  // objects of the loaded costs

  double alpha_ = -1, riskFactor_ = -1;  // < 0: take the objective's
  unsigned maxNearestNeighbors_ = 0, threads_ = 0;
  bool growUntilTimeout_ = false;
  double edgeCostSeconds_ = 0;
  std::size_t edgeCostBatch_ = 0;
  double lastSolutionCost_ = 0;
};

/** \brief Shared pointer to a DeformationPRMstar. */
using DeformationPRMstarPtr = std::shared_ptr<DeformationPRMstar>;

}  // namespace ompl_deform::planning
