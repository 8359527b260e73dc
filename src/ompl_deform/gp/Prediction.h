#pragma once

namespace ompl_deform::gp {

/** \brief Predictive distribution of one deformation cost: mean (clamped to be >= 0 by the
    cost models) and variance of y (Eq. 5.13, noise included). */
struct Prediction {
  /** \brief Predictive mean in J. */
  double mean = 0;
  /** \brief Predictive variance of the observed cost in J^2 (always >= 0). */
  double variance = 0;
};

}  // namespace ompl_deform::gp
