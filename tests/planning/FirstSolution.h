#pragma once
// The multi-query fast path of DeformationPRMstar in tests: stop at the first exact solution
// (the optimum of a connected, already built roadmap), or after a time limit.
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>

namespace planning_test {

inline ompl::base::PlannerTerminationCondition firstSolution(
    const ompl::base::ProblemDefinitionPtr& pdef, double seconds) {
  return ompl::base::plannerOrTerminationCondition(
      ompl::base::timedPlannerTerminationCondition(seconds),
      ompl::base::exactSolnPlannerTerminationCondition(pdef));
}

}  // namespace planning_test
