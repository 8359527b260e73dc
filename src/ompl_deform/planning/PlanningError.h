#pragma once
#include <stdexcept>
#include <string>

namespace ompl_deform::planning {

/** \brief Error of the planning module: a bad scene file (with file, line and key), an
    unsupported state space, an unknown planner or backend name, a corrupt roadmap file. */
class PlanningError : public std::runtime_error {
 public:
  /** \brief Error with message \p what. */
  explicit PlanningError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace ompl_deform::planning
