#pragma once
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <string>
#include <vector>

namespace ompl_deform::util {

/** \brief Strict, checked accessors over yaml-cpp for one file: every error is an IoError
    "<file>:<line>: ..." naming the key (given in full, e.g. 'obstacles[0].size'), so that a
    scene or configuration error points at the line to fix. Unknown and repeated keys are
    errors, not ignored. */
class YamlReader {
 public:
  /** \brief Reader for the YAML text of \p file (used in every message). */
  explicit YamlReader(std::string file);

  /** \brief Parse \p text; a syntax error throws "<file>:<line>: YAML syntax error: ...". */
  YAML::Node parse(const std::string& text) const;

  /** \brief "<file>:<line>: " of \p node ("<file>:?: " if the node has no position). */
  std::string where(const YAML::Node& node) const;
  /** \brief Throw "<file>:<line>: '<key>' <message>" for \p node. */
  [[noreturn]] void fail(const YAML::Node& node, const std::string& key,
                         const std::string& message) const;
  /** \brief Throw unless \p node is a mapping whose keys are all in \p allowed and unique;
      keys are named \p context.key (just key if \p context is empty). */
  void checkKeys(const YAML::Node& node, const std::string& context,
                 const std::vector<std::string>& allowed) const;
  /** \brief Child \p key of the mapping \p parent; throws "missing key '<context.key>'". */
  YAML::Node required(const YAML::Node& parent, const std::string& key,
                      const std::string& context) const;

  /** \brief A finite number. */
  double number(const YAML::Node& node, const std::string& key) const;
  /** \brief A finite number > 0. */
  double positive(const YAML::Node& node, const std::string& key) const;
  /** \brief An int. */
  int integer(const YAML::Node& node, const std::string& key) const;
  /** \brief A non-empty string. */
  std::string string(const YAML::Node& node, const std::string& key) const;
  /** \brief A list of finite numbers whose length is one of \p sizes. */
  std::vector<double> numbers(const YAML::Node& node, const std::string& key,
                              std::initializer_list<std::size_t> sizes) const;

  /** \brief \p key below \p context ("context.key", or \p key if \p context is empty). */
  static std::string join(const std::string& context, const std::string& key);
  /** \brief The file named in messages. */
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

}  // namespace ompl_deform::util
