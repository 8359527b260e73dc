#pragma once
#include <functional>

#include "ompl_deform/estimation/Estimate.h"
#include "ompl_deform/estimation/ProbeModel.h"
#include "ompl_deform/estimation/Sample.h"
#include "ompl_deform/estimation/SurfaceError.h"

namespace ompl_deform::estimation {

/** \brief Algorithm 1 of the thesis: per-sample estimate of (E, nu) by Rprop (Eq. 4.6).

    Each iteration takes the sign of the numerical gradient of Err (central differences,
    Eq. 4.5 after Trimmed ICP), moves each parameter by its own step against it, grows a
    step by etaPlus while its gradient sign persists and shrinks it by etaMinus when the sign
    flips. Stops when the error changes by less than errorTolerance, when both steps fall
    below their tolerances, or after maxIterations. */
class RpropEstimator {
 public:
  /** \brief Parameters. */
  struct Options {
    /** \brief Initial Young's modulus (Pa). */
    double initialE = 5000;
    /** \brief Initial Poisson ratio. */
    double initialNu = 0.2;
    /** \brief Initial step of E relative to initialE. */
    double initialStepE = 0.2;
    /** \brief Initial step of nu. */
    double initialStepNu = 0.05;
    /** \brief Step growth and shrink factors (thesis: 1.2, 0.5). */
    double etaPlus = 1.2, etaMinus = 0.5;
    /** \brief Stop when |Err_{i+1} - Err_i| is below this (m^2; 0 disables). */
    double errorTolerance = 0;
    /** \brief Stop when the E step is below this times E and the nu step below stepNu. */
    double stepE = 1e-4, stepNu = 1e-4;
    /** \brief Relative E and absolute nu offsets of the central differences. */
    double gradientE = 1e-4, gradientNu = 1e-4;
    /** \brief Bounds of the Poisson ratio. */
    double nuMin = 0.0, nuMax = 0.49;
    /** \brief Most iterations. */
    int maxIterations = 200;
    /** \brief ICP options (trimming 80 %). */
    TrimmedIcp::Options icp;
  };
  /** \brief Called after each iteration with (iteration, E, nu, error). */
  using Progress = std::function<void(int, double, double, double)>;

  /** \brief Estimator with \p options; throws EstimationError if they are invalid. */
  explicit RpropEstimator(const Options& options);
  /** \brief Estimate (E, nu) from \p sample on \p model (no confidence intervals: see
      JointEstimator::intervals). */
  Estimate estimate(const ProbeModel& model, const Sample& sample,
                    const Progress& progress = nullptr) const;

 private:
  Options options_;
};

}  // namespace ompl_deform::estimation
