#include "ompl_deform/planning/DeformationCostFunction.h"

#include <algorithm>

namespace ompl_deform::planning {

bool DeformationCostFunction::mayAffect(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  Eigen::Vector3d p = pose_.inverse() * a;
  Eigen::Vector3d d = pose_.inverse() * b - p;
  if (dim_ == 2) {  // circle in the object's xy plane, extruded along z
    p.z() = 0;
    d.z() = 0;
  }
  // Distance from the centre (origin) to the closest point of the segment p + t d, t in [0, 1].
  const double dd = d.squaredNorm();
  const double t = dd > 0 ? std::clamp(-p.dot(d) / dd, 0.0, 1.0) : 0.0;
  return (p + t * d).squaredNorm() < radius_ * radius_;
}

}  // namespace ompl_deform::planning
