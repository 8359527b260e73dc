#pragma once
#include "ompl_deform/gp/SquaredExponentialKernel.h"

namespace ompl_deform::gp {

/** \brief Trajectory squared exponential (Eq. 5.9) over the features of TrajectoryFeatures:
    separate length-scales for start point, end point (unit vectors on the circle or sphere)
    and length. Hyperparameters [log l_s, log l_e, log l_l, log sigma_f].

    In the default chordal form, k = sigma_f^2 exp(-|z_a - z_b|^2 / 2) with
    z = (u_s / l_s, u_e / l_e, l / l_l), so Euclidean k-NN on z returns exactly the points the
    kernel ranks highest. The great-circle form (geodesic = true) follows the thesis literally
    and is not guaranteed positive definite. */
class TrajectorySeKernel : public SquaredExponentialKernel {
 public:
  /** \brief Kernel for data-set dimension \p dim (2: circle, 3: sphere). */
  explicit TrajectorySeKernel(int dim, bool geodesic = false);
  std::string name() const override { return "trajectory_se"; }
  std::vector<std::string> paramNames() const override;
  KernelPtr clone() const override { return std::make_shared<TrajectorySeKernel>(*this); }
  /** \brief Data-set dimension (2 or 3). */
  int dim() const { return dim_; }

 private:
  int dim_;
};

/** \brief Shared pointer to a trajectory SE kernel. */
using TrajectorySeKernelPtr = std::shared_ptr<TrajectorySeKernel>;

}  // namespace ompl_deform::gp
