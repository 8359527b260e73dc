#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

namespace ompl_deform::estimation {

/** \brief Result of an elasticity estimate. */
struct Estimate {
  /** \brief Estimated Young's modulus (Pa). */
  double youngsModulus = 0;
  /** \brief Estimated Poisson ratio. */
  double poissonRatio = 0;
  /** \brief Half width of the 95 % confidence interval of E (Pa), from the Jacobian of the
      surface residuals (1.96 sigma, sigma^2 from the residual variance and (J^T J)^-1). */
  double youngsModulusHalfWidth = 0;
  /** \brief Half width of the 95 % confidence interval of nu. */
  double poissonRatioHalfWidth = 0;
  /** \brief Residual Eq. 4.5 error at the estimate, averaged over the samples (m^2). */
  double mse = 0;
  /** \brief Optimiser iterations. */
  int iterations = 0;
  /** \brief FEM solves used. */
  int solves = 0;
  /** \brief True if a convergence criterion was met before the iteration limit. */
  bool converged = false;
  /** \brief (E, nu, error) after each iteration. */
  std::vector<Eigen::Vector3d> history;
};

/** \brief Throw EstimationError prefixed by \p who unless the start (\p E0, \p nu0) and the
    bounds of nu are valid: E0 finite and > 0, 0 <= nuMin < nuMax < 0.5, nu0 in
    [nuMin, nuMax], \p maxIterations >= 1. */
void checkEstimatorStart(const std::string& who, double E0, double nu0, double nuMin, double nuMax,
                         int maxIterations);

}  // namespace ompl_deform::estimation
