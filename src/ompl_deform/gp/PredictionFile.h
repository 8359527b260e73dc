#pragma once
#include <Eigen/Core>
#include <string>

namespace ompl_deform::gp {

/** \brief CSV files of `ompl-deform predict`.

    Rows file: one trajectory per line in the parametrisation of the model's data set, the
    input columns of the data-set format (docs/dataset-format.md) separated by commas:
    theta_s,theta_e,l (dim 2) or theta_s,phi_s,theta_e,phi_e,l (dim 3), angles in radians,
    l in metres. An optional first line names the columns exactly so; blank lines are skipped.
    Every value must be finite and inside the parametrisation (theta in [0, 2 pi], phi in
    [-pi/2, pi/2], 0 <= l <= 2 radius).

    Predictions file: a header line (the input names, mean, sd), then per row its inputs, the
    predictive mean and standard deviation (J), all with 17 significant digits. */
class PredictionFile {
 public:
  /** \brief Header line of a rows file of dimension \p dim (no newline). */
  static std::string inputHeader(int dim);
  /** \brief Read the rows of \p path for a model of dimension \p dim and radius \p radius
      (one row per matrix row); throws GpError naming the file and line. */
  static Eigen::MatrixXd readRows(const std::string& path, int dim, double radius);
  /** \brief Write \p inputs with their predictive \p mean and \p variance (sd = sqrt)
      atomically to \p path. */
  static void write(const std::string& path, int dim, const Eigen::MatrixXd& inputs,
                    const Eigen::VectorXd& mean, const Eigen::VectorXd& variance);
};

}  // namespace ompl_deform::gp
