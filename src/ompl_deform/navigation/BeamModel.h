#pragma once
#include <memory>

#include "ompl_deform/navigation/LaserSimulator.h"

namespace ompl_deform::navigation {

/** \brief The standard beam model of a range finder on the static map (Thrun, Burgard, Fox,
    Probabilistic Robotics, 6.3): p(z | x, map) = zHit N(z; z*, sigmaHit^2) (normalised on
    [0, zmax]) + zShort lambda e^(-lambda z) / (1 - e^(-lambda z*)) (z <= z*) + zMax [z >=
    zmax] + zRand / zmax, with z* the expected range from the map (LaserSimulator::rayMap,
    zmax where the beam hits nothing). It is p(z_i | x, not c_i) of thesis Eq. 6.4 and the
    measurement model of the particle filter. The max-range term is a point mass, counted as
    probability next to the densities (the usual practice). */
class BeamModel {
 public:
  /** \brief Mixture weights and shape parameters. */
  struct Parameters {
    /** \brief Weight of the measurement-noise Gaussian. */
    double zHit = 0.8;
    /** \brief Weight of unexpected short readings. */
    double zShort = 0.1;
    /** \brief Weight of max-range readings. */
    double zMax = 0.05;
    /** \brief Weight of random readings. */
    double zRand = 0.05;
    /** \brief Standard deviation of the hit Gaussian in m. */
    double sigmaHit = 0.05;
    /** \brief Rate of the short-reading exponential in 1/m. */
    double lambdaShort = 1.0;
  };
  /** \brief Model with \p params for ranges up to \p maxRange; throws NavigationError for
      negative weights, weights not summing to 1 (within 1e-9), sigmaHit or lambdaShort <= 0
      or maxRange <= 0. */
  BeamModel(const Parameters& params, double maxRange);
  /** \brief p(z | z*) for measured range \p z and expected range \p expected (>= maxRange:
      nothing expected within range). */
  double probability(double z, double expected) const;
  /** \brief The parameters. */
  const Parameters& parameters() const { return p_; }
  /** \brief Largest range. */
  double maxRange() const { return maxRange_; }

 private:
  Parameters p_;
  double maxRange_ = 8;
};

}  // namespace ompl_deform::navigation
