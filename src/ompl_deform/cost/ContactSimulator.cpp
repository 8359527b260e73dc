#include "ompl_deform/cost/ContactSimulator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ompl_deform/cost/SpatialHash.h"

namespace ompl_deform::cost {

void ContactSettings::validate() const {
  auto positive = [](double v, const char* name) {
    if (!(v > 0) || !std::isfinite(v))
      throw std::invalid_argument(std::string("contact settings: ") + name + " must be > 0");
  };
  positive(stepLength, "step_length");
  positive(referenceStep, "reference_step");
  positive(speed, "speed");
  positive(solverTolerance, "solver_tolerance");
  positive(maxTimeStep, "max_time_step");
  if (!(settleTolerance >= 0))
    throw std::invalid_argument("contact settings: settle_tolerance must be >= 0");
  if (!std::isfinite(massDamping) || !std::isfinite(stiffnessDamping))
    throw std::invalid_argument("contact settings: damping must be finite");
}

double TrajectoryResult::costAt(double l) const {
  double c = 0;
  for (size_t i = 0; i < arcLength.size() && arcLength[i] <= l + 1e-12; ++i) c = cumulativeCost[i];
  return c;
}

ContactSimulator::ContactSimulator(DeformableObjectPtr object, const RobotShape& robot,
                                   const ContactSettings& settings)
    : object_(std::move(object)), robot_(robot), settings_(settings) {
  if (!object_) throw std::invalid_argument("ContactSimulator: object is null");
  settings_.validate();
  fem::Material mat = object_->material;
  if (settings_.massDamping >= 0) mat.massDamping = settings_.massDamping;
  if (settings_.stiffnessDamping >= 0) mat.stiffnessDamping = settings_.stiffnessDamping;
  model_ = std::make_shared<fem::FemModel>(std::make_shared<fem::TetMesh>(object_->mesh), mat);
  std::tie(lo_, hi_) = object_->mesh.bounds();
  const auto& p = object_->mesh.nodes();
  for (const auto& t : object_->mesh.surface())
    for (int k = 0; k < 3; ++k) maxEdge_ = std::max(maxEdge_, (p[t[k]] - p[t[(k + 1) % 3]]).norm());
}

bool ContactSimulator::robotNearObject(const Eigen::Vector3d& p, double margin) const {
  const Eigen::Vector3d h = robot_.halfExtents() + Eigen::Vector3d::Constant(margin);
  const auto [zLo, zHi] = robot_.zRange();
  const Eigen::Vector3d rlo(p.x() - h.x(), p.y() - h.y(), p.z() + zLo - margin);
  const Eigen::Vector3d rhi(p.x() + h.x(), p.y() + h.y(), p.z() + zHi + margin);
  return (rlo.array() <= hi_.array()).all() && (rhi.array() >= lo_.array()).all();
}

bool ContactSimulator::mayTouch(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  // Inflate by the longest surface edge: a node-only test cannot miss a face farther away.
  const double margin = maxEdge_;
  const Eigen::Vector3d d = b - a;
  const double len2 = d.squaredNorm();
  const bool planar = robot_.type() == RobotShape::Type::Cylinder;
  const auto [zLo, zHi] = robot_.zRange();
  const double reach = (planar ? robot_.planarRadius() : robot_.boundingRadius()) + margin;
  for (const auto& x : object_->mesh.nodes()) {
    const double t = len2 > 0 ? std::clamp((x - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    const Eigen::Vector3d c = a + t * d;
    if (planar) {
      // The body spans [z + zLo, z + zHi]; a and b share z in the planar (2D) case.
      const double zr = x.z() - c.z();
      if (zr < zLo - margin || zr > zHi + margin) continue;
      if ((x - c).head<2>().norm() <= reach) return true;
    } else if ((x - c).norm() <= reach) {
      return true;
    }
  }
  return false;
}

TrajectoryResult ContactSimulator::simulate(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                            std::vector<Eigen::VectorXd>* frames) const {
  if (!a.allFinite() || !b.allFinite())
    throw std::invalid_argument("ContactSimulator: trajectory end points must be finite");
  TrajectoryResult r;
  const double length = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length / settings_.stepLength - 1e-9)));
  const double step = length / steps;
  const double scale = step / settings_.referenceStep;
  r.arcLength.resize(steps);
  r.cumulativeCost.assign(steps, 0.0);
  for (int k = 0; k < steps; ++k) r.arcLength[k] = step * (k + 1);
  if (!mayTouch(a, b)) return r;

  const int substeps = std::max(
      1, static_cast<int>(std::ceil(step / (settings_.speed * settings_.maxTimeStep) - 1e-9)));
  fem::DynamicSettings dyn;
  dyn.timeStep = step / settings_.speed / substeps;
  dyn.solverTolerance = settings_.solverTolerance;
  fem::DynamicSimulator sim(model_, dyn);
  sim.fixNodes(object_->fixedNodes);
  SpatialHash hash(std::max(robot_.boundingRadius(), maxEdge_), 4 * object_->mesh.numNodes() + 1);
  std::vector<int> candidates;
  const double margin = 1e-9;
  bool started = false, touchPossibleLater = true;
  double cumulative = 0;
  for (int k = 0; k < steps; ++k) {
    const Eigen::Vector3d p0 = a + (b - a) * (static_cast<double>(k) / steps);
    const Eigen::Vector3d p1 = a + (b - a) * (static_cast<double>(k + 1) / steps);
    if (!started) {
      // The object rests exactly until the robot first reaches its bounding box.
      if (!robotNearObject(p1, margin)) {
        if (frames) frames->push_back(sim.positions());
        continue;
      }
      started = true;
    }
    bool contact = false;
    for (int s = 1; s <= substeps; ++s) {
      const Eigen::Vector3d p = p0 + (p1 - p0) * (static_cast<double>(s) / substeps);
      hash.build(sim.positions());
      candidates.clear();
      const auto [zLo, zHi] = robot_.zRange();
      const Eigen::Vector3d h = robot_.halfExtents();
      hash.query(Eigen::Vector3d(p.x() - h.x(), p.y() - h.y(), p.z() + zLo),
                 Eigen::Vector3d(p.x() + h.x(), p.y() + h.y(), p.z() + zHi), candidates);
      for (int i : candidates) {
        if (sim.isFixed(i)) continue;
        Eigen::Vector3d local = sim.positions().segment<3>(3 * i) - p;
        if (robot_.pushOut(local)) {
          sim.setKinematicTarget(i, p + local);
          contact = true;
        }
      }
      sim.step();
      ++r.simulatedSteps;
    }
    const double energy = sim.elasticEnergy();
    r.peakEnergy = std::max(r.peakEnergy, energy);
    cumulative += scale * energy;
    r.cumulativeCost[k] = cumulative;
    if (contact) ++r.contactSteps;
    if (frames) frames->push_back(sim.positions());
    if (touchPossibleLater && !robotNearObject(p1, maxEdge_) && k > 0 && !mayTouch(p1, b))
      touchPossibleLater = false;
    if (!touchPossibleLater && settings_.settleTolerance > 0 &&
        energy + sim.kineticEnergy() <= settings_.settleTolerance * r.peakEnergy) {
      for (int j = k + 1; j < steps; ++j) r.cumulativeCost[j] = cumulative;
      break;
    }
  }
  r.cost = r.cumulativeCost.back();
  return r;
}

}  // namespace ompl_deform::cost
