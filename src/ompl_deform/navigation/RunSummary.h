#pragma once
#include <string>
#include <vector>

#include "ompl_deform/navigation/NavigationSimulation.h"

namespace ompl_deform::navigation {

/** \brief Figures over several NavigationSimulation runs of one scenario (issue 17's
    randomised-run evaluation), printable as one row of a table. */
struct RunSummary {
  /** \brief Runs, runs that reached the goal. */
  unsigned runs = 0, reached = 0;
  /** \brief Collisions with people, and runs with at least one. */
  unsigned collisions = 0, runsWithCollision = 0;
  /** \brief Stops, needless stops, runs with at least one needless stop, replans. */
  unsigned stops = 0, needlessStops = 0, runsWithNeedlessStop = 0, replans = 0;
  /** \brief Mean and largest time to the goal over the runs that reached it (s). */
  double meanTime = 0, maxTime = 0;
  /** \brief Localisation position error near the curtain (m): mean over the runs of each
      run's mean, and the largest over all runs; leaving deformable beams out and using all. */
  double curtainError = 0, curtainMaxError = 0, curtainErrorAllBeams = 0,
         curtainMaxErrorAllBeams = 0;
  /** \brief Beams labelled deformable and classified so / all beams labelled deformable;
      other returns classified deformable / all other returns. */
  std::size_t deformableHits = 0, deformableBeams = 0, falseDeformable = 0, otherBeams = 0;

  /** \brief The summary of \p runs. */
  static RunSummary of(const std::vector<NavigationSimulation::Run>& runs);
  /** \brief Column titles of row(). */
  static std::string header();
  /** \brief One table row labelled \p label. */
  std::string row(const std::string& label) const;
};

}  // namespace ompl_deform::navigation
