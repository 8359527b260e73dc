#include "ompl_deform/estimation/ProbingSimulator.h"

#include <cmath>

#include "ompl_deform/estimation/EstimationError.h"

namespace ompl_deform::estimation {

ProbingSimulator::ProbingSimulator(ProbeModelConstPtr model, double E, double nu,
                                   const NoiseModel& noise)
    : model_(std::move(model)), E_(E), nu_(nu), noise_(noise), rng_(noise.seed) {
  if (!model_) throw EstimationError("probing simulator: model is null");
  if (!(noise.depthSigma >= 0 && noise.forceRelative >= 0 && noise.forceAbsolute >= 0 &&
        noise.contactSigma >= 0))
    throw EstimationError("probing simulator: noise sigmas must be >= 0");
  model_->femModel(E, nu);  // validates the material
}

Sample ProbingSimulator::observe(const Eigen::VectorXd& Q, int node, const Eigen::Vector3d& force) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Sample s;
  s.name = "simulated sample " + std::to_string(++count_);
  s.points = model_->surfacePositions(Q);
  if (noise_.depth)
    for (auto& p : s.points)
      p += noise_.depthSigma * Eigen::Vector3d(normal(rng_), normal(rng_), normal(rng_));
  s.force = force;
  if (noise_.force) {
    const double f = force.norm(), sigma = noise_.forceRelative * f + noise_.forceAbsolute;
    double g;
    do g = f + sigma * normal(rng_);
    while (g < 0.01 * f);
    s.force = force * (g / f);
  }
  s.contact = model_->mesh().nodes()[node];
  if (noise_.contact) {
    const Eigen::Vector3d d = force.normalized();
    const Eigen::Vector3d u = d.unitOrthogonal(), v = d.cross(u);
    s.contact += noise_.contactSigma * (normal(rng_) * u + normal(rng_) * v);
  }
  return s;
}

std::vector<Sample> ProbingSimulator::probe(const Eigen::Vector3d& contact,
                                            const ProbeOptions& options) {
  if (!(options.step > 0 && options.maxForce > 0 && options.maxDepth > 0))
    throw EstimationError("probing: step, maxForce and maxDepth must be > 0");
  const int node = model_->contactNode(contact, "probing");
  std::vector<Sample> out;
  for (int k = 1; k * options.step <= options.maxDepth * (1 + 1e-12); ++k) {
    Eigen::Vector3d force;
    const Eigen::VectorXd Q = model_->pushDown(E_, nu_, node, k * options.step, force);
    if (force.norm() > options.maxForce) break;
    out.push_back(observe(Q, node, force));
  }
  return out;
}

Sample ProbingSimulator::sampleAtForce(const Eigen::Vector3d& contact,
                                       const Eigen::Vector3d& force) {
  if (!force.allFinite() || force.norm() == 0)
    throw EstimationError("probing: force must be finite and non-zero");
  const int node = model_->contactNode(contact, "probing");
  return observe(model_->displacement(E_, nu_, node, force), node, force);
}

}  // namespace ompl_deform::estimation
