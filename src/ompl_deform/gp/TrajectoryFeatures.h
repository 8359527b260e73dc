#pragma once

#include <Eigen/Core>
#include <string>

namespace ompl_deform::gp {

/** \brief How a trajectory input becomes kernel features.
    - Endpoints (thesis 5.3.2): (u_s, u_e, l), u the unit vector of an end point (2 values in
      2D, 3 in 3D) and l the length in m.
    - Chord: (m, h, s) with m = (u_s + u_e) / 2 the chord's midpoint (the line's closest point
      to the centre, in units of the radius r), h = (u_e - u_s) / 2 the half-chord vector
      (direction times half the chord length / r) and s = l - r |h| the robot's signed distance
      in m past the midpoint. A linear map of the endpoint embedding in its first 2 x d values,
      so every kernel on it stays positive definite; ARD length-scales then separate where a
      line passes from where it points, which the endpoint axes mix (u_s and u_e both move
      when the line is shifted). */
enum class FeatureKind { Endpoints, Chord };

/** \brief Maps data-set inputs to kernel features: dim 2 rows [theta_s, theta_e, l] and dim 3
    rows [theta_s, phi_s, theta_e, phi_e, l] become 5 or 7 features of the given FeatureKind,
    with u = (cos phi cos theta, cos phi sin theta, sin phi). Both embeddings remove the 2 pi
    wrap-around of the angles (MacKay 1998, Eq. 5.7). */
class TrajectoryFeatures {
 public:
  /** \brief Number of raw inputs for data-set dimension \p dim (3 or 5). */
  static int inputDim(int dim) { return dim == 2 ? 3 : 5; }
  /** \brief Number of features for data-set dimension \p dim (5 or 7). */
  static int featureDim(int dim) { return dim == 2 ? 5 : 7; }
  /** \brief Embed the rows of \p raw (n x inputDim); \p radius (m, > 0) is the bounding
      circle's or sphere's, used by the chord embedding only. */
  static Eigen::MatrixXd embed(const Eigen::MatrixXd& raw, int dim,
                               FeatureKind kind = FeatureKind::Endpoints, double radius = 1.0);
  /** \brief Embed one raw input into \p out (featureDim values). */
  static void embedRow(const double* raw, int dim, double* out,
                       FeatureKind kind = FeatureKind::Endpoints, double radius = 1.0);
  /** \brief "endpoints" or "chord". */
  static std::string toString(FeatureKind kind);
  /** \brief Kind named \p name ("endpoints", "chord"); throws GpError naming option
      'features'. */
  static FeatureKind kindFromString(const std::string& name);
};

}  // namespace ompl_deform::gp
