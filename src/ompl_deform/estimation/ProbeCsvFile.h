#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "ompl_deform/estimation/Sample.h"

namespace ompl_deform::estimation {

/** \brief One row of a probing CSV file: contact point and force, and the observation of the
    deformed surface taken with them. */
struct ProbeRecord {
  /** \brief Contact point (m, rest-mesh frame). */
  Eigen::Vector3d contact = Eigen::Vector3d::Zero();
  /** \brief Force on the object at the contact point (N). */
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  /** \brief The observation: a point cloud (.ply, .pcd) or depth image (.png with its
      companion .yaml), relative to the CSV file's folder unless absolute; empty if the file
      has no cloud column. */
  std::string cloud;
  /** \brief "<path>:<line> (sample k)" for error messages. */
  std::string name;
};

/** \brief Probing contact points and forces as CSV (docs/estimation.md): a header naming the
    columns, then one sample per line; `#` starts a comment line.

        contact_x,contact_y,contact_z,force_x,force_y,force_z,cloud
        0,0,0.2,0,0,-3,scan01.ply

    The six numeric columns are required, in any order; `cloud` is optional. Errors read
    "<path>:<line>: ..." for a missing, unknown or repeated column, a row with the wrong number
    of fields, a value that is not a finite number, a force of zero magnitude, an empty cloud
    name, or a file with no rows. */
class ProbeCsvFile {
 public:
  /** \brief Read \p path; throws EstimationError naming the file and line. */
  static std::vector<ProbeRecord> read(const std::string& path);
  /** \brief Write \p records to \p path atomically (with the cloud column if any record names
      a cloud); throws EstimationError naming the path. */
  static void write(const std::string& path, const std::vector<ProbeRecord>& records);
  /** \brief Samples of the records of \p path: each observation is loaded from its cloud
      column, or, if the file has none, from \p clouds in row order. Throws EstimationError if
      the number of clouds does not match the rows, or naming the record whose cloud cannot
      be read. */
  static std::vector<Sample> samples(const std::string& path,
                                     const std::vector<std::string>& clouds = {});
  /** \brief Observed points of \p cloud: PointCloudFile for .ply / .pcd, DepthImageFile (in
      the pose of its companion) for .png. */
  static std::vector<Eigen::Vector3d> loadObservation(const std::string& cloud);
};

}  // namespace ompl_deform::estimation
