#pragma once
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "ompl_deform/fem/SurfaceMesh.h"

namespace ompl_deform::estimation {

class DepthImage;

/** \brief Simulated depth camera (thesis 4.1.2): a pinhole camera that renders a triangle
    surface into a depth image by z-buffered rasterisation and returns it as a point cloud.

    Camera frame: x right, y down, z along the optical axis; pixel (u, v) sees the ray through
    ((u + 0.5 - cx) / fx, (v + 0.5 - cy) / fy, 1). Depth is the camera-frame z of the nearest
    surface along the pixel's ray; pixels whose depth lies outside [minRange, maxRange] are
    dropped. Triangles are clipped at a near plane, so surfaces reaching behind the camera show
    their visible part. Depth noise is Gaussian with depthSigma along z, seeded. */
class DepthCamera {
 public:
  /** \brief Intrinsics, range limits and noise. */
  struct Options {
    /** \brief Image size (pixels). */
    int width = 160, height = 120;
    /** \brief Focal lengths and principal point (pixels). */
    double fx = 150, fy = 150, cx = 80, cy = 60;
    /** \brief Valid depth range (m). */
    double minRange = 0.3, maxRange = 3.0;
    /** \brief Depth noise sigma (m); 0 for none. */
    double depthSigma = 0.0025;
    /** \brief Seed of the noise. */
    std::uint64_t seed = 1;
  };

  /** \brief Camera with \p options and pose \p cameraToWorld; throws EstimationError for
      invalid options. */
  DepthCamera(const Options& options, const Eigen::Isometry3d& cameraToWorld);
  /** \brief Depth image (row-major, height x width; 0 where nothing valid is seen). */
  std::vector<double> depthImage(const fem::SurfaceMesh& mesh) const;
  /** \brief depthImage() with noise (a noisy depth that is no longer positive becomes 0), with
      the intrinsics and pose. */
  DepthImage image(const fem::SurfaceMesh& mesh) const;
  /** \brief The valid pixels of image(), as points in the world frame. */
  std::vector<Eigen::Vector3d> pointCloud(const fem::SurfaceMesh& mesh) const;
  /** \brief The options. */
  const Options& options() const { return options_; }
  /** \brief Camera pose looking from \p eye at \p target with \p up roughly image-up. */
  static Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                                  const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());

 private:
  Options options_;
  Eigen::Isometry3d pose_;
};

}  // namespace ompl_deform::estimation
