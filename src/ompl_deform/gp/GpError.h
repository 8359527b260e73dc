#pragma once
#include <stdexcept>
#include <string>

namespace ompl_deform::gp {

/** \brief Error raised by the GP library: failed factorisations, bad model files, invalid
    options. The message names the file, field or matrix size concerned. */
class GpError : public std::runtime_error {
 public:
  /** \brief Construct with a human-readable message. */
  explicit GpError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace ompl_deform::gp
