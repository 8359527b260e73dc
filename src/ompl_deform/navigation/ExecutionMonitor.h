#pragma once
#include <Eigen/Core>
#include <vector>

#include "ompl_deform/navigation/LaserSimulator.h"
#include "ompl_deform/navigation/OccupancyGrid.h"

namespace ompl_deform::navigation {

/** \brief The collision-avoidance decision of thesis 6.4.2 for one classified scan: beams
    classified deformable are ignored; of the others, those that end more than a margin short
    of the static map's expected range are unexpected obstacles (people, things not in the
    map). If one of them is closer than the stop distance (0.5 m) the robot stops; otherwise
    they are to be inserted into the map, followed by a replan. Beams the map explains never
    stop the robot: the planner keeps the robot clear of the map (a literal "any beam closer
    than 0.5 m" would stop it on every path within 0.5 m of a wall). */
class ExecutionMonitor {
 public:
  /** \brief What to do. */
  enum class Action {
    Continue,  ///< nothing unexpected
    Replan,    ///< insert obstacles() into the map and replan
    Stop       ///< an obstacle that is not deformable is closer than the stop distance
  };
  /** \brief A decision. */
  struct Decision {
    /** \brief The action. */
    Action action = Action::Continue;
    /** \brief Smallest range of an unexpected beam (infinity if none). */
    double nearest = 0;
    /** \brief Index of that beam (-1 if none). */
    long nearestBeam = -1;
    /** \brief World end points of the unexpected beams (Replan). */
    std::vector<Eigen::Vector2d> obstacles;
  };
  /** \brief Monitor that stops below \p stopDistance m and calls a beam unexpected when it
      ends more than \p unexpectedMargin m short of the static map's expected range. With
      \p minCluster > 1 an unexpected beam counts only within a run of at least minCluster
      adjacent unexpected beams whose neighbouring ranges differ by less than 0.15 m (a leg
      within 0.5 m spans more than ten 1-degree beams; single misclassified beams of a
      deformable object do not stop the robot). */
  explicit ExecutionMonitor(double stopDistance = 0.5, double unexpectedMargin = 0.2,
                            unsigned minCluster = 1);
  /** \brief Decide for \p scan with per-beam \p deformable flags (BeamClassifier::classify)
      and the static-map scanner \p mapScanner (expected ranges). */
  Decision decide(const LaserScan& scan, const std::vector<bool>& deformable,
                  const LaserSimulator& mapScanner) const;
  /** \brief Mark the cells holding \p points occupied in \p map (points outside are
      skipped); returns how many cells changed. */
  static std::size_t insertObstacles(OccupancyGrid& map,
                                     const std::vector<Eigen::Vector2d>& points);
  /** \brief The stop distance. */
  double stopDistance() const { return stopDistance_; }

 private:
  double stopDistance_, margin_;
  unsigned minCluster_;
};

}  // namespace ompl_deform::navigation
