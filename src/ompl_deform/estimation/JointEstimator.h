#pragma once
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "ompl_deform/estimation/Estimate.h"
#include "ompl_deform/estimation/ProbeModel.h"
#include "ompl_deform/estimation/Sample.h"
#include "ompl_deform/estimation/SurfaceError.h"

namespace ompl_deform::estimation {

/** \brief Joint estimate of (E, nu) over all samples of an object by Levenberg-Marquardt.

    Minimises the sum over samples of the Eq. 4.5 errors (each after its own Trimmed ICP
    registration) in the parameters (ln E, nu). Each iteration registers every sample at the
    current parameters, linearises the point residuals T_s p_i - q_j(i)(E, nu) with the exact
    static sensitivities (dQ/dE = -Q / E, dQ/dnu from ProbeModel::nuSensitivity) and takes a
    damped Gauss-Newton step, accepted only if the true objective (re-registered) decreases.
    Each sample's registration and (optionally) its contact-point offsets are nuisance
    parameters eliminated per sample by a Schur complement; the contact load's derivative
    with respect to the contact point is that of the barycentric split (exact within a
    triangle).
    The 95 % confidence intervals come from sigma^2 (J^T J)^-1 at the optimum, sigma^2 the
    residual variance; they treat the point residuals as independent, so they are narrow. */
class JointEstimator {
 public:
  /** \brief Parameters. */
  struct Options {
    /** \brief Initial Young's modulus (Pa). */
    double initialE = 5000;
    /** \brief Initial Poisson ratio. */
    double initialNu = 0.2;
    /** \brief Most iterations. */
    int maxIterations = 40;
    /** \brief Stop when a step changes ln E and nu by less than this. */
    double stepTolerance = 1e-6;
    /** \brief Bounds of the Poisson ratio. */
    double nuMin = 0.0, nuMax = 0.49;
    /** \brief Also refine each sample's contact point (two offsets perpendicular to its
        force, eliminated like the registration), which absorbs contact-point noise. */
    bool refineContacts = true;
    /** \brief Largest contact-point move per iteration (m). */
    double maxContactStep = 0.01;
    /** \brief ICP options of the registrations (trimming 80 %). */
    TrimmedIcp::Options icp;
  };
  /** \brief Called after each iteration with (iteration, E, nu, mean error). */
  using Progress = std::function<void(int, double, double, double)>;

  /** \brief Estimator with \p options; throws EstimationError if they are invalid. */
  explicit JointEstimator(const Options& options);
  /** \brief Estimate from \p samples on \p model; throws EstimationError naming the sample
      for an invalid one, or if there is none. */
  Estimate estimate(const ProbeModel& model, const std::vector<Sample>& samples,
                    const Progress& progress = nullptr) const;
  /** \brief Fill the confidence half widths and mse of \p estimate (at its E, nu) from the
      Jacobian over \p samples. */
  void intervals(const ProbeModel& model, const std::vector<Sample>& samples,
                 Estimate& estimate) const;

 private:
  Options options_;
};

}  // namespace ompl_deform::estimation
