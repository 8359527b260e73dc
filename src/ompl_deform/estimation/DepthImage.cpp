#include "ompl_deform/estimation/DepthImage.h"

#include <algorithm>
#include <cmath>

#include "ompl_deform/estimation/EstimationError.h"

namespace ompl_deform::estimation {

DepthImage::DepthImage(const DepthCamera::Options& intrinsics, const Eigen::Isometry3d& pose,
                       std::vector<double> depth, std::string source)
    : intrinsics_(intrinsics), pose_(pose), depth_(std::move(depth)), source_(std::move(source)) {
  try {
    DepthCamera check(intrinsics_, pose_);  // validates the intrinsics and the pose
  } catch (const EstimationError& e) {
    throw EstimationError(source_ + ": " + e.what());
  }
  if (depth_.size() != static_cast<size_t>(width()) * height())
    throw EstimationError(source_ + ": " + std::to_string(depth_.size()) + " depths for a " +
                          std::to_string(width()) + " x " + std::to_string(height()) + " image");
  const auto bad = std::find_if(depth_.begin(), depth_.end(),
                                [](double d) { return !(std::isfinite(d) && d >= 0); });
  if (bad != depth_.end()) {
    const auto k = static_cast<int>(bad - depth_.begin());
    throw EstimationError(source_ + ": pixel (" + std::to_string(k % width()) + ", " +
                          std::to_string(k / width()) + "): depth is negative or not finite");
  }
}

int DepthImage::validPixels() const {
  return static_cast<int>(
      std::count_if(depth_.begin(), depth_.end(), [](double d) { return d > 0; }));
}

Eigen::Vector3d DepthImage::cameraPoint(int u, int v) const {
  const DepthCamera::Options& o = intrinsics_;
  const double z = depth(u, v);
  return Eigen::Vector3d((u + 0.5 - o.cx) / o.fx * z, (v + 0.5 - o.cy) / o.fy * z, z);
}

std::vector<Eigen::Vector3d> DepthImage::points() const {
  std::vector<Eigen::Vector3d> out;
  out.reserve(static_cast<size_t>(validPixels()));
  for (int v = 0; v < height(); ++v)
    for (int u = 0; u < width(); ++u)
      if (depth(u, v) > 0) out.push_back(pose_ * cameraPoint(u, v));
  return out;
}

}  // namespace ompl_deform::estimation
