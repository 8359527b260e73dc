#pragma once
#include <string>

namespace ompl_deform::fem {

/** \brief Linear isotropic elastic material in SI units (Pa, kg/m^3).

    The thesis quotes Young's modulus in N/dm^2; 1 N/dm^2 = 100 Pa (see fromThesisUnits). */
struct Material {
  /** \brief Young's modulus E in Pa; must be > 0. */
  double youngsModulus = 1.0e4;
  /** \brief Poisson ratio nu; must lie in [0, 0.5). */
  double poissonRatio = 0.3;
  /** \brief Mass density in kg/m^3; must be > 0. */
  double density = 100.0;
  /** \brief Rayleigh mass-proportional damping a in D = a M + b K (1/s); >= 0. */
  double massDamping = 0.0;
  /** \brief Rayleigh stiffness-proportional damping b in D = a M + b K (s); >= 0. */
  double stiffnessDamping = 0.0;

  /** \brief Throw FemError naming the field (prefixed by \p source) if a value is invalid. */
  void validate(const std::string& source = "material") const;
  /** \brief Lame's first parameter lambda = E nu / ((1 + nu)(1 - 2 nu)). */
  double lambda() const;
  /** \brief Shear modulus mu = E / (2 (1 + nu)). */
  double mu() const;

  /** \brief Build a material from thesis units: E in N/dm^2, density in kg/m^3. */
  static Material fromThesisUnits(double eNPerDm2, double nu, double density);
};

/** \brief Convert a modulus given with the unit string \p unit ("Pa", "kPa", "MPa", "N/dm^2",
    "N/m^2") to Pa; throws FemError naming \p field for an unknown unit. */
double modulusToPascal(double value, const std::string& unit, const std::string& field);

}  // namespace ompl_deform::fem
