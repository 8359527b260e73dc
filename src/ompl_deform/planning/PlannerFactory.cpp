#include "ompl_deform/planning/PlannerFactory.h"

#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <functional>

#include "ompl_deform/planning/DeformationPRMstar.h"
#include "ompl_deform/planning/PlanningError.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_deform::planning {

namespace {

using Maker = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)>;

template <class P>
Maker maker() {
  return [](const ob::SpaceInformationPtr& si) { return std::make_shared<P>(si); };
}

const std::vector<std::pair<std::string, Maker>>& registry() {
  static const std::vector<std::pair<std::string, Maker>> r = {
      {"deformation_prmstar", maker<DeformationPRMstar>()},
      {"prm", maker<og::PRM>()},
      {"prmstar", maker<og::PRMstar>()},
      {"lazyprmstar", maker<og::LazyPRMstar>()},
      {"rrt", maker<og::RRT>()},
      {"rrtconnect", maker<og::RRTConnect>()},
      {"rrtstar", maker<og::RRTstar>()},
      {"informedrrtstar", maker<og::InformedRRTstar>()},
      {"bitstar", maker<og::BITstar>()},
      {"abitstar", maker<og::ABITstar>()},
      {"fmt", maker<og::FMT>()},
      {"bfmt", maker<og::BFMT>()},
      {"trrt", maker<og::TRRT>()},
      {"kpiece", maker<og::KPIECE1>()}};
  return r;
}

}  // namespace

std::vector<std::string> PlannerFactory::names() {
  std::vector<std::string> n;
  for (const auto& [name, make] : registry()) n.push_back(name);
  return n;
}

ob::PlannerPtr PlannerFactory::make(const std::string& name, const ob::SpaceInformationPtr& si) {
  for (const auto& [n, make] : registry())
    if (n == name) return make(si);
  std::string known;
  for (const auto& n : names()) known += (known.empty() ? "" : ", ") + n;
  throw PlanningError("unknown planner '" + name + "' (known: " + known + ")");
}

void PlannerFactory::setParams(ob::Planner& planner,
                               const std::map<std::string, std::string>& params) {
  ob::ParamSet& ps = planner.params();
  for (const auto& [key, value] : params) {
    if (!ps.hasParam(key)) {
      std::vector<std::string> names;
      ps.getParamNames(names);
      std::string known;
      for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
      throw PlanningError("planner " + planner.getName() + ": unknown parameter '" + key +
                          "' (it has: " + known + ")");
    }
    if (!ps.setParam(key, value))
      throw PlanningError("planner " + planner.getName() + ": parameter " + key +
                          " rejected value '" + value + "'");
  }
}

}  // namespace ompl_deform::planning
