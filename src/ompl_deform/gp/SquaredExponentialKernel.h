#pragma once
#include <vector>

#include "ompl_deform/gp/Kernel.h"

namespace ompl_deform::gp {

/** \brief Squared exponential k = sigma_f^2 exp(-1/2 sum_g D_g(a, b) / l_g^2) with one
    length-scale per group of feature dimensions (Eq. 5.5-5.6, 5.9).

    D_g is the squared Euclidean distance of the group's coordinates. A group flagged as a
    sphere holds a unit vector; in geodesic mode its D_g is the squared great-circle angle
    (2 asin(chord / 2))^2 instead of the squared chord. The chordal form is positive definite
    on the sphere; the geodesic form is not guaranteed to be (Feragen et al., CVPR 2015) and
    is offered only to reproduce the thesis (Eq. 5.8-5.9). Hyperparameters:
    [log l_1 .. log l_G, log sigma_f].

    Note: Eq. 5.9 of the thesis writes exp(-1/2 sum d^2 / (2 l^2)); the extra 1/2 is absorbed
    in the length-scale (l_here = sqrt(2) l_thesis). */
class SquaredExponentialKernel : public Kernel {
 public:
  /** \brief \p groups maps each feature dimension to its group (0 .. G-1); \p sphere flags
      the groups that are unit vectors; \p geodesic selects the great-circle distance. */
  SquaredExponentialKernel(std::vector<int> groups, std::vector<bool> sphere, bool geodesic);
  std::string name() const override { return "se"; }
  std::vector<std::string> paramNames() const override;
  RowMatrix prepare(const Eigen::MatrixXd& x) const override;
  double evalPrepared(const double* a, const double* b, int q) const override;
  double selfPrepared(const double* a, int q) const override { return sf2_; }
  void gramPrepared(const RowMatrix& p, Eigen::MatrixXd& k) const override;
  void gramLowerPrepared(const RowMatrix& p, Eigen::MatrixXd& k) const override;
  void gramLowerInto(const RowMatrix& p, double* k, int ldk) const override;
  Eigen::VectorXd gradientTrace(const Eigen::MatrixXd& x, const Eigen::MatrixXd& w) const override;
  Eigen::MatrixXd neighborPoints(const Eigen::MatrixXd& x) const override;
  Eigen::VectorXd initialLogParams(const Eigen::MatrixXd& x,
                                   const Eigen::VectorXd& y) const override;
  KernelPtr clone() const override;
  nlohmann::json toJson() const override;
  /** \brief Whether the great-circle (not guaranteed positive definite) form is used. */
  bool geodesic() const { return geodesic_; }
  /** \brief Group index of each feature dimension. */
  const std::vector<int>& groups() const { return groups_; }

 protected:
  void paramsChanged() override;
  /** \brief Per-group squared distances of two raw feature rows into \p d (size G). */
  void groupDistances(const double* a, const double* b, double* d) const;

  /** \brief Group of each feature dimension. */
  std::vector<int> groups_;
  /** \brief Whether each group is a unit vector on a circle or sphere. */
  std::vector<bool> sphere_;
  /** \brief Great-circle instead of chordal distance on sphere groups. */
  bool geodesic_;
  /** \brief Number of groups G. */
  int numGroups_;
  /** \brief Cached 1 / l_{group(j)} per feature dimension. */
  Eigen::VectorXd invScale_;
  /** \brief Cached 1 / l_g^2 per group. */
  Eigen::VectorXd invL2_;
  /** \brief Cached sigma_f^2. */
  double sf2_ = 1;
};

/** \brief Shared pointer to a grouped squared-exponential kernel. */
using SquaredExponentialKernelPtr = std::shared_ptr<SquaredExponentialKernel>;

}  // namespace ompl_deform::gp
