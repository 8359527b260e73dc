#pragma once
// Small checked accessors over yaml-cpp: every error names the file, line and key.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <algorithm>
#include <initializer_list>
#include <set>
#include <stdexcept>
#include <string>

namespace ompl_deform::cli {

/** \brief "file:line: " prefix for errors about \p node. */
inline std::string where(const std::string& file, const YAML::Node& node) {
  return file + ":" + std::to_string(std::max(node.Mark().line, 0) + 1) + ": ";  // null: line 1
}

/** \brief Throw if \p node has a key outside \p allowed or a key given twice (names
    \p context.key). */
inline void checkKeys(const std::string& file, const YAML::Node& node, const std::string& context,
                      std::initializer_list<const char*> allowed) {
  if (!node.IsMap()) throw std::runtime_error(where(file, node) + context + " must be a mapping");
  std::set<std::string> seen;
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (!seen.insert(key).second)
      throw std::runtime_error(where(file, kv.first) + "key '" + context + "." + key +
                               "' is given twice");
    bool ok = false;
    for (const char* a : allowed) ok = ok || key == a;
    if (!ok) {
      std::string list;
      for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
      throw std::runtime_error(where(file, kv.first) + "unknown key '" + context + "." + key +
                               "' (expected one of: " + list + ")");
    }
  }
}

/** \brief Read a scalar of type T from \p node, with an error naming \p key. */
template <class T>
T get(const std::string& file, const YAML::Node& node, const std::string& key) {
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw std::runtime_error(where(file, node) + "'" + key + "' has an invalid value");
  }
}

/** \brief Read a finite number. */
inline double getNumber(const std::string& file, const YAML::Node& node, const std::string& key) {
  const double v = get<double>(file, node, key);
  if (!std::isfinite(v))
    throw std::runtime_error(where(file, node) + "'" + key + "' is not finite");
  return v;
}

/** \brief Read a 3-vector given as a sequence [x, y, z]. */
inline Eigen::Vector3d getVector3(const std::string& file, const YAML::Node& node,
                                  const std::string& key) {
  if (!node.IsSequence() || node.size() != 3)
    throw std::runtime_error(where(file, node) + "'" + key + "' must be a list of 3 numbers");
  return {getNumber(file, node[0], key), getNumber(file, node[1], key),
          getNumber(file, node[2], key)};
}

}  // namespace ompl_deform::cli
