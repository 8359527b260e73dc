#include "ompl_deform/planning/SimulatedDeformationCost.h"
#include "ompl_deform/planning/PlanningError.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ompl_deform/util/Checksum.h"

namespace ompl_deform::planning {

namespace {
const cost::ContactSimulator& checked(const cost::ContactSimulatorConstPtr& sim,
                                      const std::string& name) {
  if (!sim) throw PlanningError("SimulatedDeformationCost '" + name + "': simulator is null");
  return *sim;
}
}  // namespace

SimulatedDeformationCost::SimulatedDeformationCost(cost::ContactSimulatorConstPtr simulator,
                                                   int dim, double radius, std::string name,
                                                   const Eigen::Isometry3d& pose,
                                                   std::size_t cacheCapacity)
    : DeformationCostFunction((checked(simulator, name), name), radius, dim, pose),
      simulator_(std::move(simulator)),
      param_(dim, radius, 0.0),
      capacity_(cacheCapacity) {}

SimulatedDeformationCostPtr SimulatedDeformationCost::create(
    cost::DeformableObjectConstPtr object, const cost::RobotShape& robot,
    const cost::ContactSettings& settings, int dim, double radius, std::string name,
    const Eigen::Isometry3d& pose, std::size_t cacheCapacity) {
  auto sim = std::make_shared<const cost::ContactSimulator>(std::move(object), robot, settings);
  return std::make_shared<SimulatedDeformationCost>(std::move(sim), dim, radius, std::move(name),
                                                    pose, cacheCapacity);
}

SimulatedDeformationCostPtr SimulatedDeformationCost::forModel(
    const gp::CostModel& model, cost::DeformableObjectConstPtr object,
    const cost::RobotShape& robot, const cost::ContactSettings& settings, std::string name,
    const Eigen::Isometry3d& pose, std::size_t cacheCapacity) {
  if (object && !model.object().empty() && model.object() != object->name)
    throw PlanningError("SimulatedDeformationCost '" + name + "': the GP model is of '" +
                        model.object() + "', the simulated object is '" + object->name + "'");
  return create(std::move(object), robot, settings, model.dim(), model.radius(), std::move(name),
                pose, cacheCapacity);
}

std::size_t SimulatedDeformationCost::KeyHash::operator()(const Key& k) const {
  std::uint64_t h = util::kLegacyFnvBasis;  // FNV-1a over the six integers
  for (std::int64_t v : k) h = util::fnv1a64Step(h, static_cast<std::uint64_t>(v));
  return static_cast<std::size_t>(h);
}

void SimulatedDeformationCost::setCacheQuantum(double metres) {
  if (!(metres > 0) || !std::isfinite(metres))
    throw PlanningError("SimulatedDeformationCost '" + name() +
                        "': cache quantum must be finite and > 0");
  std::lock_guard<std::mutex> lock(mutex_);
  quantum_ = metres;
  lru_.clear();
  map_.clear();
}

std::size_t SimulatedDeformationCost::simulations() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return simulations_;
}

std::size_t SimulatedDeformationCost::cacheHits() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return hits_;
}

SimulatedDeformationCost::ResultConstPtr SimulatedDeformationCost::chordResult(
    const Eigen::Vector3d& s, const Eigen::Vector3d& e) const {
  if (capacity_ == 0) {
    auto r = std::make_shared<const cost::TrajectoryResult>(simulator_->simulate(s, e));
    std::lock_guard<std::mutex> lock(mutex_);
    ++simulations_;
    return r;
  }
  Key key;
  for (int i = 0; i < 3; ++i) {
    key[i] = std::llround(s[i] / quantum_);
    key[3 + i] = std::llround(e[i] / quantum_);
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = map_.find(key);
    if (it != map_.end()) {
      lru_.splice(lru_.begin(), lru_, it->second);
      ++hits_;
      return it->second->second;
    }
  }
  // Simulate the rounded chord without holding the lock: the result depends on the key only.
  Eigen::Vector3d qs, qe;
  for (int i = 0; i < 3; ++i) {
    qs[i] = static_cast<double>(key[i]) * quantum_;
    qe[i] = static_cast<double>(key[3 + i]) * quantum_;
  }
  auto r = std::make_shared<const cost::TrajectoryResult>(simulator_->simulate(qs, qe));
  std::lock_guard<std::mutex> lock(mutex_);
  ++simulations_;
  if (map_.count(key) == 0) {
    lru_.emplace_front(key, r);
    map_[key] = lru_.begin();
    while (lru_.size() > capacity_) {
      map_.erase(lru_.back().first);
      lru_.pop_back();
    }
  }
  return r;
}

cost::TrajectoryResult SimulatedDeformationCost::simulateBody(
    const cost::MovingBody& body,
    const std::vector<std::vector<Eigen::Isometry3d>>& shapePoses) const {
  const Eigen::Isometry3d inv = pose().inverse();
  std::vector<std::vector<Eigen::Isometry3d>> local(shapePoses.size());
  for (std::size_t w = 0; w < shapePoses.size(); ++w)
    for (const Eigen::Isometry3d& q : shapePoses[w]) local[w].push_back(inv * q);
  return simulator_->simulateBody(body, local);
}

gp::Prediction SimulatedDeformationCost::bodyMotionCost(
    const cost::MovingBody& body,
    const std::vector<std::vector<Eigen::Isometry3d>>& shapePoses) const {
  const cost::TrajectoryResult r = simulateBody(body, shapePoses);
  std::lock_guard<std::mutex> lock(mutex_);
  ++simulations_;
  return {r.cost, 0.0};
}

gp::Prediction SimulatedDeformationCost::segmentCost(const Eigen::Vector3d& a,
                                                     const Eigen::Vector3d& b) const {
  const Eigen::Isometry3d inv = pose().inverse();
  cost::TrajectoryParametrisation::Segment seg;
  if (!param_.intersect(inv * a, inv * b, seg)) return {};
  const ResultConstPtr r = chordResult(seg.start, seg.end);
  // Lengths along the simulated chord (the rounded one differs from the exact by ~quantum).
  const double simLength = r->arcLength.empty() ? 0.0 : r->arcLength.back();
  const double toSim = seg.chordLength > 0 ? simLength / seg.chordLength : 1.0;
  // As GpDeformationCost: a start within rounding of the entry point counts as outside.
  const double before = seg.l2 > 1e-12 * param_.radius() ? r->costAt(seg.l2 * toSim) : 0.0;
  return {std::max(0.0, r->costAt(seg.l1 * toSim) - before), 0.0};
}

}  // namespace ompl_deform::planning
