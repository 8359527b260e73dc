#include "ompl_deform/gp/TrajectorySeKernel.h"

#include "ompl_deform/gp/GpError.h"

namespace ompl_deform::gp {
namespace {
std::vector<int> trajectoryGroups(int dim) {
  if (dim == 2) return {0, 0, 1, 1, 2};
  if (dim == 3) return {0, 0, 0, 1, 1, 1, 2};
  throw GpError("TrajectorySeKernel: dim must be 2 or 3, is " + std::to_string(dim));
}
}  // namespace

TrajectorySeKernel::TrajectorySeKernel(int dim, bool geodesic)
    : SquaredExponentialKernel(trajectoryGroups(dim), {true, true, false}, geodesic), dim_(dim) {}

std::vector<std::string> TrajectorySeKernel::paramNames() const {
  return {"log_l_start", "log_l_end", "log_l_length", "log_sigma_f"};
}

}  // namespace ompl_deform::gp
