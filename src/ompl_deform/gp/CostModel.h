#pragma once
#include <Eigen/Core>
#include <memory>
#include <string>

#include "ompl_deform/dataset/DataSet.h"
#include "ompl_deform/gp/ExactGp.h"
#include "ompl_deform/gp/HyperparameterTrainer.h"
#include "ompl_deform/gp/Kernel.h"
#include "ompl_deform/gp/NeighborIndex.h"
#include "ompl_deform/gp/Prediction.h"
#include "ompl_deform/gp/Strategy.h"
#include "ompl_deform/gp/TargetTransform.h"
#include "ompl_deform/gp/TrajectoryFeatures.h"

namespace ompl_deform::gp {

/** \brief How a cost model is built. */
struct CostModelOptions {
  /** \brief "se" (trajectory SE, chordal), "se_geodesic" (great circle, not guaranteed PD),
      "se_ard" or "nn". */
  std::string kernel = "nn";
  /** \brief Prediction strategy. */
  Strategy strategy = Strategy::Decomposition;
  /** \brief M, the neighbors of a local GP (GPD, GPO) or of IDW. */
  int neighbors = 50;
  /** \brief Hyperparameters are trained on a random subset of at most this many rows. */
  int maxTrainSamples = 1000;
  /** \brief GPF conditions on a random subset of at most this many rows. */
  int maxFullSamples = 3000;
  /** \brief Leave zero-cost rows out (thesis 5.5.1). */
  bool excludeZeroCosts = true;
  /** \brief L-BFGS-B iterations of each GPO local re-optimisation. */
  int localIterations = 20;
  /** \brief Hyperparameter training options (restarts, seed, progress). */
  TrainOptions train;
  /** \brief If set, use this kernel's hyperparameters and presetLogNoise instead of
      training (experiments that vary M or the strategy with fixed hyperparameters). */
  KernelPtr presetKernel;
  /** \brief log sigma_n used with presetKernel. */
  double presetLogNoise = 0;
  /** \brief Output warp of the GP strategies: "none" (GPs on the costs), "log" (GPs on
      z = log(1 + y / c), see TargetTransform) or "auto" (default): "log" for the GP
      strategies, "none" for IDW, which always interpolates the costs. The log target is the
      default because it was the more accurate in 10-fold cross-validation by trajectory on
      every simulated data set tried (figures: docs/performance.md); "none" models the raw,
      heavy-tailed costs. */
  std::string target = "auto";
  /** \brief c of the log target; <= 0: the median of the non-zero training costs. */
  double targetScale = 0;
  /** \brief Back-transform of the log target: "median" c (e^m - 1) (default, robust) or
      "mean", the lognormal mean c (e^(m + s^2 / 2) - 1). */
  std::string backTransform = "median";
  /** \brief Kernel features (FeatureKind): "endpoints", "chord" or "auto" (default): "chord"
      for the GP strategies on 3D data, "endpoints" otherwise (2D data, IDW, and se_geodesic,
      whose great-circle distance needs end points on the sphere). Chord features separate
      where a line passes from where it points (see FeatureKind), which in 3D is what the
      cost of a straight crossing depends on; on 2D data the end-point features do as well.
      The default follows 10-fold cross-validation by trajectory with `ompl-deform evaluate`
      (figures: docs/performance.md); `ompl-deform evaluate --features endpoints` or
      `--features chord` scores either kind on another data set before training with it
      (`ompl-deform train --features`). */
  std::string features = "auto";
};

class CostModel;
/** \brief Shared pointer to a cost model. */
using CostModelPtr = std::shared_ptr<CostModel>;

/** \brief Deformation cost function of one object learnt from a data set (thesis 5.3-5.5):
    predicts the cost of a trajectory input [theta_s, (phi_s,) theta_e, (phi_e,) l] with a
    predictive variance, by one of the strategies GPF, GPD, GPO or IDW.

    With a log target (CostModelOptions::target) training and the local GPs work on
    z = log(1 + y / c) and predictions are mapped back to cost units (TargetTransform).
    Means are clamped to be >= 0. predict() and predictBatch() are const and thread safe.
    Models are saved to a versioned, self-describing file: line 1 `ompl_deform_gp_model 4`,
    line 2 a one-line JSON header (object, dataset_checksum, dim, radius, strategy, kernel with
    its log-hyperparameters, log_noise, neighbors, target, features, rows, payload_doubles,
    payload_checksum, ...), line 3 `header_checksum` (FNV-1a of lines 1-2), then
    payload_doubles little-endian doubles (raw inputs row by row, costs, and for GPF the
    column-major Cholesky factor and alpha of z), then a line `end`. Version 1-3 files (no
    line 3, legacy payload hash) are read too: version 1 (no target) with target "none",
    versions 1 and 2 (no features) with features "endpoints". */
class CostModel {
 public:
  /** \brief Largest M (neighbors) accepted by fit() and in a model file. */
  static constexpr int kMaxNeighbors = 1000;
  /** \brief Largest GPO iteration count accepted in a model file. */
  static constexpr int kMaxLocalIterations = 10000;
  /** \brief Train on \p data (zero-cost rows left out unless told otherwise). */
  static CostModelPtr fit(const dataset::DataSet& data, const CostModelOptions& options);
  /** \brief Features \p options give for data of dimension \p dim ("auto" resolved); throws
      GpError for an unknown name or chord with idw or se_geodesic. */
  static FeatureKind resolveFeatures(const CostModelOptions& options, int dim);
  /** \brief Predict one raw input (inputDim() values). */
  Prediction predict(const double* input) const;
  /** \brief Predict one raw input. */
  Prediction predict(const Eigen::VectorXd& input) const;
  /** \brief Predict the rows of \p inputs with \p threads threads (0: all cores). */
  void predictBatch(const Eigen::MatrixXd& inputs, Eigen::VectorXd& mean, Eigen::VectorXd& variance,
                    int threads = 0) const;

  /** \brief Save atomically to \p path. */
  void write(const std::string& path) const;
  /** \brief Load from \p path; rejects other formats, versions, truncated or corrupt files
      (header and payload checksums), out-of-range header fields (naming the field), payload
      counts larger than the file and, if \p expectedObject is not empty, models of another
      object. Errors name the file. */
  static CostModelPtr read(const std::string& path, const std::string& expectedObject = "");

  /** \brief Strategy. */
  Strategy strategy() const { return strategy_; }
  /** \brief Kernel with its trained hyperparameters (unused by IDW). */
  const Kernel& kernel() const { return *kernel_; }
  /** \brief Kernel option name ("se", "se_geodesic", "se_ard", "nn"). */
  const std::string& kernelOption() const { return kernelOption_; }
  /** \brief log sigma_n. */
  double logNoise() const { return logNoise_; }
  /** \brief M. */
  int neighbors() const { return neighbors_; }
  /** \brief Object the source data set describes. */
  const std::string& object() const { return object_; }
  /** \brief Checksum of the source data set. */
  const std::string& dataChecksum() const { return checksum_; }
  /** \brief Data-set dimension (2 or 3). */
  int dim() const { return dim_; }
  /** \brief Raw input dimension (3 or 5). */
  int inputDim() const { return dim_ == 2 ? 3 : 5; }
  /** \brief Radius in m of the bounding circle (dim 2) or sphere (dim 3) of the data set. */
  double radius() const { return radius_; }
  /** \brief Training rows held by the model. */
  int size() const { return static_cast<int>(costs_.size()); }
  /** \brief Kernel features of the model. */
  FeatureKind features() const { return featureKind_; }
  /** \brief Output warp (identity for target "none"). */
  const TargetTransform& target() const { return target_; }
  /** \brief Mean and variance of the training costs (the trivial model of Eq. 5.20), in cost
      units whatever the target. */
  double trainingMean() const { return mean_; }
  /** \brief Variance of the training costs. */
  double trainingVariance() const { return var_; }
  /** \brief What hyperparameter training did. */
  const TrainResult& trainResult() const { return train_; }

 private:
  CostModel() = default;
  void setTargets();  // y_ and priorMean_ from costs_ and target_
  void build();       // derived state from features_ and kernel_: prepared rows, tree
  // Chord features need end points on the sphere: not for IDW's d_T nor se_geodesic.
  static bool needsEndpoints(Strategy strategy, const std::string& kernel) {
    return strategy == Strategy::InverseDistance || kernel == "se_geodesic";
  }
  Prediction predictLocal(const double* feature, bool optimise) const;
  Prediction predictIdw(const double* feature) const;

  Strategy strategy_ = Strategy::Decomposition;
  std::string kernelOption_ = "nn", object_, checksum_;
  KernelPtr kernel_;
  double logNoise_ = 0, mean_ = 0, var_ = 1, radius_ = 1;
  int dim_ = 2, neighbors_ = 50, localIterations_ = 20;
  TargetTransform target_;
  FeatureKind featureKind_ = FeatureKind::Endpoints;
  double priorMean_ = 0;    // constant prior mean of the GPs: mean of y_
  Eigen::MatrixXd inputs_;  // raw training inputs
  Eigen::VectorXd costs_;   // training costs (cost units)
  Eigen::VectorXd y_;       // GP targets: target_.forward(costs_)
  Eigen::MatrixXd features_;
  RowMatrix prepared_;
  std::unique_ptr<NeighborIndex> index_;
  std::unique_ptr<ExactGp> full_;
  TrainResult train_;
};

/** \brief Kernel for option \p name ("se", "se_geodesic", "se_ard", "nn") and data-set
    dimension \p dim; throws GpError for an unknown name. */
KernelPtr makeKernel(const std::string& name, int dim);

}  // namespace ompl_deform::gp
