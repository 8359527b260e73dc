#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

namespace ompl_deform::estimation {

/** \brief Readers of real point clouds: PLY (ascii, binary_little_endian,
    binary_big_endian) and PCD (ascii, binary; not binary_compressed).

    Only x, y and z are kept (any scalar type; other properties are skipped). For PLY the
    vertex element must come first and hold no list property; for PCD every field must have
    COUNT 1. A cloud with no points or a non-finite coordinate is an error (PCD marks invalid
    points with NaN: remove them first). Errors read "<path>:<line>: ..." in headers and
    ASCII bodies and "<path>: point k: ..." in binary bodies. */
class PointCloudFile {
 public:
  /** \brief Read \p path by its extension (.ply or .pcd, case-insensitive). */
  static std::vector<Eigen::Vector3d> read(const std::string& path);
  /** \brief Read a PLY file. */
  static std::vector<Eigen::Vector3d> readPly(const std::string& path);
  /** \brief Read a PCD file. */
  static std::vector<Eigen::Vector3d> readPcd(const std::string& path);
  /** \brief Write \p points as an ASCII PLY file (double x, y, z; round trip exact)
      atomically; throws EstimationError naming the path. */
  static void writePly(const std::string& path, const std::vector<Eigen::Vector3d>& points);
};

}  // namespace ompl_deform::estimation
