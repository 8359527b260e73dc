#include "ompl_deform/fem/Material.h"

#include <cmath>
#include <sstream>

#include "ompl_deform/fem/FemError.h"

namespace ompl_deform::fem {

namespace {
void fail(const std::string& source, const std::string& field, double v, const char* rule) {
  std::ostringstream s;
  s << source << ": " << field << " = " << v << " is invalid (" << rule << ")";
  throw FemError(s.str());
}
}  // namespace

void Material::validate(const std::string& source) const {
  if (!std::isfinite(youngsModulus) || youngsModulus <= 0)
    fail(source, "youngs_modulus", youngsModulus, "must be > 0");
  if (!std::isfinite(poissonRatio) || poissonRatio < 0 || poissonRatio >= 0.5)
    fail(source, "poisson_ratio", poissonRatio, "must lie in [0, 0.5)");
  if (!std::isfinite(density) || density <= 0) fail(source, "density", density, "must be > 0");
  if (!std::isfinite(massDamping) || massDamping < 0)
    fail(source, "mass_damping", massDamping, "must be >= 0");
  if (!std::isfinite(stiffnessDamping) || stiffnessDamping < 0)
    fail(source, "stiffness_damping", stiffnessDamping, "must be >= 0");
}

double Material::lambda() const {
  return youngsModulus * poissonRatio / ((1 + poissonRatio) * (1 - 2 * poissonRatio));
}

double Material::mu() const { return youngsModulus / (2 * (1 + poissonRatio)); }

Material Material::fromThesisUnits(double eNPerDm2, double nu, double density) {
  Material m;
  m.youngsModulus = eNPerDm2 * 100.0;
  m.poissonRatio = nu;
  m.density = density;
  return m;
}

double modulusToPascal(double value, const std::string& unit, const std::string& field) {
  if (unit == "Pa" || unit == "N/m^2") return value;
  if (unit == "kPa") return value * 1e3;
  if (unit == "MPa") return value * 1e6;
  if (unit == "N/dm^2") return value * 100.0;
  throw FemError(field + ": unknown unit '" + unit + "' (use Pa, kPa, MPa, N/m^2 or N/dm^2)");
}

}  // namespace ompl_deform::fem
