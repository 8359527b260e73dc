#include "ompl_deform/util/YamlReader.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "ompl_deform/util/IoError.h"

namespace ompl_deform::util {

YamlReader::YamlReader(std::string file) : file_(std::move(file)) {}

YAML::Node YamlReader::parse(const std::string& text) const {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw IoError(file_ + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
}

std::string YamlReader::where(const YAML::Node& node) const {
  const int line = node.Mark().line;
  return file_ + ":" + (line >= 0 ? std::to_string(line + 1) : std::string("?")) + ": ";
}

void YamlReader::fail(const YAML::Node& node, const std::string& key,
                      const std::string& message) const {
  throw IoError(where(node) + "'" + key + "' " + message);
}

void YamlReader::checkKeys(const YAML::Node& node, const std::string& context,
                           const std::vector<std::string>& allowed) const {
  if (!node.IsMap()) fail(node, context, "must be a mapping");
  std::set<std::string> seen;
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    const std::string full = join(context, key);
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw IoError(where(kv.first) + "unknown key '" + full + "' (expected one of: " + list + ")");
    }
    if (!seen.insert(key).second)
      throw IoError(where(kv.first) + "key '" + full + "' is given twice");
  }
}

YAML::Node YamlReader::required(const YAML::Node& parent, const std::string& key,
                                const std::string& context) const {
  YAML::Node n = parent[key];
  if (!n) throw IoError(where(parent) + "missing key '" + join(context, key) + "'");
  return n;
}

double YamlReader::number(const YAML::Node& node, const std::string& key) const {
  double v = 0;
  try {
    if (!node.IsScalar()) fail(node, key, "must be a number");
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(node, key, "has an invalid value '" + node.Scalar() + "' (need a number)");
  }
  if (!std::isfinite(v)) fail(node, key, "is not finite");
  return v;
}

double YamlReader::positive(const YAML::Node& node, const std::string& key) const {
  const double v = number(node, key);
  if (!(v > 0)) fail(node, key, "must be positive (got " + node.Scalar() + ")");
  return v;
}

int YamlReader::integer(const YAML::Node& node, const std::string& key) const {
  try {
    if (!node.IsScalar()) fail(node, key, "must be an integer");
    return node.as<int>();
  } catch (const YAML::Exception&) {
    fail(node, key, "has an invalid value '" + node.Scalar() + "' (need an integer)");
  }
}

std::string YamlReader::string(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar() || node.Scalar().empty()) fail(node, key, "must be a non-empty string");
  return node.Scalar();
}

std::vector<double> YamlReader::numbers(const YAML::Node& node, const std::string& key,
                                        std::initializer_list<std::size_t> sizes) const {
  const bool okSize =
      node.IsSequence() && std::find(sizes.begin(), sizes.end(), node.size()) != sizes.end();
  if (!okSize) {
    std::string want;
    for (std::size_t s : sizes) want += (want.empty() ? "" : " or ") + std::to_string(s);
    fail(node, key,
         "must be a list of " + want + " numbers" +
             (node.IsSequence() ? " (got " + std::to_string(node.size()) + ")" : ""));
  }
  std::vector<double> v;
  for (const auto& e : node) v.push_back(number(e, key));
  return v;
}

std::string YamlReader::join(const std::string& context, const std::string& key) {
  return context.empty() ? key : context + "." + key;
}

}  // namespace ompl_deform::util
