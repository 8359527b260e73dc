#pragma once
#include <ompl/base/Planner.h>

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <vector>

#include "ompl_deform/navigation/OccupancyGrid.h"
#include "ompl_deform/planning/DeformationCostObjective.h"
#include "ompl_deform/planning/StateGeometry.h"

namespace ompl_deform::navigation {

/** \brief The occupancy grid as a deterministic roadmap (thesis 6.3): a node at the centre of
    every free cell of the map inflated by the robot radius (OccupancyGrid::inflated) that is
    valid in the space information, an undirected edge between 4-neighbors (8-neighbors
    optionally, diagonals only where both 4-neighbors are free) whose motion si->checkMotion
    accepts, and A* with the objective's admissible motionCostHeuristic to the goal. An OMPL
    planner over R^2 or SE(2) (node states: the cell centre, yaw 0).

    Costs are cached per edge and direction like DeformationPRMstar's: with a
    planning::DeformationCostObjective each direction keeps C_travel and the summed weighted
    deformation mean and standard deviation (DeformationCostObjective::deformationParts), so
    alpha and the risk factor only re-combine cached parts; changed object poses or weights
    re-cost every edge at the next solve(). Any other objective: the arc weight is its
    motionCost of that direction, summed along paths with combineCosts. The query's start and
    goal states are joined to the centres of their cells by one motion each (costed by the
    objective, not cached).

    solve(ptc) costs the edges not yet costed (checking \p ptc every 64 edges; an interrupted
    costing returns TIMEOUT and resumes at the next call), then searches. A* on the grid is
    exact, so one search is the grid's optimum: solve() returns EXACT_SOLUTION with it at once
    (marked optimized if the objective's cost threshold is satisfied), INVALID_START /
    INVALID_GOAL if the start or goal lies outside a free cell or is invalid, and
    EXACT_SOLUTION only if the goal's cell is reachable (else TIMEOUT: the grid has no path). */
class GridPlanner : public ompl::base::Planner {
 public:
  /** \brief Cached costs of one direction of an edge. */
  struct ArcCosts {
    /** \brief C_travel, or the objective's motion cost for other objectives. */
    double travel = 0;
    /** \brief Summed weighted deformation mean. */
    double mean = 0;
    /** \brief Summed weighted deformation standard deviation. */
    double stddev = 0;
    /** \brief Combined weight A* charges. */
    double weight = 0;
  };
  /** \brief One undirected edge {u, v}: dir[0] is u -> v, dir[1] v -> u. */
  struct Edge {
    /** \brief Node indices of the ends. */
    std::size_t u = 0, v = 0;
    /** \brief Costs of u -> v and v -> u. */
    ArcCosts dir[2];
    /** \brief False until costed under the current objective, weights and poses. */
    bool costed = false;
  };

  /** \brief Planner over \p si (R^2 or SE(2)) on \p map for a disc robot of \p robotRadius
      m; throws NavigationError for another space, a null map or a negative radius. */
  GridPlanner(const ompl::base::SpaceInformationPtr& si, OccupancyGridConstPtr map,
              double robotRadius);
  /** \brief Frees the node states. */
  ~GridPlanner() override;

  /** \brief Inflate the map and build nodes and edges (no costs). */
  void setup() override;
  using ompl::base::Planner::solve;
  /** \brief Cost pending edges, then A* (see class comment). */
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  /** \brief Drop graph, costs and query. */
  void clear() override;
  /** \brief Forget the query; graph and costs stay. */
  void clearQuery() override;
  /** \brief Set the problem; forgets the previous query. */
  void setProblemDefinition(const ompl::base::ProblemDefinitionPtr& pdef) override;
  /** \brief Every node, the query's start and goal states, and both directed arcs of every
      costed edge with its own weight. */
  void getPlannerData(ompl::base::PlannerData& data) const override;

  /** \brief 4 (default) or 8; other values throw NavigationError. Rebuilds the graph at the
      next setup(). */
  void setConnectivity(unsigned connectivity);
  /** \brief 4 or 8. */
  unsigned getConnectivity() const { return connectivity_; }
  /** \brief alpha in [0, 1] of Eq. 6.1; also sets the objective's (re-combines, no cost
      evaluation). */
  void setAlpha(double alpha);
  /** \brief Effective alpha (the objective's if it is a DeformationCostObjective). */
  double getAlpha() const;
  /** \brief Risk factor k >= 0; also sets the objective's. */
  void setRiskFactor(double k);
  /** \brief Effective risk factor. */
  double getRiskFactor() const;

  /** \brief The map inflated by the robot radius (after setup()). */
  const OccupancyGrid& inflatedMap() const { return inflated_; }
  /** \brief The map. */
  const OccupancyGrid& map() const { return *map_; }
  /** \brief Robot radius in m. */
  double robotRadius() const { return robotRadius_; }
  /** \brief Nodes of the roadmap. */
  std::size_t nodeCount() const { return nodes_.size(); }
  /** \brief Undirected edges of the roadmap. */
  std::size_t edgeCount() const { return edges_.size(); }
  /** \brief All edges with their cached costs. */
  const std::vector<Edge>& edges() const { return edges_; }
  /** \brief State of node \p i. */
  const ompl::base::State* nodeState(std::size_t i) const { return nodes_.at(i).state; }
  /** \brief Cell (ix, iy) of node \p i. */
  std::pair<unsigned, unsigned> nodeCell(std::size_t i) const {
    return {nodes_.at(i).ix, nodes_.at(i).iy};
  }
  /** \brief Node at cell (ix, iy), or -1. */
  long nodeAt(long ix, long iy) const;
  /** \brief Wall time in s of the last edge costing. */
  double edgeCostSeconds() const { return edgeCostSeconds_; }
  /** \brief Edges costed by the last solve() (each in both directions). */
  std::size_t edgesCostedLast() const { return edgesCostedLast_; }
  /** \brief Wall time in s of the last A* search. */
  double searchSeconds() const { return searchSeconds_; }
  /** \brief Nodes the last A* search expanded. */
  std::size_t expandedLast() const { return expandedLast_; }
  /** \brief Combined cost of the last solution (infinity if none). */
  double lastSolutionCost() const { return lastCost_; }
  /** \brief Re-cost both directions of every edge at the next solve(). */
  void invalidateCosts();

 private:
  struct Node {
    unsigned ix = 0, iy = 0;
    ompl::base::State* state = nullptr;
    std::vector<std::pair<std::size_t, int>> arcs;  // (edge, direction) leaving the node
  };
  struct CostKey {
    const ompl::base::OptimizationObjective* objective = nullptr;
    std::vector<double> weights;
    std::vector<Eigen::Matrix4d> poses;
    bool operator==(const CostKey& o) const {
      return objective == o.objective && weights == o.weights && poses == o.poses;
    }
  };

  void freeNodes();
  void syncObjective();
  CostKey currentKey() const;
  void costArc(const Edge& e, int dir, ArcCosts& out) const;
  double combined(const ArcCosts& c) const;
  void recombine();
  long queryNode(const ompl::base::State* s) const;

  OccupancyGridConstPtr map_;
  OccupancyGrid inflated_;
  double robotRadius_ = 0;
  unsigned connectivity_ = 4;
  planning::StateGeometryConstPtr geometry_;
  std::vector<Node> nodes_;
  std::vector<long> nodeOfCell_;
  std::vector<Edge> edges_;
  std::size_t nextToCost_ = 0;  // edges_[0 .. nextToCost_) are costed
  ompl::base::OptimizationObjectivePtr objective_;
  planning::DeformationCostObjective* dobj_ = nullptr;
  CostKey key_;
  double alpha_ = -1, riskFactor_ = -1;  // < 0: take the objective's
  double edgeCostSeconds_ = 0, searchSeconds_ = 0,
         lastCost_ = std::numeric_limits<double>::infinity();
  std::size_t edgesCostedLast_ = 0, expandedLast_ = 0;
  ompl::base::State* queryStart_ = nullptr;
  ompl::base::State* queryGoal_ = nullptr;
};

/** \brief Shared pointer to a grid planner. */
using GridPlannerPtr = std::shared_ptr<GridPlanner>;

}  // namespace ompl_deform::navigation
