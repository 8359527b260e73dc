#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>

#include "ompl_deform/gp/Kernel.h"

namespace ompl_deform::gp {

/** \brief Options of hyperparameter training. */
struct TrainOptions {
  /** \brief Optimiser runs from different starts (the first is the data-driven start). */
  int restarts = 3;
  /** \brief Restarts run on a random subset of at most this many rows, then the best is
      polished on all rows (keeps 1,000-row training to seconds). */
  int restartSubset = 300;
  /** \brief L-BFGS-B iterations per restart. */
  int maxIterations = 150;
  /** \brief L-BFGS-B iterations of the final polish on all rows. */
  int polishIterations = 8;
  /** \brief Stop restarting once a restart reaches the optimum an earlier one found (log
      marginal likelihood within 1e-4 relative + 0.1, every log-hyperparameter within 0.1). */
  bool stopWhenConverged = true;
  /** \brief Threads (0: all cores): restarts run side by side, each single-threaded, and
      evaluations on more than 255 rows (the polish) split their inverse over the threads.
      The result does not depend on it: restarts are started, compared and stopped in
      order. */
  int threads = 0;
  /** \brief Lower bound of sigma_n relative to the RMS of the targets (the upper bound is the
      RMS). The default 0.1 (noise variance >= 1 % of the targets' variance) lies below the
      repeatability of the simulated costs (benchmarks/cost/cost_roughness) and keeps the
      optimiser out of the interpolating optimum (sigma_n -> 0, short length-scales) that the
      log marginal likelihood of 1,000 sparse rows often prefers and that local GPs on the
      dense full set predict worse from. Smaller values let the noise shrink towards
      interpolation, larger ones smooth more. The cross-validated figures behind the default
      are in docs/performance.md. */
  double minNoiseRatio = 0.1;
  /** \brief Seed of restart starts and subsets. */
  std::uint64_t seed = 1;
  /** \brief Called with one line per stage (may be empty). */
  std::function<void(const std::string&)> progress;
};

/** \brief What training did. */
struct TrainResult {
  /** \brief Log marginal likelihood at the data-driven start, on all rows. */
  double initialLml = 0;
  /** \brief Log marginal likelihood at the result, on all rows. */
  double finalLml = 0;
  /** \brief Restarts run (fewer than asked if stopWhenConverged cut them short). */
  int restartsRun = 0;
  /** \brief Objective evaluations in total. */
  int evaluations = 0;
  /** \brief Factorisations that failed even with jitter (treated as a bad step). */
  int failedFactorisations = 0;
  /** \brief Wall-clock seconds. */
  double seconds = 0;
};

/** \brief Maximises the log marginal likelihood (Eq. 5.14) in the log-hyperparameters with
    LBFGS++'s L-BFGS-B (bounded, so no step leaves the range where the matrices are usable),
    with random restarts; never returns a result worse than the start. */
class HyperparameterTrainer {
 public:
  /** \brief Train \p kernel and \p logNoise in place on feature rows \p x and zero-mean
      targets \p y. If \p fixedStart, the current values are the start instead of the
      data-driven one (local re-optimisation, GPO). */
  static TrainResult train(Kernel& kernel, double& logNoise, const Eigen::MatrixXd& x,
                           const Eigen::VectorXd& y, const TrainOptions& options,
                           bool fixedStart = false);
};

}  // namespace ompl_deform::gp
