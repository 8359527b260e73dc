#pragma once
#include <stdexcept>
#include <string>

namespace ompl_deform::navigation {

/** \brief Error of the navigation module: a malformed map (YAML or PGM) or navigation scene
    file (the message names the file and the field), a start or goal in an occupied cell, an
    unsupported state space. */
class NavigationError : public std::runtime_error {
 public:
  /** \brief Error with message \p what. */
  explicit NavigationError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace ompl_deform::navigation
