#pragma once
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "ompl_deform/estimation/DepthCamera.h"

namespace ompl_deform::estimation {

/** \brief A depth image with its pinhole intrinsics and camera pose (thesis 4.1.2), rendered by
    DepthCamera or read by DepthImageFile.

    Depth is the camera-frame z in metres, row-major (height x width), 0 where the pixel saw
    nothing valid. Pixel (u, v) back-projects to z ((u + 0.5 - cx) / fx, (v + 0.5 - cy) / fy,
    1) in the camera frame (x right, y down, z forward), the convention of DepthCamera. */
class DepthImage {
 public:
  /** \brief Image of \p intrinsics.width x \p intrinsics.height depths \p depth seen from
      \p cameraToWorld; \p source names it in errors. Throws EstimationError if the sizes do
      not match, the intrinsics or pose are invalid or a depth is negative or not finite. */
  DepthImage(const DepthCamera::Options& intrinsics, const Eigen::Isometry3d& cameraToWorld,
             std::vector<double> depth, std::string source = "depth image");

  /** \brief Width (pixels). */
  int width() const { return intrinsics_.width; }
  /** \brief Height (pixels). */
  int height() const { return intrinsics_.height; }
  /** \brief Depth of pixel (\p u, \p v) (m; 0 if invalid). */
  double depth(int u, int v) const { return depth_[static_cast<size_t>(v) * width() + u]; }
  /** \brief All depths, row-major. */
  const std::vector<double>& depths() const { return depth_; }
  /** \brief Intrinsics and range limits (width and height are the image size). */
  const DepthCamera::Options& intrinsics() const { return intrinsics_; }
  /** \brief Camera pose (camera to world). */
  const Eigen::Isometry3d& pose() const { return pose_; }
  /** \brief Name in error messages (file path or "depth image"). */
  const std::string& source() const { return source_; }
  /** \brief Number of valid (non-zero) pixels. */
  int validPixels() const;
  /** \brief Camera-frame point of pixel (\p u, \p v) at its depth. */
  Eigen::Vector3d cameraPoint(int u, int v) const;
  /** \brief The valid pixels as world-frame points, row-major. */
  std::vector<Eigen::Vector3d> points() const;

 private:
  DepthCamera::Options intrinsics_;
  Eigen::Isometry3d pose_;
  std::vector<double> depth_;
  std::string source_;
};

}  // namespace ompl_deform::estimation
