#include "ompl_deform/estimation/MaterialFile.h"

#include "ompl_deform/estimation/EstimationError.h"

namespace ompl_deform::estimation {

void MaterialFile::write(const std::string& path, const MaterialEstimate& m) {
  asEstimationError([&] { fem::MaterialFile::write(path, m); });
}

MaterialEstimate MaterialFile::read(const std::string& path) {
  return asEstimationError([&] { return fem::MaterialFile::read(path); });
}

}  // namespace ompl_deform::estimation
