#include "ompl_deform/estimation/RpropEstimator.h"

#include <algorithm>
#include <cmath>

#include "ompl_deform/estimation/EstimationError.h"
#include "ompl_deform/estimation/SampleObjective.h"

namespace ompl_deform::estimation {

RpropEstimator::RpropEstimator(const Options& o) : options_(o) {
  checkEstimatorStart("Rprop", o.initialE, o.initialNu, o.nuMin, o.nuMax, o.maxIterations);
  if (!(o.etaPlus > 1 && o.etaMinus > 0 && o.etaMinus < 1))
    throw EstimationError("Rprop: need etaPlus > 1 and 0 < etaMinus < 1");
  if (!(o.initialStepE > 0 && o.initialStepNu > 0 && o.gradientE > 0 && o.gradientNu > 0))
    throw EstimationError("Rprop: steps and gradient offsets must be > 0");
  TrimmedIcp check(o.icp);
}

Estimate RpropEstimator::estimate(const ProbeModel& model, const Sample& sample,
                                  const Progress& progress) const {
  const Options& o = options_;
  const SurfaceError error(o.icp);
  SampleObjective f(model, sample, error);
  double E = o.initialE, nu = o.initialNu;
  double dE = o.initialStepE * o.initialE, dNu = o.initialStepNu;
  double err = f.error(E, nu);
  Eigen::Vector2d previous = Eigen::Vector2d::Zero();
  Estimate est;
  auto sign = [](double v) { return v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0); };
  for (est.iterations = 1; est.iterations <= o.maxIterations; ++est.iterations) {
    // Numerical gradient; E changes need no new FEM solve (SampleObjective's cache).
    const double hE = o.gradientE * E;
    const double gE = (f.error(E + hE, nu) - f.error(E - hE, nu)) / (2 * hE);
    const double nuHi = std::min(nu + o.gradientNu, o.nuMax);
    const double nuLo = std::max(nu - o.gradientNu, o.nuMin);
    const double gNu = (f.error(E, nuHi) - f.error(E, nuLo)) / (nuHi - nuLo);
    const Eigen::Vector2d g(gE, gNu);
    // Eq. 4.6: adapt the step sizes from the gradient signs.
    if (g[0] * previous[0] > 0) dE *= o.etaPlus;
    if (g[0] * previous[0] < 0) dE *= o.etaMinus;
    if (g[1] * previous[1] > 0) dNu *= o.etaPlus;
    if (g[1] * previous[1] < 0) dNu *= o.etaMinus;
    previous = g;
    dE = std::min(dE, 0.5 * E);  // keep E positive
    const double nextE = E - sign(g[0]) * dE;
    const double nextNu = std::clamp(nu - sign(g[1]) * dNu, o.nuMin, o.nuMax);
    const double nextErr = f.error(nextE, nextNu);
    const bool flat = o.errorTolerance > 0 && std::abs(nextErr - err) < o.errorTolerance;
    E = nextE;
    nu = nextNu;
    err = nextErr;
    est.history.emplace_back(E, nu, err);
    if (progress) progress(est.iterations, E, nu, err);
    if (flat || (dE < o.stepE * E && dNu < o.stepNu)) {
      est.converged = true;
      break;
    }
  }
  est.iterations = std::min(est.iterations, o.maxIterations);
  est.youngsModulus = E;
  est.poissonRatio = nu;
  est.mse = err;
  est.solves = f.solves();
  return est;
}

}  // namespace ompl_deform::estimation
