#pragma once
#include <string>
#include <vector>

namespace ompl_deform::util {

/** \brief The field splitting shared by our comma-separated readers (prediction rows, probe
    logs): plain commas, no quoting, blanks around fields removed. */
class CsvLine {
 public:
  /** \brief \p text without leading and trailing spaces, tabs and carriage returns. */
  static std::string trim(const std::string& text);
  /** \brief The comma-separated fields of \p line, each trimmed; a trailing comma gives a last
      empty field, and an empty line one empty field. */
  static std::vector<std::string> split(const std::string& line);
};

}  // namespace ompl_deform::util
