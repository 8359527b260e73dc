#include "ompl_deform/navigation/BeamModel.h"

#include <cmath>

#include "ompl_deform/navigation/NavigationError.h"

namespace ompl_deform::navigation {

BeamModel::BeamModel(const Parameters& params, double maxRange) : p_(params), maxRange_(maxRange) {
  const double w[4] = {p_.zHit, p_.zShort, p_.zMax, p_.zRand};
  for (double v : w)
    if (!(v >= 0)) throw NavigationError("beam model: mixture weights must be >= 0");
  if (std::abs(w[0] + w[1] + w[2] + w[3] - 1) > 1e-9)
    throw NavigationError("beam model: zHit + zShort + zMax + zRand must be 1");
  if (!(p_.sigmaHit > 0) || !(p_.lambdaShort > 0) || !(maxRange > 0))
    throw NavigationError("beam model: sigmaHit, lambdaShort and the max range must be positive");
}

double BeamModel::probability(double z, double expected) const {
  const double zs = std::min(expected, maxRange_);
  double p = 0;
  if (z >= 0 && z <= maxRange_) {
    const double s = p_.sigmaHit;
    // Normaliser of the Gaussian truncated to [0, zmax].
    const double eta = 0.5 * (std::erf((maxRange_ - zs) / (s * std::sqrt(2.0))) -
                              std::erf((0 - zs) / (s * std::sqrt(2.0))));
    if (eta > 0)
      p += p_.zHit * std::exp(-0.5 * (z - zs) * (z - zs) / (s * s)) / (s * std::sqrt(2 * M_PI)) /
           eta;
    if (z <= zs && zs > 0)
      p += p_.zShort * p_.lambdaShort * std::exp(-p_.lambdaShort * z) /
           (1 - std::exp(-p_.lambdaShort * zs));
    p += p_.zRand / maxRange_;
  }
  if (z >= maxRange_) p += p_.zMax;
  return p;
}

}  // namespace ompl_deform::navigation
