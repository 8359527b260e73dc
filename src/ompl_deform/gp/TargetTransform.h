#pragma once
#include <Eigen/Core>
#include <cmath>
#include <string>

#include "ompl_deform/gp/Prediction.h"

namespace ompl_deform::gp {

/** \brief Output warp of a cost model. Deformation costs are heavy-tailed (on the project's
    data sets the top 1 % of rows carry about half of the variance), so a GP on the raw costs
    spends its likelihood on a few rows. With the log target the GPs model
    z = log(1 + y / c) instead (c > 0: a cost scale, by default the median non-zero training
    cost); a Gaussian prediction N(m, s^2) of z is mapped back to cost units as a lognormal:

    - back-transform "median" (default): mean c (e^m - 1), the median of the cost, robust when
      s^2 is large;
    - back-transform "mean": c (e^(m + s^2 / 2) - 1), the mean minimising the expected squared
      error if the Gaussian is right, but exponential in s^2;
    - variance (both): c^2 e^(2 m + s^2) (e^(s^2) - 1), the lognormal variance.

    Why median: in cross-validation on the shipped data sets the two back-transforms score
    alike (benchmarks/gp/gp_warp_cv; figures: docs/performance.md), and the median cannot
    blow up when s^2 is large, whereas the mean grows as e^(s^2 / 2), e.g. far from the data
    or with poorly trained hyperparameters. Use "mean" when an unbiased estimate of the
    expected cost matters more than robustness.

    The transform "none" is the identity (mean m, variance s^2). Copyable, immutable and thread
    safe. */
class TargetTransform {
 public:
  /** \brief Kind of warp. */
  enum class Kind { None, Log };
  /** \brief How a log-target prediction is mapped back to a cost. */
  enum class BackTransform { Median, Mean };

  /** \brief The identity ("none"). */
  TargetTransform() = default;
  /** \brief A transform of \p kind with scale \p scale (> 0 for Log) and \p back. */
  TargetTransform(Kind kind, double scale, BackTransform back = BackTransform::Median);
  /** \brief Transform named \p target ("none", "log") with back-transform named \p back
      ("median", "mean") for training costs \p costs: a \p scale <= 0 becomes the median of
      the non-zero entries of \p costs. Throws GpError naming the option on bad names, on
      negative costs or when no cost is positive. */
  static TargetTransform fit(const std::string& target, const std::string& back,
                             const Eigen::VectorXd& costs, double scale = 0);

  /** \brief z = g(y) for a cost \p y >= 0. */
  double forward(double y) const;
  /** \brief Cost-unit prediction of a Gaussian N(\p m, \p s2) of z (mean unclamped). */
  Prediction backward(double m, double s2) const {
    if (kind_ == Kind::None) return {m, s2};
    const double e2 = std::exp(2.0 * m + s2);
    const double mean =
        back_ == BackTransform::Median ? scale_ * std::expm1(m) : scale_ * std::expm1(m + 0.5 * s2);
    return {mean, scale_ * scale_ * e2 * std::expm1(s2)};
  }

  /** \brief Kind. */
  Kind kind() const { return kind_; }
  /** \brief c (1 for None). */
  double scale() const { return scale_; }
  /** \brief Back-transform of the log target. */
  BackTransform backTransform() const { return back_; }
  /** \brief "none" or "log". */
  std::string name() const { return kind_ == Kind::Log ? "log" : "none"; }
  /** \brief "median" or "mean". */
  std::string backTransformName() const { return back_ == BackTransform::Mean ? "mean" : "median"; }
  /** \brief Kind named \p s ("none", "log"); throws GpError naming option 'target'. */
  static Kind kindFromString(const std::string& s);
  /** \brief Back-transform named \p s ("median", "mean"); throws GpError naming option
      'back_transform'. */
  static BackTransform backTransformFromString(const std::string& s);

 private:
  Kind kind_ = Kind::None;
  double scale_ = 1.0;
  BackTransform back_ = BackTransform::Median;
};

}  // namespace ompl_deform::gp
