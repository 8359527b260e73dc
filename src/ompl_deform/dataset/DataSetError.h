#pragma once
#include <stdexcept>
#include <string>

namespace ompl_deform::dataset {

/** \brief Error raised for a data set that cannot be read, written or combined (bad file, wrong
 * shapes or values, mismatched sets, a row index out of range). The message names the file and line
 * or the field concerned. */
class DataSetError : public std::runtime_error {
 public:
  /** \brief Construct with a human-readable message. */
  explicit DataSetError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace ompl_deform::dataset
