#pragma once
#include <Eigen/Core>
#include <vector>

#include "ompl_deform/estimation/PointIndex.h"
#include "ompl_deform/estimation/TrimmedIcp.h"

namespace ompl_deform::estimation {

/** \brief The error Err(P_{E,nu}, P_t) of thesis Eq. 4.5: the observed points are first
    registered to the simulated surface with Trimmed ICP (80 % of the pairs by default), then
    the error is the mean over all observed points of the squared distance to the nearest
    simulated point (m^2). */
class SurfaceError {
 public:
  /** \brief Outcome of one evaluation. */
  struct Result {
    /** \brief Eq. 4.5 after registration (m^2). */
    double error = 0;
    /** \brief The registration (transform observed -> simulated, correspondences). */
    TrimmedIcp::Result icp;
  };
  /** \brief Error with the given ICP options. */
  explicit SurfaceError(const TrimmedIcp::Options& icp);
  /** \brief Error with ICP trimming 80 %. */
  SurfaceError() : SurfaceError(TrimmedIcp::Options()) {}
  /** \brief Err(simulated, observed), the registration starting from \p initial. */
  Result evaluate(const std::vector<Eigen::Vector3d>& observed, const PointIndex& simulated,
                  const Eigen::Isometry3d& initial = Eigen::Isometry3d::Identity()) const;
  /** \brief The ICP used for the registration. */
  const TrimmedIcp& icp() const { return icp_; }

 private:
  TrimmedIcp icp_;
};

}  // namespace ompl_deform::estimation
