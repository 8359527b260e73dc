#pragma once
#include <ompl/base/StateSpace.h>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ompl_deform/arm/BodyPoint.h"
#include "ompl_deform/arm/BodyPointOptions.h"
#include "ompl_deform/arm/RobotModel.h"
#include "ompl_deform/arm/SelfCollisionChecker.h"
#include "ompl_deform/cost/MovingBody.h"
#include "ompl_deform/planning/RobotGeometry.h"

namespace ompl_deform::arm {

/** \brief An arm as a planning robot: states of makeStateSpace() (one value per joint
    variable) map to the world poses of the collision shapes of all chain links (bodies, in
    link order, then shape order) and to body points (end effector first, then points along
    the shapes, BodyPointOptions). The base link sits at \p basePose in the world.

    Immutable after construction; every method is thread safe and the kinematics allocate
    nothing (link poses live on the stack; chains of up to kMaxLinks links). */
class ArmGeometry : public planning::RobotGeometry {
 public:
  /** \brief Longest chain (links) an ArmGeometry accepts. */
  static constexpr int kMaxLinks = 64;

  /** \brief Geometry of \p model for states of \p space (made by makeStateSpace(*model));
      \p allowedPairs are link pairs excluded from self-collision. Throws ArmError for a
      space that does not match the model, invalid options or too long a chain. */
  ArmGeometry(RobotModelConstPtr model, const ompl::base::StateSpace* space,
              const Eigen::Isometry3d& basePose = Eigen::Isometry3d::Identity(),
              const BodyPointOptions& options = {},
              const std::vector<std::pair<std::string, std::string>>& allowedPairs = {});

  /** \brief The configuration space of \p model: a RealVectorStateSpace bounded by the joint
      limits, or, if any joint is continuous, a compound space of one subspace per variable
      (SO2StateSpace for continuous joints, a bounded 1-D RealVectorStateSpace otherwise). */
  static ompl::base::StateSpacePtr makeStateSpace(const RobotModel& model);

  /** \brief The joint values of state \p s into \p q (model().numVariables() values). */
  void configuration(const ompl::base::State* s, double* q) const;
  /** \brief Write joint values \p q into state \p s (continuous joints wrapped). */
  void setConfiguration(ompl::base::State* s, const double* q) const;
  /** \brief World poses of all chain links for joint values \p q into \p poses. */
  void linkPoses(const double* q, Eigen::Isometry3d* poses) const;

  /** \brief Number of collision shapes of the chain. */
  int numBodies() const override { return static_cast<int>(bodyLinks_.size()); }
  /** \brief World poses of the collision shapes in state \p s. */
  void bodyPoses(const ompl::base::State* s, Eigen::Isometry3d* poses) const override;
  /** \brief Number of body points. */
  int numBodyPoints() const override { return static_cast<int>(points_.size()); }
  /** \brief World positions of the body points in state \p s. */
  void bodyPoints(const ompl::base::State* s, Eigen::Vector3d* points) const override;
  /** \brief True if two non-adjacent, non-allowed links touch in state \p s. */
  bool selfCollides(const ompl::base::State* s) const override;

  /** \brief The links as the contact simulation's moving body: one capsule per collision
      shape, fixed to body i (bodyPoses()) and enclosing the shape (see capsuleAround()). */
  cost::MovingBodyConstPtr contactBody() const override { return contact_; }
  /** \brief The capsule the contact simulation uses for \p shape, and its pose in the shape's
      frame: around the shape's main axis (BodyPointOptions), enclosing it. A cylinder of
      radius r and length l gives radius r, half length l / 2 (its caps reach r past the
      flat ends, as a link's rounded joint housing does); a box its longest side as the axis,
      the half diagonal of the other two sides as the radius; a sphere itself (half length 0);
      a mesh the capsule of its bounding box. */
  static std::pair<cost::RobotShape, Eigen::Isometry3d> capsuleAround(const CollisionShape& shape);
  /** \brief The robot model. */
  const RobotModel& model() const { return *model_; }
  /** \brief World pose of the base link. */
  const Eigen::Isometry3d& basePose() const { return base_; }
  /** \brief The body points (link and link-frame position). */
  const std::vector<BodyPoint>& bodyPointDefinitions() const { return points_; }
  /** \brief Chain link of body \p i. */
  int bodyLink(int i) const { return bodyLinks_.at(i); }
  /** \brief Collision shape of body \p i. */
  const CollisionShape& bodyShape(int i) const { return *bodyShapes_.at(i); }
  /** \brief Link pairs excluded from self-collision (as given). */
  const std::vector<std::pair<std::string, std::string>>& allowedPairs() const { return allowed_; }
  /** \brief The self-collision checker. */
  const SelfCollisionChecker& selfCollision() const { return self_; }

 private:
  RobotModelConstPtr model_;
  Eigen::Isometry3d base_;
  bool compound_ = false;
  std::vector<BodyPoint> points_;
  std::vector<int> bodyLinks_;
  std::vector<const CollisionShape*> bodyShapes_;
  std::vector<std::pair<std::string, std::string>> allowed_;
  SelfCollisionChecker self_;
  cost::MovingBodyConstPtr contact_;
};

/** \brief Shared pointer to an immutable arm geometry. */
using ArmGeometryConstPtr = std::shared_ptr<const ArmGeometry>;

}  // namespace ompl_deform::arm
