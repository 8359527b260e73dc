#pragma once
#include <map>
#include <set>
#include <string>

namespace ompl_deform_plugins {

/** \brief Parameters by name as strings, as MoveIt's ompl_planning.yaml gives them. */
using ParameterMap = std::map<std::string, std::string>;

/** \brief Reads typed values out of a ParameterMap and tracks which names were used, so
    that names nobody asked for can be reported as unknown. Errors name \p owner. */
class ParameterReader {
 public:
  /** \brief Reader of \p params for messages about \p owner (a plugin or planner name). */
  ParameterReader(const ParameterMap& params, std::string owner);
  /** \brief True if \p key is given (and marks it used). */
  bool has(const std::string& key);
  /** \brief The value of \p key; PluginError if it is missing. */
  std::string string(const std::string& key);
  /** \brief The value of \p key, or \p fallback if it is missing. */
  std::string string(const std::string& key, const std::string& fallback);
  /** \brief The finite number \p key in [\p lo, \p hi], or \p fallback if missing; PluginError
      for text that is not such a number. */
  double number(const std::string& key, double fallback, double lo, double hi);
  /** \brief The parameters not read so far (to pass on, e.g. to a planner's ParamSet). */
  ParameterMap unused() const;
  /** \brief PluginError listing the unused names and \p known if any parameter was not
      read. */
  void rejectUnused(const std::string& known) const;

 private:
  const ParameterMap& params_;
  std::string owner_;
  std::set<std::string> used_;
};

}  // namespace ompl_deform_plugins
