#pragma once
#include <functional>
#include <vector>

#include "ompl_deform/estimation/Estimate.h"
#include "ompl_deform/estimation/JointEstimator.h"
#include "ompl_deform/estimation/ProbeModel.h"
#include "ompl_deform/estimation/Sample.h"

namespace ompl_deform::estimation {

/** \brief Leave-one-out prediction check of an elasticity estimate: for each sample, estimate
    (E, nu) jointly on all the other samples and predict the held-out one.

    Displacement prediction: the Eq. 4.5 error of the held-out observation against the
    simulation with its measured force at the other samples' (E, nu), as an rms distance.
    Force prediction: the force magnitude that best explains the held-out observation at
    those parameters. The linear model scales displacements with |f| / E, so it is
    |f| E_loo / E_fit, E_fit minimising the held-out sample's Eq. 4.5 error over E at
    nu_loo (golden-section search in ln E over [E_loo / 10, 10 E_loo]). */
class LeaveOneOut {
 public:
  /** \brief The check of one held-out sample. */
  struct Row {
    /** \brief Estimate on the other samples. */
    Estimate estimate;
    /** \brief Measured force magnitude (N). */
    double measuredForce = 0;
    /** \brief Predicted force magnitude (N). */
    double predictedForce = 0;
    /** \brief (predicted - measured) / measured. */
    double relativeForceError = 0;
    /** \brief Rms distance of the held-out observation to the predicted surface (m). */
    double displacementRms = 0;
  };
  /** \brief All rows and their summary. */
  struct Result {
    /** \brief One row per sample, in order. */
    std::vector<Row> rows;
    /** \brief Mean of |relativeForceError|. */
    double meanAbsRelativeForceError = 0;
    /** \brief Root mean square of relativeForceError. */
    double rmsRelativeForceError = 0;
    /** \brief Root mean square of displacementRms. */
    double rmsDisplacement = 0;
  };
  /** \brief Called after each held-out sample with (done, total). */
  using Progress = std::function<void(int, int)>;

  /** \brief Run the check over \p samples (at least two) on \p model with \p estimator;
      throws EstimationError if there are fewer than two samples. */
  static Result run(const ProbeModel& model, const std::vector<Sample>& samples,
                    const JointEstimator& estimator, const Progress& progress = nullptr);
  /** \brief Force magnitude that best explains \p sample at (\p E, \p nu) (see above). */
  static double predictForce(const ProbeModel& model, const Sample& sample, double E, double nu);
};

}  // namespace ompl_deform::estimation
