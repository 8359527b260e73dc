#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ompl_deform/cost/DataSetGenerator.h"
#include "ompl_deform/dataset/DataSet.h"

namespace ompl_deform::cost {

/** \brief The rows of one shard in the flat form collectives send: ids, inputs (row-major,
    \p dim columns) and costs. */
struct ShardRows {
  /** \brief Input columns per row. */
  int dim = 0;
  /** \brief Trajectory id per row. */
  std::vector<std::int64_t> ids;
  /** \brief Inputs, row after row. */
  std::vector<double> inputs;
  /** \brief Cost per row. */
  std::vector<double> costs;
  /** \brief Number of rows. */
  int size() const { return static_cast<int>(costs.size()); }
};

/** \brief The collectives of a sharded run over processes (MPI in `ompl-deform generate`;
    cost needs no MPI headers). Every rank calls every function, in the same order. */
class ShardCommunicator {
 public:
  virtual ~ShardCommunicator() = default;
  /** \brief This process's rank in [0, size()). */
  virtual int rank() const = 0;
  /** \brief Number of ranks. */
  virtual int size() const = 0;
  /** \brief Minimum of \p value over the ranks, on every rank. */
  virtual int allMin(int value) = 0;
  /** \brief On rank 0 every rank's rows in rank order; on the others an empty vector. */
  virtual std::vector<ShardRows> gatherRows(const ShardRows& mine) = 0;
  /** \brief Rank 0's \p value on every rank. */
  virtual int broadcast(int value) = 0;
};

/** \brief Data-set generation split over the ranks of a ShardCommunicator: rank r simulates
    shard r/size (DataSetGenerator with shardIndex r, shardCount size, resumable from its own
    checkpoint), the ranks agree on success, rank 0 gathers the rows, merges them
    (DataSetGenerator::merge) and writes the data set atomically. The file is bitwise the one
    of an unsharded run. */
class ShardedGeneration {
 public:
  /** \brief How one rank ended (ordered: the run's state is the minimum over ranks). */
  enum class Status { Failed = -1, Interrupted = 0, Complete = 1 };

  /** \brief Builds this rank's generator for shard \p rank of \p size; it may throw (option,
      path or object errors), which fails the run on every rank. */
  using GeneratorFactory = std::function<std::unique_ptr<DataSetGenerator>(int rank, int size)>;
  /** \brief Called on each rank once its generator exists, with the trajectories to simulate. */
  using StartCallback = std::function<void(const DataSetGenerator&, std::size_t total)>;

  /** \brief What a run did on this rank. */
  struct Outcome {
    /** \brief This rank's state. */
    Status local = Status::Complete;
    /** \brief Minimum over all ranks: Complete only if every rank completed. */
    Status run = Status::Complete;
    /** \brief This rank's error (local == Failed). */
    std::string error;
    /** \brief This rank's checkpoint. */
    std::string checkpoint;
    /** \brief Trajectories this rank finished and had to simulate. */
    std::size_t done = 0, total = 0;
    /** \brief True if rank 0 wrote the data set (known on every rank). */
    bool written = false;
    /** \brief Rank 0's error writing the data set. */
    std::string writeError;
    /** \brief The merged data set (rank 0, when written). */
    dataset::DataSet merged;
    /** \brief Kept trajectories of the whole data set. */
    std::size_t trajectories = 0;
  };

  /** \brief Checkpoint of rank \p rank of \p size: OUT.rank<r>of<size>.partial. */
  static std::string checkpointPath(const std::string& out, int rank, int size);
  /** \brief \p shard's rows in flat form. */
  static ShardRows pack(const dataset::DataSet& shard);
  /** \brief Shard \p rank of \p size rebuilt from \p rows with header \p info. */
  static dataset::DataSet unpack(const dataset::DataSetInfo& info, const ShardRows& rows, int rank,
                                 int size);
  /** \brief Every rank's rows (\p rows[r] from rank r) merged into one data set with header
      \p info (the shard header of any rank). Throws like DataSetGenerator::merge. */
  static dataset::DataSet mergeRows(const dataset::DataSetInfo& info,
                                    const std::vector<ShardRows>& rows);

  /** \brief Run this rank's shard, agree, gather, merge and (rank 0) write \p out; the
      checkpoint of a written run is removed on every rank. Errors of one rank are returned in
      the Outcome (the collectives still run on every rank), not thrown. */
  static Outcome run(ShardCommunicator& comm, const std::string& out,
                     const GeneratorFactory& makeGenerator, const StartCallback& started = {},
                     const DataSetGenerator::ProgressCallback& progress = {});
};

}  // namespace ompl_deform::cost
