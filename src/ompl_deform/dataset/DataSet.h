#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ompl_deform::dataset {

/** \brief Self-description of a deformation-cost data set (thesis 5.5); see
    docs/dataset-format.md for the file layout. */
struct DataSetInfo {
  /** \brief Object name (built-in object or mesh file stem). */
  std::string object;
  /** \brief Young's modulus of the simulated object in Pa. */
  double youngsModulus = 0;
  /** \brief Poisson ratio of the simulated object. */
  double poissonRatio = 0;
  /** \brief Density in kg/m^3. */
  double density = 0;
  /** \brief Radius of the bounding circle (dim 2) or sphere (dim 3) in m, centred at the
      object's frame origin. */
  double radius = 0;
  /** \brief 2: inputs [theta_s, theta_e, l]; 3: inputs [theta_s, phi_s, theta_e, phi_e, l].
      theta is the azimuth in [0, 2 pi), phi the elevation in [-pi/2, pi/2], the unit vector
      is (cos phi cos theta, cos phi sin theta, sin phi); l in m along the chord from start. */
  int dim = 2;
  /** \brief Seed the data set was generated with. */
  std::uint64_t seed = 0;
  /** \brief Trajectories drawn in total, including those discarded by the geometric test. */
  std::uint64_t trajectoriesDrawn = 0;
  /** \brief Trajectories discarded (cost 0) without simulation. */
  std::uint64_t trajectoriesDiscarded = 0;
  /** \brief Simulation settings (robot shape and size, step length, time step, ...). */
  nlohmann::json simulation = nlohmann::json::object();
  /** \brief The fields above as the JSON object of the file header (snake_case keys). */
  nlohmann::json toJson() const;
};

/** \brief Rows of (trajectory input x, deformation cost y) with their description.

    Each row also carries the id of the simulated trajectory it came from, so that
    cross-validation can keep all rows of one trajectory in the same fold. */
class DataSet {
 public:
  /** \brief Current file format version written by write() (2: standard FNV-1a over the row
      bytes as written; version 1 files are still read). */
  static constexpr int kFormatVersion = 2;

  /** \brief Description of the data set. */
  DataSetInfo info;
  /** \brief n x d inputs, d = 3 (dim 2) or 5 (dim 3). */
  Eigen::MatrixXd inputs;
  /** \brief n deformation costs in J (sum of elastic energy over steps, Eq. 5.1). */
  Eigen::VectorXd costs;
  /** \brief n trajectory ids. */
  std::vector<std::int64_t> trajectoryIds;

  /** \brief Number of rows. */
  int size() const { return static_cast<int>(costs.size()); }
  /** \brief Input dimension implied by info.dim (3 or 5). */
  int inputDim() const { return info.dim == 2 ? 3 : 5; }
  /** \brief Check shapes and values; throws DataSetError naming \p source and the row. */
  void validate(const std::string& source = "data set") const;
  /** \brief Write atomically (util::AtomicFileWriter): never leaves half a file; throws
      DataSetError naming the path. */
  void write(const std::string& path) const;
  /** \brief Load and check magic, version, row count, end marker and values (radius > 0,
      theta in [0, 2 pi], phi in [-pi/2, pi/2], 0 <= l <= 2 radius, cost >= 0); the row count
      is checked against the file size before anything is allocated, lines are bounded
      (util::InputFile). Errors name the file and line. */
  static DataSet read(const std::string& path);
  /** \brief Why the inputDim() inputs \p x of a row of a dim-\p dim data set with radius
      \p radius lie outside the parametrisation (theta in [0, 2 pi], phi in [-pi/2, pi/2],
      0 <= l <= 2 radius), naming the column; "" if they do not. */
  static std::string inputRangeError(int dim, const double* x, double radius);
  /** \brief Standard FNV-1a 64-bit checksum of the canonical row text (the bytes write()
      writes), as hex; stored in the file and recorded by GP models that were trained on it. */
  std::string checksum() const;
  /** \brief The rows \p rows (indices into this set, in that order) with this set's info;
      throws DataSetError for an index outside [0, size()). */
  DataSet subset(const std::vector<int>& rows) const;
  /** \brief Append the rows of \p other (same info apart from counts); counts are summed. */
  void append(const DataSet& other);
};

/** \brief Shared pointer to a data set. */
using DataSetPtr = std::shared_ptr<DataSet>;

}  // namespace ompl_deform::dataset
