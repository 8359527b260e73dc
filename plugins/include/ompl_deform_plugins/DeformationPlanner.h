#pragma once
#include <memory>

#include <ompl_deform/planning/DeformationCostObjective.h>
#include <ompl_deform/planning/DeformationPRMstar.h>

namespace ompl_deform_plugins {

/** \brief DeformationPRMstar that brings its own DeformationCostObjective: every problem
    definition it is given gets that objective installed (MoveIt sets path length, or one of
    its five named objectives, on the problem definition before it calls the planner). */
class DeformationPlanner : public ompl_deform::planning::DeformationPRMstar {
 public:
  /** \brief Planner over \p si that plans with \p objective (not null). */
  DeformationPlanner(const ompl::base::SpaceInformationPtr& si,
                     ompl_deform::planning::DeformationCostObjectivePtr objective);
  /** \brief Install the objective on \p pdef, then use it as DeformationPRMstar does. */
  void setProblemDefinition(const ompl::base::ProblemDefinitionPtr& pdef) override;
  /** \brief The installed objective. */
  const ompl_deform::planning::DeformationCostObjectivePtr& deformationObjective() const {
    return objective_;
  }

 private:
  ompl_deform::planning::DeformationCostObjectivePtr objective_;
};

/** \brief Shared pointer to a deformation planner. */
using DeformationPlannerPtr = std::shared_ptr<DeformationPlanner>;

}  // namespace ompl_deform_plugins
