#include "ompl_deform/estimation/SampleObjective.h"

#include <cmath>

#include "ompl_deform/estimation/EstimationError.h"

namespace ompl_deform::estimation {

SampleObjective::SampleObjective(const ProbeModel& model, const Sample& sample,
                                 const SurfaceError& error)
    : model_(model), sample_(sample), error_(error) {
  model.checkSample(sample);
  contact_ = sample.contact;
  loads_ = model.contactLoad(sample.contact, sample.force, sample.name);
}

void SampleObjective::setContact(const Eigen::Vector3d& contact) {
  loads_ = model_.contactLoad(contact, sample_.force, sample_.name);
  contact_ = contact;
  cachedNu_ = -1;
}

Eigen::VectorXd SampleObjective::displacement(double E, double nu) {
  if (!(E > 0) || !std::isfinite(E))
    throw EstimationError(sample_.name + ": Young's modulus must be finite and > 0");
  if (nu != cachedNu_) {
    unit_ = model_.solveLoads(1.0, nu, loads_);
    cachedNu_ = nu;
    ++solves_;
  }
  return unit_ / E;
}

SurfaceError::Result SampleObjective::evaluate(double E, double nu,
                                               std::vector<Eigen::Vector3d>* simulated) {
  const PointIndex index(model_.surfacePositions(displacement(E, nu)));
  SurfaceError::Result r = error_.evaluate(sample_.points, index, registration_);
  registration_ = r.icp.transform;
  if (simulated) *simulated = index.points();
  return r;
}

}  // namespace ompl_deform::estimation
