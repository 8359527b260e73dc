#include "ompl_deform/arm/CollisionShape.h"

#include <algorithm>
#include <cmath>

namespace ompl_deform::arm {

double CollisionShape::boundingRadius() const {
  switch (type) {
    case Type::Box:
      return 0.5 * size.norm();
    case Type::Cylinder:
      return std::hypot(size.x(), 0.5 * size.y());
    case Type::Sphere:
      return size.x();
    case Type::Mesh: {
      double r = 0;
      for (const auto& v : mesh->vertices()) r = std::max(r, v.norm());
      return r;
    }
  }
  return 0;
}

CollisionShape CollisionShape::inflated(double margin) const {
  CollisionShape s = *this;
  switch (type) {
    case Type::Box:
      s.size = size.array() + 2 * margin;
      break;
    case Type::Cylinder:
      s.size = Eigen::Vector3d(size.x() + margin, size.y() + 2 * margin, 0);
      break;
    case Type::Sphere:
      s.size.x() = size.x() + margin;
      break;
    case Type::Mesh: {
      const auto [lo, hi] = mesh->bounds();
      s.type = Type::Box;
      s.size = (hi - lo).array() + 2 * margin;
      s.origin = origin * Eigen::Translation3d((lo + hi) / 2);
      s.mesh.reset();
      break;
    }
  }
  return s;
}

}  // namespace ompl_deform::arm
