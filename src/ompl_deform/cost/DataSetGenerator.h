#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ompl_deform/cost/ContactSimulator.h"
#include "ompl_deform/cost/GenerationCheckpoint.h"
#include "ompl_deform/cost/TrajectoryParametrisation.h"
#include "ompl_deform/cost/TrajectorySampler.h"
#include "ompl_deform/dataset/DataSet.h"

namespace ompl_deform::cost {

/** \brief Settings of a deformation-cost data-set generation run (thesis 5.5). */
struct GeneratorSettings {
  /** \brief 2 (planar trajectories on the bounding circle in the z = 0 plane) or 3 (bounding
      sphere). */
  int dim = 2;
  /** \brief Number N of simulated (kept) trajectories in the whole data set. */
  std::uint64_t count = 100;
  /** \brief Seed of the TrajectorySampler. */
  std::uint64_t seed = 0;
  /** \brief Rows R per trajectory: lengths l = f * chord for f in
      TrajectorySampler::lengthFractions(id, R) (the last is the whole chord). */
  int rowsPerTrajectory = 5;
  /** \brief Radius of the bounding circle/sphere in m; <= 0 selects
      DataSetGenerator::defaultRadius. */
  double radius = 0;
  /** \brief Robot body; empty selects DataSetGenerator::defaultRobot. */
  std::optional<RobotShape> robot;
  /** \brief Contact simulation settings. */
  ContactSettings contact;
  /** \brief Worker threads; 0 uses std::thread::hardware_concurrency(). */
  int threads = 1;
  /** \brief This run simulates the kept trajectories k (0-based position in the kept list)
      with k % shardCount == shardIndex. */
  int shardIndex = 0;
  /** \brief Number of shards; 1 generates the whole data set. */
  int shardCount = 1;
  /** \brief Throws CostError naming the field if a value is invalid. */
  void validate() const;
};

/** \brief Progress of a generation run, reported after every simulated trajectory. */
struct GenerationProgress {
  /** \brief Trajectories of this run (shard) that are done, including resumed ones. */
  std::size_t done = 0;
  /** \brief Trajectories of this run (shard) in total. */
  std::size_t total = 0;
  /** \brief Trajectories read back from the checkpoint at the start. */
  std::size_t resumed = 0;
};

/** \brief Generates deformation-cost data sets (thesis 5.5, Table 5.1): candidate trajectories
    between points of the bounding circle/sphere, a conservative geometric test that discards
    the ones that cannot touch the object (cost exactly 0), contact simulation of the rest.

    Determinism: candidate id = 0, 1, 2, ... comes from TrajectorySampler, which is a pure
    function of (seed, id); ContactSimulator::mayTouch keeps or discards it; the first N kept
    ids form the data set. This id list is cheap and every thread, shard and MPI rank computes
    it identically, so the file is byte-identical for any number of threads, shards or ranks:
    rows are ordered by trajectory id and, within a trajectory, by l. trajectories_drawn is
    the number of candidates examined (last kept id + 1), trajectories_discarded those that
    failed the test.

    Sharding: a run with shardCount n > 1 simulates the kept positions k with k % n == i; its
    data set carries simulation.shard = "i/n" and the counts of the whole data set; merge()
    checks and joins the n shards into the data set a serial run writes.

    Resuming: run() appends every finished trajectory to a GenerationCheckpoint and skips the
    ones already in it; generate() writes the final file atomically (DataSet::write) and
    removes the checkpoint. */
class DataSetGenerator {
 public:
  /** \brief Called after every simulated trajectory (serialised, from a worker thread);
      return false to stop the run early (the checkpoint keeps what is done). */
  using ProgressCallback = std::function<bool(const GenerationProgress&)>;

  /** \brief Result of run(). */
  struct Result {
    /** \brief The data set (shard); holds only the done trajectories if !complete. */
    dataset::DataSet data;
    /** \brief True if every trajectory of the run is in data. */
    bool complete = false;
    /** \brief Trajectories simulated by this call. */
    std::size_t simulated = 0;
    /** \brief Trajectories read back from the checkpoint. */
    std::size_t resumed = 0;
  };

  /** \brief Generator for \p object; computes the kept id list (cheap). Throws
      CostError for invalid settings or if hardly any candidate can touch the object. */
  DataSetGenerator(DeformableObjectConstPtr object, const GeneratorSettings& settings);

  /** \brief dim 2: vertical cylinder of radius 0.15 m covering the object's z range (plus the
      radius above and below, so nodes always leave through the mantle); dim 3: sphere of
      radius 0.05 m. */
  static RobotShape defaultRobot(const DeformableObject& object, int dim);
  /** \brief Bounding circle (dim 2) or sphere (dim 3) radius of the object plus the robot's
      planar (dim 2) or bounding (dim 3) radius plus 2 cm: trajectories start and end out of
      contact. */
  static double defaultRadius(const DeformableObject& object, const RobotShape& robot, int dim);
  /** \brief "<out>.partial", the checkpoint generate() uses. */
  static std::string checkpointPath(const std::string& out) { return out + ".partial"; }

  /** \brief The settings, with radius and robot resolved. */
  const GeneratorSettings& settings() const { return settings_; }
  /** \brief Ids of the N kept trajectories of the whole data set, ascending. */
  const std::vector<std::uint64_t>& keptIds() const { return keptIds_; }
  /** \brief Ids this run (shard) simulates, ascending. */
  std::vector<std::uint64_t> shardIds() const;
  /** \brief Candidates examined to find the N kept ones. */
  std::uint64_t trajectoriesDrawn() const { return drawn_; }
  /** \brief Candidates discarded by ContactSimulator::mayTouch. */
  std::uint64_t trajectoriesDiscarded() const { return drawn_ - keptIds_.size(); }
  /** \brief Self-description of the output (shard marker included when shardCount > 1). */
  dataset::DataSetInfo info() const;
  /** \brief One line describing the run; the checkpoint header. */
  std::string fingerprint() const;
  /** \brief Simulate candidate \p id and record its rows. Thread safe. */
  TrajectoryRecord simulateTrajectory(std::uint64_t id) const;

  /** \brief Simulate this run's trajectories on settings().threads threads. With a non-empty
      \p checkpoint path, trajectories found there are skipped and new ones appended; the
      checkpoint is left in place. \p progress may stop the run early. */
  Result run(const std::string& checkpoint = "", const ProgressCallback& progress = {}) const;
  /** \brief run() with checkpointPath(\p out); when complete, save the data set atomically to
      \p out, remove the checkpoint and return true; otherwise leave the checkpoint for a
      resume and return false. */
  bool generate(const std::string& out, const ProgressCallback& progress = {}) const;

  /** \brief Join shard data sets (each named by its file for errors) into the whole data set.
      Throws CostError naming the file and field if a file is not a shard, shards
      come from different settings, a shard index is missing or repeated, or a shard lacks or
      has extra trajectories or rows. */
  static dataset::DataSet merge(
      const std::vector<std::pair<std::string, dataset::DataSet>>& shards);
  /** \brief Data set with \p info and the rows of \p records, ordered by id. */
  static dataset::DataSet assemble(const dataset::DataSetInfo& info,
                                   std::vector<TrajectoryRecord> records);

  /** \brief The contact simulator (shared by the worker threads). */
  const ContactSimulator& simulator() const { return *simulator_; }
  /** \brief The candidate sampler. */
  const TrajectorySampler& sampler() const { return *sampler_; }

 private:
  DeformableObjectConstPtr object_;
  GeneratorSettings settings_;
  std::shared_ptr<const ContactSimulator> simulator_;
  std::unique_ptr<TrajectorySampler> sampler_;
  std::vector<std::uint64_t> keptIds_;
  std::uint64_t drawn_ = 0;
};

}  // namespace ompl_deform::cost
