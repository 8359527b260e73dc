#pragma once
#include <ompl/base/Planner.h>
#include <map>
#include <string>
#include <vector>

namespace ompl_deform::planning {

/** \brief Planners by name, as written in benchmark configs and on the command line:
    deformation_prmstar (ours) and the stock OMPL planners prm, prmstar, lazyprmstar, rrt,
    rrtconnect, rrtstar, informedrrtstar, bitstar, abitstar, fmt, bfmt, trrt, kpiece. */
class PlannerFactory {
 public:
  /** \brief Names, ours first. */
  static std::vector<std::string> names();
  /** \brief Planner \p name over \p si; throws PlanningError for an unknown name (listing the
      known ones). */
  static ompl::base::PlannerPtr make(const std::string& name,
                                     const ompl::base::SpaceInformationPtr& si);
  /** \brief Set \p params on \p planner through its ParamSet; an unknown parameter or a value
      the planner rejects is a PlanningError naming the planner, parameter and the parameters
      it has. */
  static void setParams(ompl::base::Planner& planner,
                        const std::map<std::string, std::string>& params);
};

}  // namespace ompl_deform::planning
