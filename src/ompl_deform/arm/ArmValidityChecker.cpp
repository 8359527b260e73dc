#include "ompl_deform/arm/ArmValidityChecker.h"

#include <ompl/base/SpaceInformation.h>

#include "ompl_deform/arm/ArmError.h"

namespace ob = ompl::base;

namespace ompl_deform::arm {

ArmValidityChecker::ArmValidityChecker(const ob::SpaceInformationPtr& si, ArmGeometryConstPtr arm,
                                       const planning::Scene& scene, const std::string& backend,
                                       double margin)
    : ob::StateValidityChecker(si),
      arm_(arm ? std::move(arm) : throw ArmError("ArmValidityChecker: null arm geometry")),
      margin_(margin),
      self_(arm_->model(), arm_->allowedPairs(), margin) {
  using Shape = planning::CollisionWorld::RobotShape;
  for (int i = 0; i < arm_->numBodies(); ++i) {
    const CollisionShape& exact = arm_->bodyShape(i);
    const CollisionShape s = margin > 0 ? exact.inflated(margin) : exact;
    Shape shape;
    Eigen::Isometry3d offset = exact.origin.inverse() * s.origin;
    switch (s.type) {
      case CollisionShape::Type::Box:
        shape.kind = Shape::Kind::Box;
        shape.size = s.size;
        break;
      case CollisionShape::Type::Cylinder:
        shape.kind = Shape::Kind::Cylinder;
        shape.radius = s.size.x();
        shape.height = s.size.y();
        break;
      case CollisionShape::Type::Sphere:
        shape.kind = Shape::Kind::Sphere;
        shape.radius = s.size.x();
        break;
      case CollisionShape::Type::Mesh: {
        const auto [lo, hi] = s.mesh->bounds();
        shape.kind = Shape::Kind::Box;
        shape.size = (hi - lo).cwiseMax(Eigen::Vector3d::Constant(1e-6));
        offset = offset * Eigen::Translation3d((lo + hi) / 2);
        break;
      }
    }
    worlds_.push_back(planning::makeCollisionWorld(scene, shape, backend));
    offsets_.push_back(offset);
  }
}

bool ArmValidityChecker::touchesObstacle(const ob::State* state) const {
  Eigen::Isometry3d poses[ArmGeometry::kMaxLinks * 4];
  const int n = arm_->numBodies();
  std::vector<Eigen::Isometry3d> heap;
  Eigen::Isometry3d* out = poses;
  if (n > ArmGeometry::kMaxLinks * 4) {  // many shapes per link: rare
    heap.resize(n);
    out = heap.data();
  }
  arm_->bodyPoses(state, out);
  for (int i = 0; i < n; ++i)
    if (worlds_[i]->inCollision(out[i] * offsets_[i])) return true;
  return false;
}

bool ArmValidityChecker::selfCollides(const ob::State* state) const {
  double q[ArmGeometry::kMaxLinks];
  Eigen::Isometry3d links[ArmGeometry::kMaxLinks];
  arm_->configuration(state, q);
  arm_->model().linkPoses(q, links);
  return self_.collides(links);
}

bool ArmValidityChecker::isValid(const ob::State* state) const {
  return si_->satisfiesBounds(state) && !selfCollides(state) && !touchesObstacle(state);
}

}  // namespace ompl_deform::arm
