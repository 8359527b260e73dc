#include "ompl_deform/planning/GpDeformationCost.h"

#include <algorithm>
#include <stdexcept>

#include "ompl_deform/planning/PlanningError.h"

namespace ompl_deform::planning {

namespace {
const gp::CostModel& checked(const gp::CostModelPtr& model, const std::string& name) {
  if (!model) throw PlanningError("GpDeformationCost '" + name + "': cost model is null");
  return *model;
}
}  // namespace

GpDeformationCost::GpDeformationCost(gp::CostModelPtr model, std::string name,
                                     const Eigen::Isometry3d& pose)
    : DeformationCostFunction(name, checked(model, name).radius(), checked(model, name).dim(),
                              pose),
      model_(std::move(model)),
      param_(model_->dim(), model_->radius(), 0.0) {}

GpDeformationCostPtr GpDeformationCost::create(gp::CostModelPtr model, std::string name,
                                               const Eigen::Isometry3d& pose) {
  return std::make_shared<GpDeformationCost>(std::move(model), std::move(name), pose);
}

GpDeformationCostPtr GpDeformationCost::read(const std::string& modelFile, std::string name,
                                             const Eigen::Isometry3d& pose,
                                             const std::string& expectedObject) {
  gp::CostModelPtr model;
  try {
    model = gp::CostModel::read(modelFile, expectedObject);
  } catch (const std::exception& e) {
    throw PlanningError("deformable '" + name + "': cannot load GP model file '" + modelFile +
                        "': " + e.what());
  }
  return create(std::move(model), std::move(name), pose);
}

GpDeformationCost::Evaluation GpDeformationCost::evaluate(const Eigen::Vector3d& a,
                                                          const Eigen::Vector3d& b) const {
  Evaluation ev;
  const Eigen::Isometry3d inv = pose().inverse();
  ev.overlaps = param_.intersect(inv * a, inv * b, ev.segment);
  if (!ev.overlaps) return ev;
  const auto& seg = ev.segment;
  const Eigen::VectorXd x1 = param_.toInput(seg.start, seg.end, seg.l1);
  ev.atEnd = model_->predict(x1.data());
  // l2 == 0 exactly when a is outside (intersect clips it to the entry point); a start a few
  // ulps inside from rounding counts as outside too, so entry points cost like outside ones.
  ev.startEvaluated = seg.l2 > 1e-12 * param_.radius();
  if (ev.startEvaluated) {
    const Eigen::VectorXd x2 = param_.toInput(seg.start, seg.end, seg.l2);
    ev.atStart = model_->predict(x2.data());
  }
  return ev;
}

gp::Prediction GpDeformationCost::segmentCost(const Eigen::Vector3d& a,
                                              const Eigen::Vector3d& b) const {
  const Evaluation ev = evaluate(a, b);
  if (!ev.overlaps) return {};
  // Variances add: the correlation of the two predictions is ignored (an upper bound).
  return {std::max(0.0, ev.unclampedMean()), ev.atEnd.variance + ev.atStart.variance};
}

}  // namespace ompl_deform::planning
