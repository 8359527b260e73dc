#include "ompl_deform/estimation/LeaveOneOut.h"

#include <cmath>

#include "ompl_deform/estimation/EstimationError.h"
#include "ompl_deform/estimation/SampleObjective.h"

namespace ompl_deform::estimation {

double LeaveOneOut::predictForce(const ProbeModel& model, const Sample& sample, double E,
                                 double nu) {
  const SurfaceError error;
  SampleObjective f(model, sample, error);
  // Golden-section search of the error over ln E.
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  double a = std::log(E / 10), b = std::log(E * 10);
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = f.error(std::exp(x1), nu), f2 = f.error(std::exp(x2), nu);
  for (int it = 0; it < 60 && b - a > 1e-6; ++it) {
    if (f1 < f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - g * (b - a);
      f1 = f.error(std::exp(x1), nu);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + g * (b - a);
      f2 = f.error(std::exp(x2), nu);
    }
  }
  const double fit = std::exp(0.5 * (a + b));
  return sample.force.norm() * E / fit;
}

LeaveOneOut::Result LeaveOneOut::run(const ProbeModel& model, const std::vector<Sample>& samples,
                                     const JointEstimator& estimator, const Progress& progress) {
  if (samples.size() < 2)
    throw EstimationError("leave-one-out: needs at least two samples, got " +
                          std::to_string(samples.size()));
  Result out;
  const SurfaceError error;
  for (size_t k = 0; k < samples.size(); ++k) {
    std::vector<Sample> others;
    for (size_t j = 0; j < samples.size(); ++j)
      if (j != k) others.push_back(samples[j]);
    Row row;
    row.estimate = estimator.estimate(model, others);
    const double E = row.estimate.youngsModulus, nu = row.estimate.poissonRatio;
    row.measuredForce = samples[k].force.norm();
    row.predictedForce = predictForce(model, samples[k], E, nu);
    row.relativeForceError = (row.predictedForce - row.measuredForce) / row.measuredForce;
    SampleObjective f(model, samples[k], error);
    row.displacementRms = std::sqrt(f.error(E, nu));
    out.meanAbsRelativeForceError += std::abs(row.relativeForceError);
    out.rmsRelativeForceError += row.relativeForceError * row.relativeForceError;
    out.rmsDisplacement += row.displacementRms * row.displacementRms;
    out.rows.push_back(row);
    if (progress) progress(static_cast<int>(k + 1), static_cast<int>(samples.size()));
  }
  const double n = static_cast<double>(samples.size());
  out.meanAbsRelativeForceError /= n;
  out.rmsRelativeForceError = std::sqrt(out.rmsRelativeForceError / n);
  out.rmsDisplacement = std::sqrt(out.rmsDisplacement / n);
  return out;
}

}  // namespace ompl_deform::estimation
