#pragma once
#include <string>

#include "ompl_deform/fem/MaterialFile.h"

namespace ompl_deform::estimation {

/** \brief An estimated material and its 95 % intervals (fem::MaterialEstimate). */
using MaterialEstimate = fem::MaterialEstimate;

/** \brief fem::MaterialFile with the estimation module's errors (EstimationError). */
class MaterialFile {
 public:
  /** \brief Version written and accepted. */
  static constexpr int kVersion = fem::MaterialFile::kVersion;
  /** \brief Write \p m to \p path atomically; throws EstimationError naming the path. */
  static void write(const std::string& path, const MaterialEstimate& m);
  /** \brief Read and validate \p path; throws EstimationError "<path>:<line>: ...". */
  static MaterialEstimate read(const std::string& path);
};

}  // namespace ompl_deform::estimation
