#include "ompl_deform/estimation/SampleObjective.h"

#include <cmath>

#include "ompl_deform/estimation/EstimationError.h"

namespace ompl_deform::estimation {

SampleObjective::SampleObjective(const ProbeModel& model, const Sample& sample,
                                 const SurfaceError& error)
    : model_(model), sample_(sample), error_(error) {
  model.checkSample(sample);
  node_ = model.contactNode(sample.contact, sample.name);
}

Eigen::VectorXd SampleObjective::displacement(double E, double nu) {
  if (!(E > 0) || !std::isfinite(E))
    throw EstimationError(sample_.name + ": Young's modulus must be finite and > 0");
  if (nu != cachedNu_) {
    unit_ = model_.displacement(1.0, nu, node_, sample_.force);
    cachedNu_ = nu;
    ++solves_;
  }
  return unit_ / E;
}

SurfaceError::Result SampleObjective::evaluate(double E, double nu) {
  const PointIndex simulated(model_.surfacePositions(displacement(E, nu)));
  return error_.evaluate(sample_.points, simulated);
}

}  // namespace ompl_deform::estimation
