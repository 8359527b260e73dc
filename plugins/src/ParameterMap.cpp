#include "ompl_deform_plugins/ParameterMap.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "ompl_deform_plugins/PluginError.h"

namespace ompl_deform_plugins {

ParameterReader::ParameterReader(const ParameterMap& params, std::string owner)
    : params_(params), owner_(std::move(owner)) {}

bool ParameterReader::has(const std::string& key) {
  used_.insert(key);
  return params_.count(key) > 0;
}

std::string ParameterReader::string(const std::string& key) {
  if (!has(key)) throw PluginError(owner_ + ": missing parameter '" + key + "'");
  return params_.at(key);
}

std::string ParameterReader::string(const std::string& key, const std::string& fallback) {
  return has(key) ? params_.at(key) : fallback;
}

double ParameterReader::number(const std::string& key, double fallback, double lo, double hi) {
  if (!has(key)) return fallback;
  const std::string& text = params_.at(key);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v) || v < lo || v > hi) {
    std::ostringstream m;
    m << owner_ << ": parameter '" << key << "' must be a number in [" << lo << ", " << hi
      << "], got '" << text << "'";
    throw PluginError(m.str());
  }
  return v;
}

ParameterMap ParameterReader::unused() const {
  ParameterMap rest;
  for (const auto& [key, value] : params_)
    if (used_.count(key) == 0) rest.emplace(key, value);
  return rest;
}

void ParameterReader::rejectUnused(const std::string& known) const {
  const ParameterMap rest = unused();
  if (rest.empty()) return;
  std::string names;
  for (const auto& [key, value] : rest) names += (names.empty() ? "'" : ", '") + key + "'";
  throw PluginError(owner_ + ": unknown parameter " + names + " (known: " + known + ")");
}

}  // namespace ompl_deform_plugins
