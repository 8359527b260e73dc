#include "ompl_deform/planning/SceneSpace.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <cmath>
#include <sstream>

#include "ompl_deform/planning/PlanningError.h"

namespace ob = ompl::base;

namespace ompl_deform::planning {

SpaceKind SceneSpace::kindOf(const Scene& scene) {
  if (scene.dimension != 2 && scene.dimension != 3)
    throw PlanningError("scene dimension must be 2 or 3, got " + std::to_string(scene.dimension));
  switch (scene.robot.kind) {
    case RobotKind::Point:
    case RobotKind::Sphere:
      return scene.dimension == 2 ? SpaceKind::R2 : SpaceKind::R3;
    case RobotKind::Disc:
      if (scene.dimension != 2) throw PlanningError("a disc robot needs a scene of dimension 2");
      return SpaceKind::SE2;
    case RobotKind::RigidBody:
      if (scene.dimension != 3)
        throw PlanningError("a rigid_body robot needs a scene of dimension 3");
      return SpaceKind::SE3;
    case RobotKind::Urdf:
      throw PlanningError("a urdf robot's space is the arm module's (arm::ArmSceneRobot)");
  }
  throw PlanningError("unknown robot kind");
}

size_t SceneSpace::stateSize(SpaceKind kind) {
  switch (kind) {
    case SpaceKind::R2:
      return 2;
    case SpaceKind::SE2:
    case SpaceKind::R3:
      return 3;
    case SpaceKind::SE3:
      return 7;
  }
  return 0;
}

SceneSpace::SceneSpace(const Scene& scene)
    : source_(scene.source.empty() ? "scene" : scene.source),
      kind_(kindOf(scene)),
      start_(scene.start),
      goal_(scene.goal) {
  const int n = scene.dimension;
  ob::RealVectorBounds bounds(n);
  for (int i = 0; i < n; ++i) {
    if (!(scene.boundsMin[i] < scene.boundsMax[i]) || !std::isfinite(scene.boundsMin[i]) ||
        !std::isfinite(scene.boundsMax[i])) {
      std::ostringstream msg;
      msg << source_ << ": bounds on axis "
          << "xyz"[i] << " are invalid (min " << scene.boundsMin[i] << ", max "
          << scene.boundsMax[i] << ")";
      throw PlanningError(msg.str());
    }
    bounds.setLow(i, scene.boundsMin[i]);
    bounds.setHigh(i, scene.boundsMax[i]);
  }
  switch (kind_) {
    case SpaceKind::R2:
    case SpaceKind::R3: {
      auto s = std::make_shared<ob::RealVectorStateSpace>(n);
      s->setBounds(bounds);
      space_ = s;
      break;
    }
    case SpaceKind::SE2: {
      auto s = std::make_shared<ob::SE2StateSpace>();
      s->setBounds(bounds);
      space_ = s;
      break;
    }
    case SpaceKind::SE3: {
      auto s = std::make_shared<ob::SE3StateSpace>();
      s->setBounds(bounds);
      space_ = s;
      break;
    }
  }
  // A fixed name instead of OMPL's per-process numbering (SE2CompoundSpace3, ...), so that a
  // roadmap file saved from one setup of a scene loads into another.
  static const char* names[] = {"scene_R2", "scene_R3", "scene_SE2", "scene_SE3"};
  space_->setName(names[static_cast<int>(kind_)]);
  space_->setup();
  geometry_ = std::make_shared<const StateGeometry>(space_.get(), scene.planeHeight);
}

SceneSpace::SceneSpace(const Scene& scene, SceneRobotConstPtr robot)
    : source_(scene.source.empty() ? "scene" : scene.source),
      robot_(robot ? std::move(robot) : throw PlanningError("SceneSpace: null robot")),
      start_(scene.start),
      goal_(scene.goal) {
  space_ = robot_->stateSpace();
}

RobotGeometryConstPtr SceneSpace::robotGeometry() const {
  if (robot_) return robot_->geometry();
  return geometry_;
}

ob::ScopedState<> SceneSpace::start() const { return state(start_, "start"); }

ob::ScopedState<> SceneSpace::goal() const { return state(goal_, "goal"); }

ob::ScopedState<> SceneSpace::state(const std::vector<double>& v, const std::string& what) const {
  if (robot_) {
    ob::ScopedState<> s(space_);
    robot_->setState(v, source_ + ": " + what, s.get());
    return s;
  }
  const size_t n = stateSize(kind_);
  if (v.size() != n)
    throw PlanningError(source_ + ": " + what + " has " + std::to_string(v.size()) +
                        " values, the " + space_->getName() + " space needs " + std::to_string(n));
  for (double x : v)
    if (!std::isfinite(x)) throw PlanningError(source_ + ": " + what + " is not finite");
  ob::ScopedState<> s(space_);
  switch (kind_) {
    case SpaceKind::R2:
    case SpaceKind::R3:
      for (size_t i = 0; i < n; ++i) s[i] = v[i];
      break;
    case SpaceKind::SE2: {
      auto* q = s->as<ob::SE2StateSpace::StateType>();
      q->setXY(v[0], v[1]);
      q->setYaw(std::remainder(v[2], 2 * M_PI));
      break;
    }
    case SpaceKind::SE3: {
      auto* q = s->as<ob::SE3StateSpace::StateType>();
      q->setXYZ(v[0], v[1], v[2]);
      const double norm = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5] + v[6] * v[6]);
      if (norm < 1e-9)
        throw PlanningError(source_ + ": " + what + " has a zero quaternion (qx qy qz qw)");
      q->rotation().x = v[3] / norm;
      q->rotation().y = v[4] / norm;
      q->rotation().z = v[5] / norm;
      q->rotation().w = v[6] / norm;
      break;
    }
  }
  if (!space_->satisfiesBounds(s.get())) {
    std::ostringstream msg;
    msg << source_ << ": " << what << " (";
    for (size_t i = 0; i < v.size(); ++i) msg << (i ? " " : "") << v[i];
    msg << ") is outside the bounds";
    throw PlanningError(msg.str());
  }
  return s;
}

}  // namespace ompl_deform::planning
