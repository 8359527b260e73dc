#pragma once
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <memory>

#include "ompl_deform/gp/Kernel.h"
#include "ompl_deform/gp/Prediction.h"

namespace ompl_deform::gp {

/** \brief Exact GP regression with a constant mean (the training mean) and Gaussian noise:
    Cholesky-based mean and variance (Eq. 5.12-5.13) and log marginal likelihood with its
    gradient in the log-hyperparameters (Eq. 5.14-5.15).

    Factorisations that fail are retried with a growing diagonal jitter (1e-10 to 1e-4 of the
    mean diagonal); if all fail a GpError names the matrix size. Prediction is const and
    thread safe. */
class ExactGp {
 public:
  /** \brief GP with kernel \p kernel (copied) and noise standard deviation exp(logNoise). */
  ExactGp(const Kernel& kernel, double logNoise);
  /** \brief Condition on feature rows \p x and targets \p y. */
  void fit(const Eigen::MatrixXd& x, const Eigen::VectorXd& y);
  /** \brief Condition on \p x and \p y with the given constant prior mean. */
  void fit(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, double mean);
  /** \brief Predictive distribution at one feature row (unclamped mean). */
  Prediction predict(const Eigen::VectorXd& x) const;
  /** \brief Log marginal likelihood of the fitted data (Eq. 5.14). */
  double logMarginalLikelihood() const { return lml_; }
  /** \brief Jitter added to the diagonal by the last factorisation (0 if none). */
  double jitter() const { return jitter_; }
  /** \brief The kernel. */
  const Kernel& kernel() const { return *kernel_; }
  /** \brief log sigma_n. */
  double logNoise() const { return logNoise_; }
  /** \brief Number of training points. */
  int size() const { return static_cast<int>(alpha_.size()); }
  /** \brief Lower Cholesky factor of K + (sigma_n^2 + jitter) I. */
  const Eigen::MatrixXd& choleskyFactor() const { return lower_; }
  /** \brief alpha = (K + sigma_n^2 I)^-1 (y - mean). */
  const Eigen::VectorXd& alpha() const { return alpha_; }
  /** \brief Constant prior mean (training mean). */
  double mean() const { return mean_; }
  /** \brief Restore a fitted state (model files): prepared training rows, factor, alpha. */
  void restore(const Eigen::MatrixXd& x, double mean, Eigen::MatrixXd lower, Eigen::VectorXd alpha);

  /** \brief Log marginal likelihood of zero-mean targets \p y at feature rows \p x for
      \p kernel and noise; if \p grad is given, fills the gradient in
      [kernel log-params, log sigma_n], with up to \p threads threads for n >= 256 (0: all
      cores, at most 4). Throws GpError if factorisation fails. */
  static double logMarginalLikelihood(const Kernel& kernel, double logNoise,
                                      const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                                      Eigen::VectorXd* grad = nullptr, int threads = 0);
  /** \brief Factorise \p k in place, adding jitter on failure; returns the jitter used. */
  static double factorise(Eigen::MatrixXd& k, Eigen::LLT<Eigen::MatrixXd>& llt);

 private:
  KernelPtr kernel_;
  double logNoise_;
  RowMatrix prepared_;
  Eigen::MatrixXd lower_;
  Eigen::VectorXd alpha_;
  double mean_ = 0, lml_ = 0, jitter_ = 0;
};

/** \brief Shared pointer to an exact GP. */
using ExactGpPtr = std::shared_ptr<ExactGp>;

}  // namespace ompl_deform::gp
