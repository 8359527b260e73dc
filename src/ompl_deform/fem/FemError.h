#pragma once
#include <stdexcept>
#include <string>

namespace ompl_deform::fem {

/** \brief Error raised for invalid meshes, materials, files or unsolvable problems.
    The message always names the offending file, line, field or element. */
class FemError : public std::runtime_error {
 public:
  /** \brief Construct with a human-readable message. */
  explicit FemError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace ompl_deform::fem
