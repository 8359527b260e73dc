#pragma once
#include <Eigen/Core>
#include <string>

#include "ompl_deform/fem/Material.h"

namespace ompl_deform::fem {

/** \brief An estimated material: the fem::Material and the 95 % intervals of E and nu
    (NaN when unknown). */
struct MaterialEstimate {
  /** \brief The material (E in Pa, nu, density in kg/m^3). */
  Material material;
  /** \brief 95 % confidence interval (low, high) of E (Pa). */
  Eigen::Vector2d youngsModulusInterval = Eigen::Vector2d::Constant(NAN);
  /** \brief 95 % confidence interval (low, high) of nu. */
  Eigen::Vector2d poissonRatioInterval = Eigen::Vector2d::Constant(NAN);
};

/** \brief The material file written by `ompl-deform estimate` and read by `generate
    --material` and the scene format (`material: {file: ...}`; docs/estimation.md): a small
    YAML subset, one `key: value` per line, `#` comments:

        format: ompl_deform-material
        version: 1
        youngs_modulus: 10000              # Pa
        youngs_modulus_ci95: [9900, 10100] # optional
        poisson_ratio: 0.3
        poisson_ratio_ci95: [0.29, 0.31]   # optional
        density: 100                       # kg/m^3

    Every key at most once; unknown keys are errors. */
class MaterialFile {
 public:
  /** \brief Version written and accepted. */
  static constexpr int kVersion = 1;
  /** \brief Write \p m to \p path atomically; throws FemError naming the path. */
  static void write(const std::string& path, const MaterialEstimate& m);
  /** \brief Read and validate \p path; throws FemError "<path>:<line>: ..." for any
      syntax error, unknown or repeated key, missing key or invalid value. */
  static MaterialEstimate read(const std::string& path);
};

}  // namespace ompl_deform::fem
