#pragma once
#include <Eigen/Core>

namespace ompl_deform::gp {

/** \brief Maps data-set inputs to kernel features: dim 2 rows [theta_s, theta_e, l] become
    (u_s [2], u_e [2], l); dim 3 rows [theta_s, phi_s, theta_e, phi_e, l] become
    (u_s [3], u_e [3], l), u = (cos phi cos theta, cos phi sin theta, sin phi). The embedding
    removes the 2 pi wrap-around of the angles (MacKay 1998, Eq. 5.7). */
class TrajectoryFeatures {
 public:
  /** \brief Number of raw inputs for data-set dimension \p dim (3 or 5). */
  static int inputDim(int dim) { return dim == 2 ? 3 : 5; }
  /** \brief Number of features for data-set dimension \p dim (5 or 7). */
  static int featureDim(int dim) { return dim == 2 ? 5 : 7; }
  /** \brief Embed the rows of \p raw (n x inputDim). */
  static Eigen::MatrixXd embed(const Eigen::MatrixXd& raw, int dim);
  /** \brief Embed one raw input into \p out (featureDim values). */
  static void embedRow(const double* raw, int dim, double* out);
};

}  // namespace ompl_deform::gp
