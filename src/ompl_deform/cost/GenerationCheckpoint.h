#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <string>
#include <vector>

namespace ompl_deform::cost {

/** \brief The data-set rows of one simulated trajectory. */
struct TrajectoryRecord {
  /** \brief Candidate id of the trajectory (TrajectorySampler). */
  std::uint64_t id = 0;
  /** \brief rows x d inputs [theta_s, (phi_s,) theta_e, (phi_e,) l], sorted by l. */
  Eigen::MatrixXd inputs;
  /** \brief Cumulative deformation cost at each row's l (J). */
  Eigen::VectorXd costs;
};

/** \brief Append-only checkpoint of a data-set generation run ("<out>.partial"), so that an
    interrupted run resumes without losing or duplicating trajectories.

    File layout (text, one record per line):
    \code
    ompl_deform_partial 1
    <header: one line, the generation settings, must match on resume>
    traj <id> <x_1 ... x_d y> ... (rows times)
    \endcode
    Numbers are written with 17 significant digits, so values read back are bit-identical to
    the simulated ones. Every record is written with a single write and flushed (and
    fdatasync'ed), so a kill leaves at most a torn last line; open() drops such a line and
    truncates the file to the last complete record before appending. append() is thread
    safe. */
class GenerationCheckpoint {
 public:
  /** \brief Checkpoint at \p path for runs described by \p header (a single line) whose
      records have \p rows rows of \p inputDim inputs. Nothing is touched until open(). */
  GenerationCheckpoint(std::string path, std::string header, int inputDim, int rows);
  /** \brief Closes the file. */
  ~GenerationCheckpoint();
  GenerationCheckpoint(const GenerationCheckpoint&) = delete;
  GenerationCheckpoint& operator=(const GenerationCheckpoint&) = delete;

  /** \brief Read the records of an existing file (throws CostError naming the file
      if it is not a checkpoint, its header differs from this run's, or a complete line is
      malformed), drop a torn last line, and open the file for appending; a missing file is
      created with the header. Records are returned in file order; a repeated id keeps its
      first record. */
  std::vector<TrajectoryRecord> open();
  /** \brief Append \p record and flush it to disk. Thread safe. */
  void append(const TrajectoryRecord& record);
  /** \brief Close the file (idempotent). */
  void close();
  /** \brief Close and delete the file. */
  void remove();
  /** \brief The file path. */
  const std::string& path() const { return path_; }
  /** \brief Magic word of the first line. */
  static constexpr const char* kMagic = "ompl_deform_partial";
  /** \brief Format version of the first line. */
  static constexpr int kVersion = 1;

 private:
  std::string path_, header_;
  int inputDim_, rows_;
  std::FILE* file_ = nullptr;
  std::mutex mutex_;
};

}  // namespace ompl_deform::cost
