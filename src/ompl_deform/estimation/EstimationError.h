#pragma once
#include <stdexcept>
#include <string>

#include "ompl_deform/fem/FemError.h"
#include "ompl_deform/util/IoError.h"

namespace ompl_deform::estimation {

/** \brief Error raised for invalid samples, files or estimation problems. The message always
    names the offending file, line, sample or field. */
class EstimationError : public std::runtime_error {
 public:
  /** \brief Construct with a human-readable message. */
  explicit EstimationError(const std::string& what) : std::runtime_error(what) {}
};

/** \brief Call \p f, turning a fem::FemError (mesh, material or file-reader error) into an
    EstimationError with the same message, so that estimation functions throw only
    EstimationError. */
template <class F>
auto asEstimationError(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const fem::FemError& e) {
    throw EstimationError(e.what());
  } catch (const util::IoError& e) {
    throw EstimationError(e.what());
  }
}

}  // namespace ompl_deform::estimation
