#pragma once
#include <stdexcept>
#include <string>

#include "ompl_deform/util/IoError.h"

namespace ompl_deform::fem {

/** \brief Error raised for invalid meshes, materials, files or unsolvable problems.
    The message always names the offending file, line, field or element. */
class FemError : public std::runtime_error {
 public:
  /** \brief Construct with a human-readable message. */
  explicit FemError(const std::string& what) : std::runtime_error(what) {}
};

/** \brief Call \p f, turning a util::IoError (a path check) into a FemError with the same
    message, so that fem functions throw only FemError. */
template <class F>
auto asFemError(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const util::IoError& e) {
    throw FemError(e.what());
  }
}

}  // namespace ompl_deform::fem
