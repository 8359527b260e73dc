#include "ompl_deform/estimation/Estimate.h"

#include <cmath>

#include "ompl_deform/estimation/EstimationError.h"

namespace ompl_deform::estimation {

void checkEstimatorStart(const std::string& who, double E0, double nu0, double nuMin, double nuMax,
                         int maxIterations) {
  if (!(E0 > 0) || !std::isfinite(E0))
    throw EstimationError(who + ": initial E must be finite and > 0");
  if (!(nuMin >= 0 && nuMin < nuMax && nuMax < 0.5))
    throw EstimationError(who + ": need 0 <= nuMin < nuMax < 0.5");
  if (!(nu0 >= nuMin && nu0 <= nuMax))
    throw EstimationError(who + ": initial nu outside [nuMin, nuMax]");
  if (maxIterations < 1) throw EstimationError(who + ": maxIterations < 1");
}

}  // namespace ompl_deform::estimation
