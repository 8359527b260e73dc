#pragma once
#include <Eigen/Core>
#include <vector>

#include "ompl_deform/navigation/LaserSimulator.h"

namespace ompl_deform::navigation {

/** \brief A person (LaserSimulator's two legs) who stands at the first point of a polyline
    until a start time, then walks along it at a constant speed and stands at its end. While
    walking the legs alternate: after s m walked the left leg is (stride / 2) sin(pi s /
    stride) ahead of the midpoint and the right leg as far behind, so they swap places every
    stride; standing at either end they stand side by side. */
class WalkingPerson {
 public:
  /** \brief Person on world polyline \p waypoints (>= 1 point; one point: standing) walking at
      \p speed m/s (>= 0) from time \p startTime s, with \p stride m per step (> 0); \p body
      gives the leg radius and separation. Throws NavigationError for bad values. */
  WalkingPerson(std::vector<Eigen::Vector2d> waypoints, double speed, double startTime = 0,
                double stride = 0.35, const Person& body = Person());
  /** \brief The person (legs) at time \p t s. */
  Person at(double t) const;
  /** \brief Distance walked by time \p t (m). */
  double walked(double t) const;
  /** \brief Length of the polyline (m). */
  double length() const { return cumulative_.back(); }
  /** \brief The polyline. */
  const std::vector<Eigen::Vector2d>& waypoints() const { return waypoints_; }

 private:
  std::vector<Eigen::Vector2d> waypoints_;
  std::vector<double> cumulative_;
  double speed_, startTime_, stride_;
  Person body_;
};

}  // namespace ompl_deform::navigation
