#pragma once
#include <string>

#include "ompl_deform/estimation/DepthImage.h"

namespace ompl_deform::estimation {

/** \brief Real depth images (docs/estimation.md): a 16-bit grayscale PNG of raw depth units
    with a companion YAML file of intrinsics and pose, by default the PNG's path with the
    extension replaced by .yaml (scan.png -> scan.yaml):

        format: ompl_deform-depth-camera
        fx: 525.0                          # focal lengths and principal point (pixels)
        fy: 525.0
        cx: 319.5
        cy: 239.5
        depth_scale: 0.001                 # metres per PNG unit (optional, default 0.001)
        min_range: 0.3                     # valid depth range (m; optional, default 0.3, 3)
        max_range: 3.0
        pose: [0, 0, 1, 1, 0, 0, 0]        # camera to world: tx ty tz qw qx qy qz (optional)

    A PNG value of 0 means "no depth"; values whose depth lies outside [min_range, max_range]
    are dropped as well. Errors name the PNG (libpng's message, bit depth or colour type, an
    image with no valid pixel) or "<yaml>:<line>: '<key>' ..." for the companion. */
class DepthImageFile {
 public:
  /** \brief The default companion of \p pngPath: its extension replaced by .yaml. */
  static std::string companionPath(const std::string& pngPath);
  /** \brief Read \p pngPath with the intrinsics of \p intrinsicsPath (empty: the companion);
      throws EstimationError naming the file. */
  static DepthImage read(const std::string& pngPath, const std::string& intrinsicsPath = "");
  /** \brief Write \p image as a 16-bit PNG (depth / depthScale rounded) and its companion
      YAML (\p intrinsicsPath, empty: the default companion), each atomically; throws
      EstimationError naming the file if a depth does not fit in 16 bits. */
  static void write(const std::string& pngPath, const DepthImage& image, double depthScale = 0.001,
                    const std::string& intrinsicsPath = "");
};

}  // namespace ompl_deform::estimation
