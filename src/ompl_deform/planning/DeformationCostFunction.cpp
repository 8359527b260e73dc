#include "ompl_deform/planning/DeformationCostFunction.h"
#include "ompl_deform/planning/PlanningError.h"

#include <algorithm>

namespace ompl_deform::planning {

gp::Prediction DeformationCostFunction::bodyMotionCost(
    const cost::MovingBody&, const std::vector<std::vector<Eigen::Isometry3d>>&) const {
  throw PlanningError("deformation cost '" + name_ +
                      "' cannot cost body motions (only a simulated cost can)");
}

bool DeformationCostFunction::mayAffectAt(const Eigen::Isometry3d& pose, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, double margin) const {
  const Eigen::Isometry3d inv = pose.inverse();
  Eigen::Vector3d p = inv * a;
  Eigen::Vector3d d = inv * b - p;
  if (dim_ == 2) {  // circle in the object's xy plane, extruded along z
    p.z() = 0;
    d.z() = 0;
  }
  // Distance from the centre (origin) to the closest point of the segment p + t d, t in [0, 1].
  const double dd = d.squaredNorm();
  const double t = dd > 0 ? std::clamp(-p.dot(d) / dd, 0.0, 1.0) : 0.0;
  const double reach = radius_ + margin;
  return (p + t * d).squaredNorm() < reach * reach;
}

}  // namespace ompl_deform::planning
