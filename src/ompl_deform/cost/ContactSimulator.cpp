#include "ompl_deform/cost/ContactSimulator.h"
#include "ompl_deform/cost/CostError.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ompl_deform/cost/SpatialHash.h"

namespace ompl_deform::cost {

const char* contactResponseName(ContactResponse r) {
  return r == ContactResponse::Sliding ? "sliding" : "held";
}

ContactResponse contactResponseFromName(const std::string& name) {
  if (name == "sliding") return ContactResponse::Sliding;
  if (name == "held") return ContactResponse::Held;
  throw CostError("contact response '" + name + "' is unknown (sliding, held)");
}

void ContactSettings::validate() const {
  auto positive = [](double v, const char* name) {
    if (!(v > 0) || !std::isfinite(v))
      throw CostError(std::string("contact settings: ") + name + " must be > 0");
  };
  positive(stepLength, "step_length");
  positive(referenceStep, "reference_step");
  positive(speed, "speed");
  positive(solverTolerance, "solver_tolerance");
  positive(maxTimeStep, "max_time_step");
  if (!(settleTolerance >= 0)) throw CostError("contact settings: settle_tolerance must be >= 0");
  if (!std::isfinite(massDamping) || !std::isfinite(stiffnessDamping))
    throw CostError("contact settings: damping must be finite");
}

double TrajectoryResult::costAt(double l) const {
  double c = 0;
  for (size_t i = 0; i < arcLength.size() && arcLength[i] <= l + 1e-12; ++i) c = cumulativeCost[i];
  return c;
}

ContactSimulator::ContactSimulator(DeformableObjectConstPtr object, const RobotShape& robot,
                                   const ContactSettings& settings)
    : object_(std::move(object)), robot_(robot), settings_(settings) {
  if (!object_) throw CostError("ContactSimulator: object is null");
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

namespace {

// Arc-length parametrisation of a polyline.
class Polyline {
 public:
  explicit Polyline(const std::vector<Eigen::Vector3d>& points) : points_(points) {
    cum_.assign(points.size(), 0.0);
    for (size_t i = 1; i < points.size(); ++i)
      cum_[i] = cum_[i - 1] + (points[i] - points[i - 1]).norm();
  }
  double length() const { return cum_.back(); }
  bool straight() const { return points_.size() == 2; }
  // Segment index j with cum_[j] <= t < cum_[j + 1] (the last segment at the end).
  size_t segmentAt(double t) const {
    const auto it = std::upper_bound(cum_.begin(), cum_.end(), t);
    const size_t j = it == cum_.begin() ? 0 : static_cast<size_t>(it - cum_.begin()) - 1;
    return std::min(j, points_.size() - 2);
  }
  Eigen::Vector3d at(double t) const {
    if (t <= 0) return points_.front();
    if (t >= length()) return points_.back();
    const size_t j = segmentAt(t);
    const double len = cum_[j + 1] - cum_[j];
    if (!(len > 0)) return points_[j + 1];
    return points_[j] + (points_[j + 1] - points_[j]) * ((t - cum_[j]) / len);
  }

 private:
  const std::vector<Eigen::Vector3d>& points_;
  std::vector<double> cum_;  // arc length at each vertex
};

// The path cut into steps of equal arc length as the simulation does.
struct Steps {
  Steps(const std::vector<Eigen::Vector3d>& points, double stepLength) : path(points) {
    steps = std::max(1, static_cast<int>(std::ceil(path.length() / stepLength - 1e-9)));
    step = path.length() / steps;
  }
  // Robot position after k steps; a straight path keeps simulate()'s arithmetic exactly.
  Eigen::Vector3d point(const std::vector<Eigen::Vector3d>& points, int k) const {
    if (path.straight())
      return points.front() + (points.back() - points.front()) * (static_cast<double>(k) / steps);
    return k >= steps ? points.back() : path.at(step * k);
  }
  Polyline path;
  int steps = 1;
  double step = 0;
};

void checkPath(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 2)
    throw CostError("ContactSimulator::simulatePath: need >= 2 points, got " +
                    std::to_string(points.size()));
  for (size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite())
      throw CostError("ContactSimulator::simulatePath: point " + std::to_string(i) +
                      " is not finite");
}

}  // namespace

std::vector<Eigen::Vector3d> ContactSimulator::stepPoints(
    const std::vector<Eigen::Vector3d>& points) const {
  checkPath(points);
  const Steps s(points, settings_.stepLength);
  std::vector<Eigen::Vector3d> out;
  out.reserve(s.steps);
  for (int k = 1; k <= s.steps; ++k) out.push_back(s.point(points, k));
  return out;
}

bool ContactSimulator::mayTouchPath(const std::vector<Eigen::Vector3d>& points, std::size_t segment,
                                    const Eigen::Vector3d& from) const {
  if (mayTouch(from, points[segment + 1])) return true;
  for (size_t j = segment + 1; j + 1 < points.size(); ++j)
    if (mayTouch(points[j], points[j + 1])) return true;
  return false;
}

TrajectoryResult ContactSimulator::simulate(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                            std::vector<Eigen::VectorXd>* frames) const {
  if (!a.allFinite() || !b.allFinite())
    throw CostError("ContactSimulator: trajectory end points must be finite");
  return run({a, b}, frames);
}

TrajectoryResult ContactSimulator::simulatePath(const std::vector<Eigen::Vector3d>& points,
                                                std::vector<Eigen::VectorXd>* frames) const {
  checkPath(points);
  return run(points, frames);
}

TrajectoryResult ContactSimulator::run(const std::vector<Eigen::Vector3d>& points,
                                       std::vector<Eigen::VectorXd>* frames) const {
  const Steps cut(points, settings_.stepLength);
  const Polyline& path = cut.path;
  const bool straight = path.straight();
  const Eigen::Vector3d& a = points.front();
  TrajectoryResult r;
  const int steps = cut.steps;
  const double step = cut.step;
  const double scale = step / settings_.referenceStep;
  r.arcLength.resize(steps);
  r.cumulativeCost.assign(steps, 0.0);
  for (int k = 0; k < steps; ++k) r.arcLength[k] = step * (k + 1);
  if (!mayTouchPath(points, 0, a)) return r;

  auto stepPoint = [&](int k) { return cut.point(points, k); };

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
    const Eigen::Vector3d p0 = stepPoint(k);
    const Eigen::Vector3d p1 = stepPoint(k + 1);
    if (!started) {
      // The object rests exactly until the robot first reaches its bounding box.
      if (!robotNearObject(p1, margin)) {
        r.cumulativeCost[k] = cumulative;
        if (frames) frames->push_back(sim.positions());
        continue;
      }
      started = true;
    }
    bool contact = false;
    for (int s = 1; s <= substeps; ++s) {
      const double f = static_cast<double>(s) / substeps;
      const Eigen::Vector3d p = straight ? Eigen::Vector3d(p0 + (p1 - p0) * f)
                                         : (s == substeps ? p1 : path.at(step * (k + f)));
      hash.build(sim.positions());
      candidates.clear();
      const auto [zLo, zHi] = robot_.zRange();
      const Eigen::Vector3d h = robot_.halfExtents();
      hash.query(Eigen::Vector3d(p.x() - h.x(), p.y() - h.y(), p.z() + zLo),
                 Eigen::Vector3d(p.x() + h.x(), p.y() + h.y(), p.z() + zHi), candidates);
      for (int i : candidates) {
        if (sim.isFixed(i)) continue;
        Eigen::Vector3d local = sim.positions().segment<3>(3 * i) - p, normal;
        if (robot_.pushOut(local, &normal)) {
          if (settings_.response == ContactResponse::Sliding)
            sim.setContactPlane(i, p + local, normal);
          else
            sim.setKinematicTarget(i, p + local);
          contact = true;
        }
      }
      sim.step();
      ++r.simulatedSteps;
    }
    const double energy = sim.updateElasticEnergy();
    r.peakEnergy = std::max(r.peakEnergy, energy);
    cumulative += scale * energy;
    r.cumulativeCost[k] = cumulative;
    if (contact) ++r.contactSteps;
    if (frames) frames->push_back(sim.positions());
    const bool away = !robotNearObject(p1, maxEdge_);
    if (touchPossibleLater && away && k > 0 &&
        !mayTouchPath(points, straight ? 0 : path.segmentAt(step * (k + 1)), p1))
      touchPossibleLater = false;
    auto settled = [&] {
      return settings_.settleTolerance > 0 &&
             energy + sim.kineticEnergy() <= settings_.settleTolerance * r.peakEnergy;
    };
    if (!touchPossibleLater && settled()) {
      for (int j = k + 1; j < steps; ++j) r.cumulativeCost[j] = cumulative;
      break;
    }
    if (!straight && away && settled()) {
      // The path comes back later: rest until the robot is near the object again.
      sim.setState(model_->restPositions());
      started = false;
    }
  }
  r.cost = r.cumulativeCost.back();
  return r;
}

}  // namespace ompl_deform::cost
