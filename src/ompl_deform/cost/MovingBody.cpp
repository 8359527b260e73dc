#include "ompl_deform/cost/MovingBody.h"
#include "ompl_deform/cost/CostError.h"

#include <algorithm>
#include <string>

namespace ompl_deform::cost {

void MovingBody::add(const RobotShape& shape, int body, const Eigen::Isometry3d& offset) {
  if (body < 0) throw CostError("MovingBody: body index must be >= 0, got " + std::to_string(body));
  if (!offset.matrix().allFinite()) throw CostError("MovingBody: shape offset must be finite");
  shapes_.push_back(shape);
  bodies_.push_back(body);
  offsets_.push_back(offset);
  numBodies_ = std::max(numBodies_, body + 1);
}

std::vector<Eigen::Isometry3d> MovingBody::place(const Eigen::Isometry3d* bodyPoses) const {
  std::vector<Eigen::Isometry3d> out(shapes_.size());
  for (std::size_t i = 0; i < shapes_.size(); ++i) out[i] = bodyPoses[bodies_[i]] * offsets_[i];
  return out;
}

}  // namespace ompl_deform::cost
