#include "ompl_deform/gp/Metrics.h"

#include <algorithm>
#include <cmath>

#include "ompl_deform/gp/GpError.h"

namespace ompl_deform::gp {

Scores Metrics::score(const Eigen::VectorXd& y, const Eigen::VectorXd& mean,
                      const Eigen::VectorXd& variance, double trainMean, double trainVariance) {
  const int n = static_cast<int>(y.size());
  if (n == 0 || mean.size() != n || variance.size() != n)
    throw GpError("Metrics::score: " + std::to_string(n) + " targets, " +
                  std::to_string(mean.size()) + " means, " + std::to_string(variance.size()) +
                  " variances");
  const double vy = std::max((y.array() - y.mean()).square().mean(), 1e-300);
  const double floor = 1e-12 * vy, tv = std::max(trainVariance, floor);
  Scores s;
  double se = 0, ll = 0;
  for (int i = 0; i < n; ++i) {
    const double e = y[i] - mean[i], v = std::max(variance[i], floor);
    s.mae += std::abs(e);
    se += e * e;
    const double t = y[i] - trainMean;
    ll += 0.5 * std::log(2 * M_PI * v) + e * e / (2 * v) -
          (0.5 * std::log(2 * M_PI * tv) + t * t / (2 * tv));
  }
  s.mae /= n;
  s.smse = se / n / vy;
  s.msll = ll / n;
  return s;
}

Interval Metrics::interval(const std::vector<double>& v) {
  Interval r;
  const int n = static_cast<int>(v.size());
  if (n == 0) return r;
  for (double x : v) r.mean += x;
  r.mean /= n;
  if (n < 2) return r;
  double s = 0;
  for (double x : v) s += (x - r.mean) * (x - r.mean);
  const double sd = std::sqrt(s / (n - 1));
  // Two-sided 97.5 % Student-t quantiles for 1..30 degrees of freedom, then normal.
  static const double t[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                             2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                             2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  const double q = n - 1 <= 30 ? t[n - 2] : 1.96;
  r.halfWidth = q * sd / std::sqrt(static_cast<double>(n));
  return r;
}

}  // namespace ompl_deform::gp
