#include "ompl_deform/estimation/SurfaceError.h"

#include <numeric>

namespace ompl_deform::estimation {

SurfaceError::SurfaceError(const TrimmedIcp::Options& icp) : icp_(icp) {}

SurfaceError::Result SurfaceError::evaluate(const std::vector<Eigen::Vector3d>& observed,
                                            const PointIndex& simulated,
                                            const Eigen::Isometry3d& initial) const {
  Result r;
  r.icp = icp_.align(observed, simulated, initial);
  const auto& d = r.icp.squaredDistances;
  r.error = std::accumulate(d.begin(), d.end(), 0.0) / static_cast<double>(d.size());
  return r;
}

}  // namespace ompl_deform::estimation
