#include "ompl_deform/arm/ArmGeometry.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include <algorithm>
#include <cmath>

#include "ompl_deform/arm/ArmError.h"

namespace ob = ompl::base;

namespace ompl_deform::arm {

namespace {

bool hasContinuous(const RobotModel& m) {
  for (int v = 0; v < m.numVariables(); ++v)
    if (m.variableJoint(v).type == KinematicJoint::Type::Continuous) return true;
  return false;
}

// The ends of a shape's main axis in the link frame (equal for a sphere).
std::pair<Eigen::Vector3d, Eigen::Vector3d> shapeAxis(const CollisionShape& s) {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero(), half = Eigen::Vector3d::Zero();
  switch (s.type) {
    case CollisionShape::Type::Cylinder:
      half.z() = s.size.y() / 2;
      break;
    case CollisionShape::Type::Box: {
      int axis = 0;
      s.size.maxCoeff(&axis);
      half(axis) = s.size(axis) / 2;
      break;
    }
    case CollisionShape::Type::Sphere:
      break;
    case CollisionShape::Type::Mesh: {
      const auto [lo, hi] = s.mesh->bounds();
      centre = (lo + hi) / 2;
      int axis = 0;
      (hi - lo).maxCoeff(&axis);
      half(axis) = (hi - lo)(axis) / 2;
      break;
    }
  }
  return {s.origin * (centre - half), s.origin * (centre + half)};
}

}  // namespace

std::pair<cost::RobotShape, Eigen::Isometry3d> ArmGeometry::capsuleAround(const CollisionShape& s) {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero(), extent = s.size;
  if (s.type == CollisionShape::Type::Cylinder)
    return {cost::RobotShape::capsule(s.size.x(), s.size.y() / 2), Eigen::Isometry3d::Identity()};
  if (s.type == CollisionShape::Type::Sphere)
    return {cost::RobotShape::sphere(s.size.x()), Eigen::Isometry3d::Identity()};
  if (s.type == CollisionShape::Type::Mesh) {
    const auto [lo, hi] = s.mesh->bounds();
    centre = (lo + hi) / 2;
    extent = hi - lo;
  }
  // Box (or a mesh's bounding box): the capsule's z axis along the longest side.
  int axis = 0;
  extent.maxCoeff(&axis);
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  frame.translation() = centre;
  frame.linear().col(0) = Eigen::Vector3d::Unit(u);
  frame.linear().col(1) = Eigen::Vector3d::Unit(v);
  frame.linear().col(2) = Eigen::Vector3d::Unit(axis);
  const double radius = std::max(1e-9, std::hypot(extent(u), extent(v)) / 2);
  return {cost::RobotShape::capsule(radius, extent(axis) / 2), frame};
}

ob::StateSpacePtr ArmGeometry::makeStateSpace(const RobotModel& model) {
  if (model.numVariables() == 0)
    throw ArmError(model.source() + ": the chain has no movable joint");
  if (!hasContinuous(model)) {
    auto space = std::make_shared<ob::RealVectorStateSpace>(model.numVariables());
    ob::RealVectorBounds bounds(model.numVariables());
    for (int v = 0; v < model.numVariables(); ++v) {
      bounds.setLow(v, model.variableJoint(v).lower);
      bounds.setHigh(v, model.variableJoint(v).upper);
      space->setDimensionName(v, model.variableJoint(v).name);
    }
    space->setBounds(bounds);
    return space;
  }
  auto space = std::make_shared<ob::CompoundStateSpace>();
  for (int v = 0; v < model.numVariables(); ++v) {
    const KinematicJoint& j = model.variableJoint(v);
    ob::StateSpacePtr sub;
    if (j.type == KinematicJoint::Type::Continuous) {
      sub = std::make_shared<ob::SO2StateSpace>();
    } else {
      auto rv = std::make_shared<ob::RealVectorStateSpace>(1);
      rv->setBounds(j.lower, j.upper);
      sub = rv;
    }
    sub->setName(j.name);
    space->addSubspace(sub, 1.0);
  }
  space->lock();
  return space;
}

ArmGeometry::ArmGeometry(RobotModelConstPtr model, const ob::StateSpace* space,
                         const Eigen::Isometry3d& basePose, const BodyPointOptions& options,
                         const std::vector<std::pair<std::string, std::string>>& allowedPairs)
    : model_(model ? std::move(model) : throw ArmError("ArmGeometry: null robot model")),
      base_(basePose),
      allowed_(allowedPairs),
      self_(*model_, allowedPairs) {
  const RobotModel& m = *model_;
  if (m.numLinks() > kMaxLinks)
    throw ArmError(m.source() + ": chain of " + std::to_string(m.numLinks()) + " links (at most " +
                   std::to_string(kMaxLinks) + ")");
  if (space == nullptr) throw ArmError("ArmGeometry: null state space");
  const int n = m.numVariables();
  if (auto rv = dynamic_cast<const ob::RealVectorStateSpace*>(space)) {
    if (static_cast<int>(rv->getDimension()) != n || hasContinuous(m))
      throw ArmError(m.source() + ": state space '" + space->getName() +
                     "' does not match the chain (use ArmGeometry::makeStateSpace)");
  } else if (auto c = dynamic_cast<const ob::CompoundStateSpace*>(space)) {
    if (static_cast<int>(c->getSubspaceCount()) != n)
      throw ArmError(m.source() + ": state space '" + space->getName() +
                     "' does not match the chain (use ArmGeometry::makeStateSpace)");
    for (int v = 0; v < n; ++v) {
      const bool so2 = dynamic_cast<const ob::SO2StateSpace*>(c->getSubspace(v).get()) != nullptr;
      if (so2 != (m.variableJoint(v).type == KinematicJoint::Type::Continuous))
        throw ArmError(m.source() + ": subspace " + std::to_string(v) + " does not match joint '" +
                       m.variableJoint(v).name + "'");
    }
    compound_ = true;
  } else {
    throw ArmError(m.source() + ": unsupported state space '" + space->getName() + "'");
  }
  if (!(options.spacing > 0) || !std::isfinite(options.spacing))
    throw ArmError("ArmGeometry: body point spacing must be positive, got " +
                   std::to_string(options.spacing));
  if (options.maxPoints < 0) throw ArmError("ArmGeometry: maxPoints must be >= 0");

  points_.push_back({m.numLinks() - 1, Eigen::Vector3d::Zero()});
  std::vector<BodyPoint> along;
  for (int l = 0; l < m.numLinks(); ++l)
    for (const CollisionShape& s : m.collisionShapes(l)) {
      bodyLinks_.push_back(l);
      bodyShapes_.push_back(&s);
      if (!options.alongShapes) continue;
      const auto [a, b] = shapeAxis(s);
      const double length = (b - a).norm();
      const int count = length > 0 ? 1 + static_cast<int>(std::ceil(length / options.spacing)) : 1;
      for (int k = 0; k < count; ++k)
        along.push_back({l, count == 1 ? a : Eigen::Vector3d(a + (b - a) * k / (count - 1))});
    }
  auto contact = std::make_shared<cost::MovingBody>();
  for (std::size_t i = 0; i < bodyShapes_.size(); ++i) {
    const auto [capsule, offset] = capsuleAround(*bodyShapes_[i]);
    contact->add(capsule, static_cast<int>(i), offset);
  }
  contact_ = contact;
  const int room = options.maxPoints == 0 ? static_cast<int>(along.size()) : options.maxPoints - 1;
  if (room >= static_cast<int>(along.size())) {
    points_.insert(points_.end(), along.begin(), along.end());
  } else {
    for (int k = 0; k < room; ++k)  // evenly spread over the candidates
      points_.push_back(along[static_cast<std::size_t>(k) * along.size() / room]);
  }
}

void ArmGeometry::configuration(const ob::State* s, double* q) const {
  const int n = model_->numVariables();
  if (!compound_) {
    const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    std::copy(v, v + n, q);
    return;
  }
  const auto* c = s->as<ob::CompoundState>();
  for (int v = 0; v < n; ++v)
    q[v] = model_->variableJoint(v).type == KinematicJoint::Type::Continuous
               ? c->as<ob::SO2StateSpace::StateType>(v)->value
               : c->as<ob::RealVectorStateSpace::StateType>(v)->values[0];
}

void ArmGeometry::setConfiguration(ob::State* s, const double* q) const {
  const int n = model_->numVariables();
  if (!compound_) {
    std::copy(q, q + n, s->as<ob::RealVectorStateSpace::StateType>()->values);
    return;
  }
  auto* c = s->as<ob::CompoundState>();
  for (int v = 0; v < n; ++v) {
    if (model_->variableJoint(v).type == KinematicJoint::Type::Continuous)
      c->as<ob::SO2StateSpace::StateType>(v)->value = std::remainder(q[v], 2 * M_PI);
    else
      c->as<ob::RealVectorStateSpace::StateType>(v)->values[0] = q[v];
  }
}

void ArmGeometry::linkPoses(const double* q, Eigen::Isometry3d* poses) const {
  model_->linkPoses(q, poses);
  for (int l = 0; l < model_->numLinks(); ++l) poses[l] = base_ * poses[l];
}

void ArmGeometry::bodyPoses(const ob::State* s, Eigen::Isometry3d* poses) const {
  double q[kMaxLinks];
  Eigen::Isometry3d links[kMaxLinks];
  configuration(s, q);
  linkPoses(q, links);
  for (int i = 0; i < numBodies(); ++i) poses[i] = links[bodyLinks_[i]] * bodyShapes_[i]->origin;
}

void ArmGeometry::bodyPoints(const ob::State* s, Eigen::Vector3d* points) const {
  double q[kMaxLinks];
  Eigen::Isometry3d links[kMaxLinks];
  configuration(s, q);
  linkPoses(q, links);
  for (std::size_t i = 0; i < points_.size(); ++i)
    points[i] = links[points_[i].link] * points_[i].local;
}

bool ArmGeometry::selfCollides(const ob::State* s) const {
  double q[kMaxLinks];
  Eigen::Isometry3d links[kMaxLinks];
  configuration(s, q);
  model_->linkPoses(q, links);  // self-collision does not depend on the base pose
  return self_.collides(links);
}

}  // namespace ompl_deform::arm
