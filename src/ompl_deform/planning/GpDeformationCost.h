#pragma once
#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "ompl_deform/cost/TrajectoryParametrisation.h"
#include "ompl_deform/gp/CostModel.h"
#include "ompl_deform/planning/DeformationCostFunction.h"

namespace ompl_deform::planning {

class GpDeformationCost;
/** \brief Shared pointer to a GP deformation cost. */
using GpDeformationCostPtr = std::shared_ptr<GpDeformationCost>;

/** \brief Deformation cost of one placed object predicted by its learnt GP model (thesis
    6.1.2, Eq. 6.2, Figure 6.3): the planner's default cost function.

    segmentCost(a, b): a and b are moved into the object frame and clipped with the model's
    bounding circle (dim 2) or sphere (dim 3) by cost::TrajectoryParametrisation::intersect,
    giving the entry s, exit e and the lengths l1 (clipped end) and l2 (clipped start) from s.
    The mean is max(0, GP(s, e, l1) - GP(s, e, l2)), the second term skipped (0) when a lies
    outside the sphere (l2 == 0). The variance is var(l1) + var(l2) when both are evaluated:
    this ignores the (positive) correlation of the two predictions, so it is an upper bound of
    the variance of the difference. Stateless apart from the pose; segmentCost() is thread
    safe (gp::CostModel::predict is). */
class GpDeformationCost : public DeformationCostFunction {
 public:
  /** \brief The two GP evaluations behind one segmentCost() call. */
  struct Evaluation {
    /** \brief True if a part of positive length of the segment lies inside the sphere. */
    bool overlaps = false;
    /** \brief The clipped segment (object frame). */
    cost::TrajectoryParametrisation::Segment segment;
    /** \brief GP(s, e, l1). */
    gp::Prediction atEnd;
    /** \brief GP(s, e, l2); {0, 0} when a is outside (not evaluated). */
    gp::Prediction atStart;
    /** \brief True if GP(s, e, l2) was evaluated (a inside the sphere). */
    bool startEvaluated = false;
    /** \brief atEnd.mean - atStart.mean before clamping at 0. */
    double unclampedMean() const { return atEnd.mean - atStart.mean; }
  };

  /** \brief Cost of \p model placed as instance \p name at world \p pose (dim 2: the model's
      circle lies in the object frame's xy plane). Throws PlanningError for a null
      model. */
  GpDeformationCost(gp::CostModelPtr model, std::string name,
                    const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity());
  /** \brief Shared-pointer form of the constructor. */
  static GpDeformationCostPtr create(gp::CostModelPtr model, std::string name,
                                     const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity());
  /** \brief Load the model file \p modelFile (gp::CostModel::load; if \p expectedObject is not
      empty the model must describe that object) and place it. Throws PlanningError naming
      the instance and the file when loading fails. */
  static GpDeformationCostPtr read(const std::string& modelFile, std::string name,
                                   const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity(),
                                   const std::string& expectedObject = "");

  /** \brief Eq. 6.2 for the world segment \p a -> \p b; exactly {0, 0} if it misses. */
  gp::Prediction segmentCost(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const override;
  /** \brief The clipping and both GP predictions of segmentCost() (for tests and reports). */
  Evaluation evaluate(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;

  /** \brief The model. */
  const gp::CostModel& model() const { return *model_; }
  /** \brief The parametrisation (model dimension and radius, plane z = 0). */
  const cost::TrajectoryParametrisation& parametrisation() const { return param_; }

 private:
  gp::CostModelPtr model_;
  cost::TrajectoryParametrisation param_;
};

}  // namespace ompl_deform::planning
