#pragma once
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include <memory>
#include <vector>

namespace ompl_deform::planning {

/** \brief Path simplifier that only ever lowers a path's cost under an optimization
    objective: the one to use with DeformationCostObjective.

    og::PathSimplifier (and so SimpleSetup::simplifySolution() and ompl::tools::Benchmark's
    default request) accepts every collision-free shortcut: it turns a detour around a
    curtain into the straight line through it. This class tries the same two moves, removing
    vertices (a direct motion between two path vertices) and shortcutting between two points
    interpolated on the path, but keeps a change only if the motion is valid and the
    objective's cost of the changed stretch (its motion costs combined with combineCosts)
    is better than the stretch it replaces, with direction-dependent motion costs charged in
    path order. The path's cost under the objective therefore never rises, for additive and
    minimax objectives alike. Not thread safe (one simplifier per thread); the objective's
    const methods must be. */
class DeformationPathSimplifier {
 public:
  /** \brief Simplifier of paths in \p si under \p objective (must not be null). */
  DeformationPathSimplifier(ompl::base::SpaceInformationPtr si,
                            ompl::base::OptimizationObjectivePtr objective);

  /** \brief Alternate vertex removal and shortcutting until \p ptc fires or neither finds an
      improvement; returns true if the path's cost improved. */
  bool simplify(ompl::geometric::PathGeometric& path,
                const ompl::base::PlannerTerminationCondition& ptc);
  /** \brief simplify() for at most \p maxTime seconds. */
  bool simplify(ompl::geometric::PathGeometric& path, double maxTime);
  /** \brief Try up to \p maxSteps (0: the state count) random direct motions between two
      vertices, stopping after \p maxEmptySteps (0: state count) failures in a row; keeps each
      one that lowers the cost. Returns true if any was kept. */
  bool reduceVertices(ompl::geometric::PathGeometric& path, unsigned maxSteps = 0,
                      unsigned maxEmptySteps = 0);
  /** \brief Like reduceVertices, between two random points interpolated on the path (at most
      \p rangeRatio of the path's length apart, as a fraction of its length). */
  bool shortcutPath(ompl::geometric::PathGeometric& path, unsigned maxSteps = 0,
                    unsigned maxEmptySteps = 0, double rangeRatio = 0.33);
  /** \brief The objective's cost of \p path (initial, motion and terminal costs combined). */
  ompl::base::Cost cost(const ompl::geometric::PathGeometric& path) const;
  /** \brief The objective. */
  const ompl::base::OptimizationObjectivePtr& objective() const { return objective_; }

 private:
  std::vector<ompl::base::Cost> motionCosts(const ompl::geometric::PathGeometric& path) const;
  ompl::base::Cost combined(const std::vector<ompl::base::Cost>& costs, std::size_t from,
                            std::size_t to) const;
  bool better(ompl::base::Cost a, ompl::base::Cost b) const;

  ompl::base::SpaceInformationPtr si_;
  ompl::base::OptimizationObjectivePtr objective_;
  ompl::RNG rng_;
};

/** \brief Shared pointer to a DeformationPathSimplifier. */
using DeformationPathSimplifierPtr = std::shared_ptr<DeformationPathSimplifier>;

}  // namespace ompl_deform::planning
