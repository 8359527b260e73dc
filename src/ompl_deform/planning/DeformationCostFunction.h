#pragma once
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "ompl_deform/cost/MovingBody.h"

#include "ompl_deform/gp/Prediction.h"

namespace ompl_deform::planning {

/** \brief Deformation cost of straight robot motions through one placed deformable object
    (thesis 6.1, Eq. 6.2): the world segment a -> b is moved into the object frame, clipped with
    the object's bounding sphere (circle in 2D) and costed as C(s, e, l1) - C(s, e, l2).

    Implementations: GpDeformationCost (the learnt GP, the planner's default) and
    SimulatedDeformationCost (the contact simulation: the "simulate online" baseline and the
    accuracy reference). segmentCost() is const and thread safe; setPose() is not (call it
    while no planner runs). */
class DeformationCostFunction {
 public:
  virtual ~DeformationCostFunction() = default;
  /** \brief Cost of the robot's reference point moving from \p a to \p b (world frame), with
      its variance (0 for simulation). Exactly {0, 0} when the segment misses the bounding
      sphere. */
  virtual gp::Prediction segmentCost(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const = 0;
  /** \brief True if bodyMotionCost() is implemented (SimulatedDeformationCost): the function
      can cost a whole robot body's motion instead of one point's segment. */
  virtual bool simulatesBodies() const { return false; }
  /** \brief Cost of \p body moving through the world poses \p shapePoses (shapePoses[w][i]:
      shape i at waypoint w) from rest, variance 0. Throws PlanningError unless
      simulatesBodies(). */
  virtual gp::Prediction bodyMotionCost(
      const cost::MovingBody& body,
      const std::vector<std::vector<Eigen::Isometry3d>>& shapePoses) const;
  /** \brief Fast conservative test: false only if the segment cannot touch the object (it
      misses the bounding sphere / circle). */
  bool mayAffect(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
    return mayAffectAt(pose_, a, b);
  }
  /** \brief mayAffect for the object placed at \p pose instead of pose(), for a segment
      that stands for a shape reaching \p margin (>= 0) beyond it. */
  bool mayAffectAt(const Eigen::Isometry3d& pose, const Eigen::Vector3d& a,
                   const Eigen::Vector3d& b, double margin = 0) const;
  /** \brief Name of the placed instance. */
  const std::string& name() const { return name_; }
  /** \brief World pose of the object frame. */
  const Eigen::Isometry3d& pose() const { return pose_; }
  /** \brief Move the object (not thread safe). */
  void setPose(const Eigen::Isometry3d& pose) { pose_ = pose; }
  /** \brief Bounding sphere (circle) radius in m. */
  double radius() const { return radius_; }
  /** \brief 2 (circle in the object's xy plane, infinite prism in z) or 3 (sphere). */
  int dimension() const { return dim_; }

 protected:
  /** \brief Base of a cost function named \p name with bounding \p radius, dimension \p dim
      and world \p pose. */
  DeformationCostFunction(std::string name, double radius, int dim, const Eigen::Isometry3d& pose)
      : name_(std::move(name)), radius_(radius), dim_(dim), pose_(pose) {}

 private:
  std::string name_;
  double radius_ = 1;
  int dim_ = 2;
  Eigen::Isometry3d pose_ = Eigen::Isometry3d::Identity();
};

/** \brief Shared pointer to a deformation cost function. */
using DeformationCostFunctionPtr = std::shared_ptr<DeformationCostFunction>;

}  // namespace ompl_deform::planning
