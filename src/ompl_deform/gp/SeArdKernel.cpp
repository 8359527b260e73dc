#include "ompl_deform/gp/SeArdKernel.h"

#include <numeric>

namespace ompl_deform::gp {
namespace {
std::vector<int> identityGroups(int d) {
  std::vector<int> g(d);
  std::iota(g.begin(), g.end(), 0);
  return g;
}
}  // namespace

SeArdKernel::SeArdKernel(int featureDim)
    : SquaredExponentialKernel(identityGroups(featureDim), std::vector<bool>(featureDim, false),
                               false) {}

}  // namespace ompl_deform::gp
