#include "ompl_deform/cost/ContactSimulator.h"
#include "ompl_deform/cost/CostError.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ompl_deform/cost/PoseTrack.h"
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

namespace {

bool upright(const Eigen::Isometry3d& pose) { return pose.linear() == Eigen::Matrix3d::Identity(); }

// World box [lo, hi] around \p shape at \p pose, grown by \p margin.
void shapeBox(const RobotShape& shape, const Eigen::Isometry3d& pose, double margin,
              Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
  const Eigen::Vector3d& p = pose.translation();
  const Eigen::Vector3d h = shape.halfExtents() + Eigen::Vector3d::Constant(margin);
  const auto [zLo, zHi] = shape.zRange();
  if (upright(pose)) {
    lo = Eigen::Vector3d(p.x() - h.x(), p.y() - h.y(), p.z() + zLo - margin);
    hi = Eigen::Vector3d(p.x() + h.x(), p.y() + h.y(), p.z() + zHi + margin);
    return;
  }
  const Eigen::Vector3d centre(0, 0, (zLo + zHi) / 2);
  const Eigen::Vector3d half(h.x(), h.y(), (zHi - zLo) / 2 + margin);
  const Eigen::Vector3d c = pose * centre, e = pose.linear().cwiseAbs() * half;
  lo = c - e;
  hi = c + e;
}

void checkPath(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 2)
    throw CostError("ContactSimulator::simulatePath: need >= 2 points, got " +
                    std::to_string(points.size()));
  for (size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite())
      throw CostError("ContactSimulator::simulatePath: point " + std::to_string(i) +
                      " is not finite");
}

void checkBodyPath(const MovingBody& body, const std::vector<PoseTrack::Poses>& poses) {
  const std::string where = "ContactSimulator::simulateBody: ";
  if (body.numShapes() == 0) throw CostError(where + "the body has no shapes");
  if (poses.size() < 2)
    throw CostError(where + "need >= 2 waypoints, got " + std::to_string(poses.size()));
  for (size_t w = 0; w < poses.size(); ++w) {
    if (poses[w].size() != static_cast<size_t>(body.numShapes()))
      throw CostError(where + "waypoint " + std::to_string(w) + " has " +
                      std::to_string(poses[w].size()) + " poses for " +
                      std::to_string(body.numShapes()) + " shapes");
    for (const auto& q : poses[w]) {
      const Eigen::Matrix3d r = q.linear();
      if (!q.matrix().allFinite() ||
          !(r.transpose() * r - Eigen::Matrix3d::Identity()).isZero(1e-6) || r.determinant() < 0)
        throw CostError(where + "waypoint " + std::to_string(w) +
                        " has a pose that is not finite or not a rotation");
    }
  }
}

}  // namespace

bool ContactSimulator::nearObject(const std::vector<RobotShape>& shapes,
                                  const PoseTrack::Poses& poses, double margin) const {
  Eigen::Vector3d rlo, rhi;
  for (size_t i = 0; i < shapes.size(); ++i) {
    shapeBox(shapes[i], poses[i], margin, rlo, rhi);
    if ((rlo.array() <= hi_.array()).all() && (rhi.array() >= lo_.array()).all()) return true;
  }
  return false;
}

bool ContactSimulator::mayTouch(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  return mayTouchSegment(robot_, a, b, true);
}

bool ContactSimulator::mayTouchSegment(const RobotShape& shape, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, bool isUpright) const {
  // Inflate by the longest surface edge: a node-only test cannot miss a face farther away.
  // A rotating shape stays within its bounding radius of its reference point, which moves on
  // the straight segment a -> b.
  const double margin = maxEdge_;
  const Eigen::Vector3d d = b - a;
  const double len2 = d.squaredNorm();
  const bool planar = isUpright && shape.type() == RobotShape::Type::Cylinder;
  const auto [zLo, zHi] = shape.zRange();
  const double reach = (planar ? shape.planarRadius() : shape.boundingRadius()) + margin;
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

bool ContactSimulator::mayTouchPath(const std::vector<RobotShape>& shapes, const PoseTrack& track,
                                    std::size_t segment, const PoseTrack::Poses& from) const {
  const auto touches = [&](const PoseTrack::Poses& a, const PoseTrack::Poses& b) {
    for (size_t i = 0; i < shapes.size(); ++i)
      if (mayTouchSegment(shapes[i], a[i].translation(), b[i].translation(),
                          upright(a[i]) && upright(b[i])))
        return true;
    return false;
  };
  if (touches(from, track.waypoint(segment + 1))) return true;
  for (size_t j = segment + 1; j + 1 < track.numWaypoints(); ++j)
    if (touches(track.waypoint(j), track.waypoint(j + 1))) return true;
  return false;
}

std::vector<Eigen::Vector3d> ContactSimulator::stepPoints(
    const std::vector<Eigen::Vector3d>& points) const {
  checkPath(points);
  const PoseTrack track(PoseTrack::translations(points), {robot_}, settings_.stepLength);
  std::vector<Eigen::Vector3d> out;
  out.reserve(track.steps());
  PoseTrack::Poses at;
  for (int k = 1; k <= track.steps(); ++k) {
    track.stepPoses(k, at);
    out.push_back(at[0].translation());
  }
  return out;
}

TrajectoryResult ContactSimulator::simulate(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                            std::vector<Eigen::VectorXd>* frames) const {
  if (!a.allFinite() || !b.allFinite())
    throw CostError("ContactSimulator: trajectory end points must be finite");
  return run({robot_}, PoseTrack(PoseTrack::translations({a, b}), {robot_}, settings_.stepLength),
             frames);
}

TrajectoryResult ContactSimulator::simulatePath(const std::vector<Eigen::Vector3d>& points,
                                                std::vector<Eigen::VectorXd>* frames) const {
  checkPath(points);
  return run({robot_}, PoseTrack(PoseTrack::translations(points), {robot_}, settings_.stepLength),
             frames);
}

TrajectoryResult ContactSimulator::simulateBody(
    const MovingBody& body, const std::vector<std::vector<Eigen::Isometry3d>>& shapePoses,
    std::vector<Eigen::VectorXd>* frames) const {
  checkBodyPath(body, shapePoses);
  return run(body.shapes(), PoseTrack(shapePoses, body.shapes(), settings_.stepLength), frames);
}

bool ContactSimulator::pushNodes(const std::vector<RobotShape>& shapes,
                                 const PoseTrack::Poses& poses, const SpatialHash& hash,
                                 std::vector<int>& candidates, fem::DynamicSimulator& sim) const {
  bool contact = false;
  Eigen::Vector3d qlo, qhi, normal;
  for (size_t j = 0; j < shapes.size(); ++j) {
    const Eigen::Vector3d& p = poses[j].translation();
    const bool straightUp = upright(poses[j]);
    const Eigen::Matrix3d rot = poses[j].linear();
    shapeBox(shapes[j], poses[j], 0.0, qlo, qhi);
    candidates.clear();
    hash.query(qlo, qhi, candidates);
    for (int i : candidates) {
      if (sim.isFixed(i)) continue;
      // In the shape's frame (an upright shape's frame is only shifted).
      const Eigen::Vector3d x = sim.positions().segment<3>(3 * i);
      Eigen::Vector3d local =
          straightUp ? Eigen::Vector3d(x - p) : Eigen::Vector3d(rot.transpose() * (x - p));
      if (!shapes[j].pushOut(local, &normal)) continue;
      const Eigen::Vector3d target =
          straightUp ? Eigen::Vector3d(p + local) : Eigen::Vector3d(p + rot * local);
      if (!straightUp) normal = rot * normal;
      if (settings_.response == ContactResponse::Sliding)
        sim.setContactPlane(i, target, normal);
      else
        sim.setKinematicTarget(i, target);
      contact = true;
    }
  }
  return contact;
}

TrajectoryResult ContactSimulator::run(const std::vector<RobotShape>& shapes,
                                       const PoseTrack& track,
                                       std::vector<Eigen::VectorXd>* frames) const {
  const bool straight = track.straight();
  TrajectoryResult r;
  const int steps = track.steps();
  const double step = track.step();
  r.arcLength.resize(steps);
  r.cumulativeCost.assign(steps, 0.0);
  for (int k = 0; k < steps; ++k) r.arcLength[k] = step * (k + 1);
  if (!mayTouchPath(shapes, track, 0, track.waypoint(0))) return r;

  const int substeps = std::max(
      1, static_cast<int>(std::ceil(step / (settings_.speed * settings_.maxTimeStep) - 1e-9)));
  fem::DynamicSettings dyn;
  dyn.timeStep = step / settings_.speed / substeps;
  dyn.solverTolerance = settings_.solverTolerance;
  fem::DynamicSimulator sim(model_, dyn);
  sim.fixNodes(object_->fixedNodes);
  double cell = maxEdge_;
  for (const auto& s : shapes) cell = std::max(cell, s.boundingRadius());
  SpatialHash hash(cell, 4 * object_->mesh.numNodes() + 1);
  std::vector<int> candidates;
  PoseTrack::Poses p0, p1, p;
  const double margin = 1e-9;
  bool started = false, touchPossibleLater = true;
  double cumulative = 0;
  for (int k = 0; k < steps; ++k) {
    track.stepPoses(k, p0);
    track.stepPoses(k + 1, p1);
    if (!started) {
      // The object rests exactly until the robot first reaches its bounding box.
      if (!nearObject(shapes, p1, margin)) {
        r.cumulativeCost[k] = cumulative;
        if (frames) frames->push_back(sim.positions());
        continue;
      }
      started = true;
    }
    bool contact = false;
    for (int s = 1; s <= substeps; ++s) {
      track.subStepPoses(k, s, substeps, p0, p1, p);
      hash.build(sim.positions());
      if (pushNodes(shapes, p, hash, candidates, sim)) contact = true;
      sim.step();
      ++r.simulatedSteps;
    }
    const double energy = sim.updateElasticEnergy();
    r.peakEnergy = std::max(r.peakEnergy, energy);
    cumulative += track.travel(k) / settings_.referenceStep * energy;
    r.cumulativeCost[k] = cumulative;
    if (contact) ++r.contactSteps;
    if (frames) frames->push_back(sim.positions());
    const bool away = !nearObject(shapes, p1, maxEdge_);
    if (touchPossibleLater && away && k > 0 &&
        !mayTouchPath(shapes, track, straight ? 0 : track.segmentAt(step * (k + 1)), p1))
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
