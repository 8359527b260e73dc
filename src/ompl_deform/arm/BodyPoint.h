#pragma once
#include <Eigen/Core>

namespace ompl_deform::arm {

/** \brief A point fixed to a chain link: \p local in the frame of link \p link. */
struct BodyPoint {
  /** \brief Chain link index (RobotModel numbering). */
  int link = 0;
  /** \brief Position in the link frame. */
  Eigen::Vector3d local = Eigen::Vector3d::Zero();
};

}  // namespace ompl_deform::arm
