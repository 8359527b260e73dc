#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "ompl_deform/dataset/DataSet.h"
#include "ompl_deform/gp/CostModel.h"
#include "ompl_deform/gp/Kernel.h"
#include "ompl_deform/gp/Metrics.h"

namespace ompl_deform::gp {

/** \brief Settings of a cross-validation of GP strategies (thesis 5.5). Training defaults
    (rows, restarts, noise floor, seed) are those of CostModelOptions, shared with `train`. */
struct CrossValidationOptions {
  /** \brief Kernels compared by the GP strategies. */
  std::vector<std::string> kernels{"se", "nn"};
  /** \brief Strategies compared: gpd, gpo, gpf, idw. */
  std::vector<std::string> strategies{"gpd", "gpo", "gpf", "idw"};
  /** \brief Number of folds (>= 2, at most the number of fold units). */
  int folds = 10;
  /** \brief M of the GP strategies. */
  int neighbors = 25;
  /** \brief M of IDW. */
  int idwNeighbors = 10;
  /** \brief Rows for hyperparameter training. */
  int maxTrain = CostModelOptions().maxTrainSamples;
  /** \brief Rows a full GP conditions on. */
  int maxFull = CostModelOptions().maxFullSamples;
  /** \brief Test rows per fold (a random subset of the fold). */
  int maxTest = 300;
  /** \brief Test rows per fold of GPO (a random subset of the test rows). */
  int gpoMaxTest = 50;
  /** \brief Optimiser restarts. */
  int restarts = TrainOptions().restarts;
  /** \brief Prediction threads. */
  int threads = 1;
  /** \brief Noise floor relative to the RMS of the training targets. */
  double minNoise = TrainOptions().minNoiseRatio;
  /** \brief Output warp of the GP strategies (none or log). */
  std::string target = "log";
  /** \brief Back-transform of a log target (median or mean). */
  std::string backTransform = "median";
  /** \brief Kernel features of the GP strategies. */
  std::string features = "auto";
  /** \brief Folds by row (true) or by trajectory (false, the thesis's protocol). */
  bool byRow = false;
  /** \brief Seed of folds, subsets and restarts. */
  std::uint64_t seed = TrainOptions().seed;
};

/** \brief Scores and timings of one strategy on one test set. */
struct ValidationRun {
  /** \brief MAE, sMSE and MSLL on the test rows. */
  Scores scores;
  /** \brief Training time in s (shared hyperparameter training included). */
  double trainSeconds = 0;
  /** \brief Prediction time per test row in microseconds. */
  double predictMicroseconds = 0;
  /** \brief Predicted mean per test row. */
  Eigen::VectorXd mean;
  /** \brief Predicted variance per test row. */
  Eigen::VectorXd variance;
  /** \brief Test rows (indices into the data set). */
  std::vector<int> rows;
};

/** \brief Squared error of the rows with the highest costs (heavy tails put most of it on a
    few rows). */
struct ErrorBudgetTier {
  /** \brief Quantile q of the cost: the tier holds the rows with cost > cut. */
  double quantile = 0;
  /** \brief Cost at the quantile (sorted[q (n - 1)]). */
  double cut = 0;
  /** \brief Share of the total squared error from the tier's rows. */
  double errorShare = 0;
  /** \brief Mean signed relative error (mean - y) / y of the tier's rows. */
  double meanRelativeError = 0;
  /** \brief Rows in the tier. */
  int rows = 0;
};

/** \brief One strategy's runs over the folds with 95 % intervals over folds. */
struct StrategyValidation {
  /** \brief "GPD-NN", "IDW", ... */
  std::string label;
  /** \brief One run per fold. */
  std::vector<ValidationRun> runs;
  /** \brief Mean and 95 % interval of MAE, sMSE, MSLL and timings over the folds. */
  Interval mae, smse, msll, trainSeconds, predictMicroseconds;
  /** \brief Error budget of the test rows pooled over folds (top 1 %, top 10 %); empty if
      there is no test row. */
  std::vector<ErrorBudgetTier> errorBudget;
};

/** \brief Result of CrossValidation::run. */
struct CrossValidationResult {
  /** \brief Rows scored: those with non-zero cost (zero-cost rows are never test rows). */
  int scoredRows = 0;
  /** \brief Rows of the data set. */
  int totalRows = 0;
  /** \brief Rows of each fold (all non-zero rows, before the test subsets). */
  std::vector<std::vector<int>> folds;
  /** \brief Strategies in the order they were first run (IDW first, then per kernel). */
  std::vector<StrategyValidation> strategies;
};

/** \brief What a running cross-validation is doing (for progress output). */
struct CrossValidationProgress {
  /** \brief A fold starts, hyperparameters were trained, or a GP strategy was scored. */
  enum class Kind { Fold, Trained, Scored };
  /** \brief What happened. */
  Kind kind = Kind::Fold;
  /** \brief Fold index (from 0) and fold count. */
  int fold = 0, folds = 0;
  /** \brief Training and test rows of the fold (Fold). */
  int trainRows = 0, testRows = 0;
  /** \brief Kernel (Trained) or strategy label (Scored). */
  std::string name;
  /** \brief Training time in s (Trained) or sMSE (Scored). */
  double value = 0;
};

/** \brief Cross-validation of GP deformation cost strategies (thesis 5.5, Figure 5.11):
    non-zero rows split into folds, each fold scored by models trained on the others;
    hyperparameters are trained once per kernel and fold and shared by GPD, GPO and GPF. */
class CrossValidation {
 public:
  /** \brief Hyperparameters of one kernel trained on one training set. */
  struct Trained {
    /** \brief Trained kernel. */
    KernelPtr kernel;
    /** \brief log sigma_n. */
    double logNoise = 0;
    /** \brief Training time in s. */
    double seconds = 0;
  };
  /** \brief Progress callback. */
  using Progress = std::function<void(const CrossValidationProgress&)>;

  /** \brief The non-zero-cost rows of \p data split into \p folds folds with \p seed: by
      trajectory id (all rows of a trajectory in one fold) or, with \p byRow, row by row. Each
      fold's rows are sorted. Throws GpError unless 1 <= folds. */
  static std::vector<std::vector<int>> makeFolds(const dataset::DataSet& data, int folds,
                                                 std::uint64_t seed, bool byRow = false);
  /** \brief Number of fold units: distinct trajectory ids, or non-zero rows with \p byRow. */
  static int foldUnits(const dataset::DataSet& data, bool byRow);
  /** \brief \p rows shuffled with \p rng and cut to at most \p n. */
  static std::vector<int> sample(std::vector<int> rows, int n, std::mt19937_64& rng);
  /** \brief Label of a strategy and kernel: "GPD-NN", "GPF-SE", "IDW". */
  static std::string label(Strategy s, const std::string& kernel);
  /** \brief GPD hyperparameters of \p kernel trained on \p train. */
  static Trained trainKernel(const dataset::DataSet& train, const std::string& kernel,
                             const CrossValidationOptions& o);
  /** \brief Fit strategy \p s with M = \p m on \p train (with \p hyper's hyperparameters if
      given) and score it on \p test. */
  static ValidationRun runOne(const dataset::DataSet& train, const dataset::DataSet& test,
                              const std::string& kernel, Strategy s, int m, const Trained* hyper,
                              const CrossValidationOptions& o);
  /** \brief Error budget of \p runs (test rows pooled) at the quantiles \p quantiles. */
  static std::vector<ErrorBudgetTier> errorBudget(const dataset::DataSet& data,
                                                  const std::vector<ValidationRun>& runs,
                                                  const std::vector<double>& quantiles = {0.99,
                                                                                          0.9});
  /** \brief Cross-validate every strategy and kernel of \p o on \p data. Throws GpError if
      o.folds < 2 or exceeds foldUnits(). */
  static CrossValidationResult run(const dataset::DataSet& data, const CrossValidationOptions& o,
                                   const Progress& progress = {});
};

}  // namespace ompl_deform::gp
