#pragma once
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ompl_deform/arm/RobotModel.h"

namespace ompl_deform::arm {

/** \brief Self-collision of a robot chain: every pair of collision shapes on links that are
    neither joined by a joint nor listed as allowed (an SRDF's disable_collisions) is tested
    with FCL. Immutable after construction; collides() is thread safe. */
class SelfCollisionChecker {
 public:
  /** \brief Checker of \p model's chain; \p allowed lists link-name pairs never tested (in
      either order); every shape grows by \p margin >= 0 m (CollisionShape::inflated()).
      Throws ArmError for a pair naming a link not on the chain. */
  SelfCollisionChecker(const RobotModel& model,
                       const std::vector<std::pair<std::string, std::string>>& allowed = {},
                       double margin = 0);
  ~SelfCollisionChecker();
  /** \brief True if any tested pair touches for the link poses \p linkPoses
      (RobotModel::linkPoses()). */
  bool collides(const Eigen::Isometry3d* linkPoses) const;
  /** \brief Tested pairs of link indices (one entry per pair of links with shapes). */
  const std::vector<std::pair<int, int>>& linkPairs() const { return linkPairs_; }

 private:
  struct Impl;
  std::unique_ptr<const Impl> impl_;
  std::vector<std::pair<int, int>> linkPairs_;
};

}  // namespace ompl_deform::arm
