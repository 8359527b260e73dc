#include "ompl_deform/planning/StateGeometry.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include "ompl_deform/planning/PlanningError.h"

namespace ob = ompl::base;

namespace ompl_deform::planning {

StateGeometry::StateGeometry(const ob::StateSpace* space, double planeHeight)
    : planeHeight_(planeHeight) {
  if (space == nullptr) throw PlanningError("StateGeometry: null state space");
  if (dynamic_cast<const ob::SE2StateSpace*>(space) != nullptr) {
    kind_ = SpaceKind::SE2;
  } else if (dynamic_cast<const ob::SE3StateSpace*>(space) != nullptr) {
    kind_ = SpaceKind::SE3;
  } else if (auto rv = dynamic_cast<const ob::RealVectorStateSpace*>(space)) {
    if (rv->getDimension() == 2) {
      kind_ = SpaceKind::R2;
    } else if (rv->getDimension() == 3) {
      kind_ = SpaceKind::R3;
    } else {
      throw PlanningError("StateGeometry: RealVectorStateSpace of dimension " +
                          std::to_string(rv->getDimension()) + " (need 2 or 3)");
    }
  } else {
    throw PlanningError("StateGeometry: unsupported state space '" + space->getName() +
                        "' (need R^2, R^3, SE(2) or SE(3))");
  }
}

Eigen::Vector3d StateGeometry::position(const ob::State* s) const {
  switch (kind_) {
    case SpaceKind::R2: {
      const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
      return {v[0], v[1], planeHeight_};
    }
    case SpaceKind::R3: {
      const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
      return {v[0], v[1], v[2]};
    }
    case SpaceKind::SE2: {
      const auto* q = s->as<ob::SE2StateSpace::StateType>();
      return {q->getX(), q->getY(), planeHeight_};
    }
    case SpaceKind::SE3: {
      const auto* q = s->as<ob::SE3StateSpace::StateType>();
      return {q->getX(), q->getY(), q->getZ()};
    }
  }
  return Eigen::Vector3d::Zero();
}

Eigen::Isometry3d StateGeometry::pose(const ob::State* s) const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = position(s);
  if (kind_ == SpaceKind::SE2) {
    T.linear() =
        Eigen::AngleAxisd(s->as<ob::SE2StateSpace::StateType>()->getYaw(), Eigen::Vector3d::UnitZ())
            .toRotationMatrix();
  } else if (kind_ == SpaceKind::SE3) {
    const auto& r = s->as<ob::SE3StateSpace::StateType>()->rotation();
    T.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  }
  return T;
}

void StateGeometry::setPosition(ob::State* s, const Eigen::Vector3d& p, double yaw) const {
  switch (kind_) {
    case SpaceKind::R2:
    case SpaceKind::R3: {
      double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
      v[0] = p.x();
      v[1] = p.y();
      if (kind_ == SpaceKind::R3) v[2] = p.z();
      break;
    }
    case SpaceKind::SE2: {
      auto* q = s->as<ob::SE2StateSpace::StateType>();
      q->setXY(p.x(), p.y());
      q->setYaw(yaw);
      break;
    }
    case SpaceKind::SE3: {
      auto* q = s->as<ob::SE3StateSpace::StateType>();
      q->setXYZ(p.x(), p.y(), p.z());
      q->rotation().setAxisAngle(0, 0, 1, yaw);
      break;
    }
  }
}

}  // namespace ompl_deform::planning
