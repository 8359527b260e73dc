#pragma once
#include <Eigen/Core>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ompl_deform::gp {

class Kernel;
/** \brief Shared pointer to a kernel. */
using KernelPtr = std::shared_ptr<Kernel>;
/** \brief Row-major dense matrix: one contiguous point per row. */
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/** \brief Covariance function k(a, b) over feature vectors (rows of a matrix), with
    hyperparameters kept as logarithms so that optimisation is unconstrained in sign.

    Evaluation goes through a "prepared" representation: prepare() maps feature rows once to
    rows in which the kernel is cheap (scaled points for squared exponentials, normalised
    augmented points for the neural-network kernel). Training sets are prepared once, so a
    local GP only gathers rows. All const methods are thread safe. */
class Kernel {
 public:
  virtual ~Kernel() = default;
  /** \brief Kernel name as stored in model files ("trajectory_se", "se_ard", "nn"). */
  virtual std::string name() const = 0;
  /** \brief Names of the log-hyperparameters, in order. */
  virtual std::vector<std::string> paramNames() const = 0;
  /** \brief Current log-hyperparameters. */
  const Eigen::VectorXd& logParams() const { return logParams_; }
  /** \brief Set the log-hyperparameters; throws GpError on a size mismatch or non-finite
      value. */
  void setLogParams(const Eigen::VectorXd& p);
  /** \brief Number of hyperparameters. */
  int numParams() const { return static_cast<int>(logParams_.size()); }
  /** \brief Feature dimension the kernel expects. */
  int featureDim() const { return featureDim_; }
  /** \brief Signal variance sigma_f^2. */
  double signalVariance() const;

  /** \brief Map feature rows (n x featureDim) to prepared rows. */
  virtual RowMatrix prepare(const Eigen::MatrixXd& x) const = 0;
  /** \brief k between two prepared rows of length \p q. */
  virtual double evalPrepared(const double* a, const double* b, int q) const = 0;
  /** \brief Gram matrix of prepared rows (n x n). */
  virtual void gramPrepared(const RowMatrix& p, Eigen::MatrixXd& k) const;
  /** \brief Gram matrix of prepared rows with at least its lower triangle filled (local GPs
      factorise only that); defaults to gramPrepared(). */
  virtual void gramLowerPrepared(const RowMatrix& p, Eigen::MatrixXd& k) const {
    gramPrepared(p, k);
  }
  /** \brief Lower triangle (diagonal included) of the Gram matrix of prepared rows into the
      column-major buffer \p k with leading dimension \p ldk >= n; nothing else is written.
      Defaults to gramLowerPrepared() and a copy. */
  virtual void gramLowerInto(const RowMatrix& p, double* k, int ldk) const;
  /** \brief Cross covariances between prepared rows \p p and one prepared row \p q. */
  virtual void crossPrepared(const RowMatrix& p, const double* q, Eigen::VectorXd& k) const;
  /** \brief k(x, x) for a prepared row. */
  virtual double selfPrepared(const double* a, int q) const { return evalPrepared(a, a, q); }

  /** \brief Gram matrix of feature rows (convenience; prepares internally). */
  Eigen::MatrixXd gram(const Eigen::MatrixXd& x) const;
  /** \brief k(a, b) for two feature vectors (convenience; slow). */
  double eval(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;

  /** \brief g_k = sum_ij W_ij dK_ij / d logParam_k for feature rows \p x and a symmetric
      weight matrix \p w; with W = alpha alpha^T - K^-1 this gives twice the gradient of the
      log marginal likelihood (Eq. 5.15). */
  virtual Eigen::VectorXd gradientTrace(const Eigen::MatrixXd& x,
                                        const Eigen::MatrixXd& w) const = 0;

  /** \brief Points whose Euclidean distance ranks neighbors for local GPs and IDW. */
  virtual Eigen::MatrixXd neighborPoints(const Eigen::MatrixXd& x) const = 0;

  /** \brief Data-driven starting log-hyperparameters for feature rows \p x and targets
      \p y (centred). */
  virtual Eigen::VectorXd initialLogParams(const Eigen::MatrixXd& x,
                                           const Eigen::VectorXd& y) const = 0;
  /** \brief Lower and upper bounds of the log-hyperparameters for the optimiser. */
  virtual void logParamBounds(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                              Eigen::VectorXd& lower, Eigen::VectorXd& upper) const;

  /** \brief Deep copy. */
  virtual KernelPtr clone() const = 0;
  /** \brief JSON description: name, options, parameter names and log values. */
  virtual nlohmann::json toJson() const;
  /** \brief Rebuild a kernel from toJson(); throws GpError naming the missing field. */
  static KernelPtr fromJson(const nlohmann::json& j);

 protected:
  /** \brief Construct with the feature dimension and number of hyperparameters. */
  Kernel(int featureDim, int numParams);
  /** \brief Called after the parameters changed (cache derived values). */
  virtual void paramsChanged() {}
  /** \brief Log-hyperparameters; the last one is always log sigma_f. */
  Eigen::VectorXd logParams_;
  /** \brief Feature dimension. */
  int featureDim_;
};

}  // namespace ompl_deform::gp
