#pragma once
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "ompl_deform/arm/CollisionShape.h"
#include "ompl_deform/arm/KinematicJoint.h"

namespace ompl_deform::arm {

/** \brief A serial robot read from URDF: the kinematic chain from a base link to a tip link,
    its joints (revolute, continuous, prismatic, fixed) with limits, and each chain link's
    collision geometry (box, cylinder, sphere, mesh read by fem::SurfaceMesh).

    Link i of the chain (0 = base, numLinks() - 1 = tip) hangs on joint i - 1. Immutable after
    construction: forward kinematics is const, allocates nothing and is thread safe. */
class RobotModel {
 public:
  /** \brief Read \p path and extract the chain from \p baseLink to \p tipLink (an empty base
      means the URDF's root link). Mesh file names are relative to the URDF's folder. Throws
      ArmError naming the file and element for malformed input. */
  static RobotModel readFile(const std::string& path, const std::string& baseLink,
                             const std::string& tipLink);
  /** \brief As readFile() on URDF text; \p source names it in errors and \p meshDir is the
      folder relative mesh file names are resolved against. */
  static RobotModel parse(const std::string& text, const std::string& source,
                          const std::string& baseLink, const std::string& tipLink,
                          const std::string& meshDir = ".");

  /** \brief File or source name the model came from. */
  const std::string& source() const { return source_; }
  /** \brief Robot name of the URDF. */
  const std::string& name() const { return name_; }
  /** \brief Number of joint variables (non-fixed chain joints). */
  int numVariables() const { return static_cast<int>(variableJoints_.size()); }
  /** \brief Number of chain links, base and tip included. */
  int numLinks() const { return static_cast<int>(linkNames_.size()); }
  /** \brief Name of chain link \p i. */
  const std::string& linkName(int i) const { return linkNames_.at(i); }
  /** \brief Index of the chain link called \p name, -1 if it is not on the chain. */
  int linkIndex(const std::string& name) const;
  /** \brief Chain joints; joint i connects link i to link i + 1. */
  const std::vector<KinematicJoint>& joints() const { return joints_; }
  /** \brief The joint of variable \p v. */
  const KinematicJoint& variableJoint(int v) const { return joints_.at(variableJoints_.at(v)); }
  /** \brief Collision shapes of chain link \p i (possibly none). */
  const std::vector<CollisionShape>& collisionShapes(int i) const { return shapes_.at(i); }

  /** \brief Poses of all numLinks() chain links in the base frame for configuration \p q
      (numVariables() values) into \p poses (numLinks() entries; poses[0] is the identity). */
  void linkPoses(const double* q, Eigen::Isometry3d* poses) const;
  /** \brief Pose of the tip link in the base frame for configuration \p q. */
  Eigen::Isometry3d tipPose(const double* q) const;
  /** \brief Motion of joint \p j at value \p value (identity for fixed joints). */
  static Eigen::Isometry3d jointMotion(const KinematicJoint& j, double value);

 private:
  RobotModel() = default;
  std::string source_;
  std::string name_;
  std::vector<std::string> linkNames_;
  std::vector<KinematicJoint> joints_;
  std::vector<int> variableJoints_;
  std::vector<std::vector<CollisionShape>> shapes_;
  friend class UrdfReader;
};

/** \brief Shared pointer to an immutable robot model. */
using RobotModelConstPtr = std::shared_ptr<const RobotModel>;

}  // namespace ompl_deform::arm
