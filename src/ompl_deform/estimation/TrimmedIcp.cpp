#include "ompl_deform/estimation/TrimmedIcp.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "ompl_deform/estimation/EstimationError.h"

namespace ompl_deform::estimation {

TrimmedIcp::TrimmedIcp(const Options& options) : options_(options) {
  if (!(options.trimRatio > 0 && options.trimRatio <= 1))
    throw EstimationError("Trimmed ICP: trimRatio must lie in (0, 1]");
  if (options.maxIterations < 1) throw EstimationError("Trimmed ICP: maxIterations must be >= 1");
  if (!(options.tolerance >= 0)) throw EstimationError("Trimmed ICP: tolerance must be >= 0");
}

Eigen::Isometry3d TrimmedIcp::rigidAlign(const std::vector<Eigen::Vector3d>& src,
                                         const std::vector<Eigen::Vector3d>& dst) {
  if (src.size() != dst.size() || src.size() < 3)
    throw EstimationError("rigid alignment needs at least three point pairs");
  const Eigen::Index n = static_cast<Eigen::Index>(src.size());
  Eigen::Matrix3Xd a(3, n), b(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    a.col(i) = src[i];
    b.col(i) = dst[i];
  }
  Eigen::Isometry3d T;
  T.matrix() = Eigen::umeyama(a, b, false);
  return T;
}

TrimmedIcp::Result TrimmedIcp::align(const std::vector<Eigen::Vector3d>& source,
                                     const PointIndex& target,
                                     const Eigen::Isometry3d& initial) const {
  if (source.empty()) throw EstimationError("Trimmed ICP: the source point cloud is empty");
  if (target.size() == 0) throw EstimationError("Trimmed ICP: the target point cloud is empty");
  for (size_t i = 0; i < source.size(); ++i)
    if (!source[i].allFinite())
      throw EstimationError("Trimmed ICP: source point " + std::to_string(i) + " is not finite");
  const size_t n = source.size();
  const size_t keep = std::max<size_t>(std::min<size_t>(n, 3),
                                       static_cast<size_t>(std::ceil(options_.trimRatio * n)));
  Result r;
  r.transform = initial;
  r.correspondences.resize(n);
  r.squaredDistances.resize(n);
  std::vector<size_t> order(n);
  std::vector<Eigen::Vector3d> src, dst;
  double previous = INFINITY;
  auto match = [&] {
    for (size_t i = 0; i < n; ++i)
      r.correspondences[i] = target.nearest(r.transform * source[i], r.squaredDistances[i]);
    std::iota(order.begin(), order.end(), 0);
    std::nth_element(
        order.begin(), order.begin() + (keep - 1), order.end(),
        [&](size_t a, size_t b) { return r.squaredDistances[a] < r.squaredDistances[b]; });
    double sum = 0;
    for (size_t k = 0; k < keep; ++k) sum += r.squaredDistances[order[k]];
    return sum / keep;
  };
  double mse = match();
  for (r.iterations = 0; r.iterations < options_.maxIterations;) {
    ++r.iterations;
    if (keep < 3) break;
    src.clear();
    dst.clear();
    for (size_t k = 0; k < keep; ++k) {
      src.push_back(source[order[k]]);
      dst.push_back(target.points()[r.correspondences[order[k]]]);
    }
    const Eigen::Isometry3d candidate = rigidAlign(src, dst);
    const Eigen::Isometry3d old = r.transform;
    r.transform = candidate;
    const double next = match();
    if (next > mse) {  // no improvement (ties or degenerate pairs): keep the previous state
      r.transform = old;
      mse = match();
      break;
    }
    previous = mse;
    mse = next;
    if (previous - mse <= options_.tolerance * std::max(previous, 1e-300)) break;
  }
  r.trimmedMse = mse;
  return r;
}

}  // namespace ompl_deform::estimation
