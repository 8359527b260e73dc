#pragma once
#include <Eigen/Geometry>
#include <string>

namespace ompl_deform::arm {

/** \brief One joint of a kinematic chain: the child link's frame is
    parent frame * origin * motion(q), motion a rotation about \p axis by q (revolute,
    continuous) or a translation along \p axis by q (prismatic), identity for fixed joints. */
struct KinematicJoint {
  /** \brief Kind of joint. */
  enum class Type { Revolute, Continuous, Prismatic, Fixed };
  /** \brief Joint name in the URDF. */
  std::string name;
  /** \brief Kind of joint. */
  Type type = Type::Fixed;
  /** \brief Pose of the joint frame in the parent link's frame. */
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  /** \brief Unit axis of motion in the joint frame. */
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  /** \brief Lower limit (rad or m); -pi for continuous joints. */
  double lower = 0;
  /** \brief Upper limit (rad or m); pi for continuous joints. */
  double upper = 0;
  /** \brief Index of the joint's variable in a configuration, -1 for fixed joints. */
  int variable = -1;
};

}  // namespace ompl_deform::arm
