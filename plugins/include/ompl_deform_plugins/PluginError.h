#pragma once
#include <stdexcept>
#include <string>

namespace ompl_deform_plugins {

/** \brief Error of the plugin library: a missing or unknown parameter, a value that does not
    parse, a bad request to the planner node. */
class PluginError : public std::runtime_error {
 public:
  /** \brief Error with message \p what. */
  explicit PluginError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace ompl_deform_plugins
