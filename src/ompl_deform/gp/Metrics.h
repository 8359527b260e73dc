#pragma once
#include <Eigen/Core>
#include <vector>

namespace ompl_deform::gp {

/** \brief Prediction scores of thesis 5.5: MAE, sMSE (Eq. 5.18), MSLL (Eq. 5.19-5.20). */
struct Scores {
  /** \brief Mean absolute error. */
  double mae = 0;
  /** \brief Standardised mean squared error: MSE / var(y_test). */
  double smse = 0;
  /** \brief Mean standardised log loss: NLPD minus that of N(training mean, training var). */
  double msll = 0;
};

/** \brief Mean and half-width of a 95 % confidence interval (Student t). */
struct Interval {
  /** \brief Sample mean. */
  double mean = 0;
  /** \brief Half-width of the 95 % interval (0 for one sample). */
  double halfWidth = 0;
};

/** \brief Error metrics of predictions against held-out targets. */
class Metrics {
 public:
  /** \brief Scores of predictive means \p mean and variances \p variance (noise included)
      for targets \p y; \p trainMean and \p trainVariance define the trivial model. Variances
      are floored at 1e-12 var(y) so that the log loss stays finite. */
  static Scores score(const Eigen::VectorXd& y, const Eigen::VectorXd& mean,
                      const Eigen::VectorXd& variance, double trainMean, double trainVariance);
  /** \brief Mean and 95 % Student-t interval of \p values. */
  static Interval interval(const std::vector<double>& values);
};

}  // namespace ompl_deform::gp
