#pragma once
#include <stdexcept>
#include <string>

namespace ompl_deform::io {

/** \brief Error raised for an input or output path that cannot be used (missing, not a regular
    file, too large, an input given as output, an unwritable folder). The message names the
    path. */
class IoError : public std::runtime_error {
 public:
  /** \brief Construct with a human-readable message. */
  explicit IoError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace ompl_deform::io
