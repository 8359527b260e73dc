#include "ompl_deform/gp/CostModel.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <exception>
#include <numeric>
#include <random>
#include <thread>
#include <vector>

#include "ompl_deform/gp/FastMath.h"
#include "ompl_deform/gp/GpError.h"
#include "ompl_deform/gp/NeuralNetworkKernel.h"
#include "ompl_deform/gp/SeArdKernel.h"
#include "ompl_deform/gp/TrajectoryFeatures.h"
#include "ompl_deform/gp/TrajectorySeKernel.h"

namespace ompl_deform::gp {
namespace {

/* Per-thread scratch space of local GPs, so that a prediction allocates nothing. */
struct Scratch {
  std::vector<int> idx;
  std::vector<double> d2;
  RowMatrix local;
  Eigen::MatrixXd k;
  Eigen::VectorXd ks, y;
  Eigen::LLT<Eigen::MatrixXd> llt;
};

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

std::vector<int> randomSubset(int n, int m, std::uint64_t seed) {
  std::vector<int> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  if (m < n) {
    std::mt19937_64 rng(seed);
    std::shuffle(idx.begin(), idx.end(), rng);
    idx.resize(m);
    std::sort(idx.begin(), idx.end());
  }
  return idx;
}

}  // namespace

KernelPtr makeKernel(const std::string& name, int dim) {
  const int f = TrajectoryFeatures::featureDim(dim);
  if (name == "se" || name == "trajectory_se") return std::make_shared<TrajectorySeKernel>(dim);
  if (name == "se_geodesic") return std::make_shared<TrajectorySeKernel>(dim, true);
  if (name == "se_ard") return std::make_shared<SeArdKernel>(f);
  if (name == "nn") return std::make_shared<NeuralNetworkKernel>(f);
  throw GpError("unknown kernel '" + name + "' (se, se_geodesic, se_ard, nn)");
}

CostModelPtr CostModel::fit(const dataset::DataSet& data, const CostModelOptions& opt) {
  data.validate("data set '" + data.info.object + "'");
  if (opt.neighbors < 1 || opt.neighbors > kMaxNeighbors)
    throw GpError("option 'neighbors' must be in [1, " + std::to_string(kMaxNeighbors) + "], is " +
                  std::to_string(opt.neighbors));
  if (!(data.info.radius > 0) || !std::isfinite(data.info.radius))
    throw GpError("data set '" + data.info.object + "': radius must be a finite number > 0, is " +
                  std::to_string(data.info.radius));
  CostModelPtr m(new CostModel());
  m->strategy_ = opt.strategy;
  m->kernelOption_ = opt.kernel;
  m->object_ = data.info.object;
  m->checksum_ = data.checksum();
  m->dim_ = data.info.dim;
  m->radius_ = data.info.radius;
  m->neighbors_ = opt.neighbors;
  m->localIterations_ = opt.localIterations;
  m->kernel_ = makeKernel(opt.kernel, m->dim_);

  std::vector<int> keep;
  for (int i = 0; i < data.size(); ++i)
    if (!opt.excludeZeroCosts || data.costs[i] > 0) keep.push_back(i);
  if (opt.strategy == Strategy::Full && static_cast<int>(keep.size()) > opt.maxFullSamples) {
    const auto sub =
        randomSubset(static_cast<int>(keep.size()), opt.maxFullSamples, opt.train.seed + 7);
    std::vector<int> k2;
    for (int i : sub) k2.push_back(keep[i]);
    keep.swap(k2);
    if (opt.train.progress)
      opt.train.progress("GPF: conditioning on a random subset of " +
                         std::to_string(opt.maxFullSamples) + " rows");
  }
  if (keep.size() < 2)
    throw GpError("data set '" + data.info.object + "': fewer than 2 rows with non-zero cost");
  const int n = static_cast<int>(keep.size());
  m->inputs_.resize(n, data.inputDim());
  m->costs_.resize(n);
  for (int i = 0; i < n; ++i) {
    m->inputs_.row(i) = data.inputs.row(keep[i]);
    m->costs_[i] = data.costs[keep[i]];
  }
  const std::string target = opt.target != "auto"                        ? opt.target
                             : opt.strategy == Strategy::InverseDistance ? "none"
                                                                         : "log";
  m->target_ = TargetTransform::fit(target, opt.backTransform, m->costs_, opt.targetScale);
  m->featureKind_ = resolveFeatures(opt, m->dim_);
  if (opt.strategy == Strategy::InverseDistance && m->target_.kind() != TargetTransform::Kind::None)
    throw GpError("option 'target' = '" + opt.target +
                  "' applies to the GP strategies (gpf, gpd, gpo), not to idw");
  m->mean_ = m->costs_.mean();
  m->var_ = std::max((m->costs_.array() - m->mean_).square().mean(), 1e-300);
  m->setTargets();
  m->features_ = TrajectoryFeatures::embed(m->inputs_, m->dim_, m->featureKind_, m->radius_);

  if (opt.presetKernel) {
    if (opt.presetKernel->featureDim() != m->kernel_->featureDim())
      throw GpError("preset kernel has " + std::to_string(opt.presetKernel->featureDim()) +
                    " features, data set needs " + std::to_string(m->kernel_->featureDim()));
    m->kernel_ = opt.presetKernel->clone();
    m->logNoise_ = opt.presetLogNoise;
  } else if (opt.strategy != Strategy::InverseDistance) {
    const auto sub = randomSubset(n, opt.maxTrainSamples, opt.train.seed);
    Eigen::MatrixXd xs(sub.size(), m->features_.cols());
    Eigen::VectorXd ys(sub.size());
    for (size_t i = 0; i < sub.size(); ++i) {
      xs.row(i) = m->features_.row(sub[i]);
      ys[i] = m->y_[sub[i]];
    }
    ys.array() -= ys.mean();
    if (opt.train.progress)
      opt.train.progress("training " + m->kernel_->name() + " hyperparameters on " +
                         std::to_string(sub.size()) + " rows");
    m->train_ = HyperparameterTrainer::train(*m->kernel_, m->logNoise_, xs, ys, opt.train);
  }
  m->build();
  if (opt.strategy == Strategy::Full) {
    m->full_ = std::make_unique<ExactGp>(*m->kernel_, m->logNoise_);
    m->full_->fit(m->features_, m->y_);
  }
  return m;
}

FeatureKind CostModel::resolveFeatures(const CostModelOptions& opt, int dim) {
  const bool endpointsOnly = needsEndpoints(opt.strategy, opt.kernel);
  if (opt.features == "auto")
    return dim == 3 && !endpointsOnly ? FeatureKind::Chord : FeatureKind::Endpoints;
  const FeatureKind k = TrajectoryFeatures::kindFromString(opt.features);
  if (k == FeatureKind::Chord && endpointsOnly)
    throw GpError("option 'features' = 'chord' does not apply to " +
                  std::string(opt.kernel == "se_geodesic" ? "kernel se_geodesic" : "idw") +
                  " (end points on the sphere needed)");
  return k;
}

void CostModel::setTargets() {
  y_.resize(costs_.size());
  for (Eigen::Index i = 0; i < costs_.size(); ++i) y_[i] = target_.forward(costs_[i]);
  priorMean_ = y_.mean();
}

void CostModel::build() {
  if (strategy_ == Strategy::InverseDistance) {
    // Thesis d_T (Eq. 5.17) uses arc lengths r * angle plus |l - l'|; chords on the sphere of
    // radius r rank the same within each end point.
    RowMatrix pts = features_;
    pts.leftCols(pts.cols() - 1) *= radius_;
    index_ = std::make_unique<NeighborIndex>(std::move(pts));
    return;
  }
  prepared_ = kernel_->prepare(features_);
  if (strategy_ != Strategy::Full)
    index_ = std::make_unique<NeighborIndex>(kernel_->neighborPoints(features_));
}

Prediction CostModel::predict(const Eigen::VectorXd& input) const {
  if (input.size() != inputDim())
    throw GpError("CostModel::predict: expected " + std::to_string(inputDim()) + " inputs, got " +
                  std::to_string(input.size()));
  return predict(input.data());
}

Prediction CostModel::predict(const double* input) const {
  double f[7];
  TrajectoryFeatures::embedRow(input, dim_, f, featureKind_, radius_);
  Prediction p;
  switch (strategy_) {
    case Strategy::Full: {
      const Eigen::Map<const Eigen::VectorXd> fv(f, features_.cols());
      p = full_->predict(fv);
      break;
    }
    case Strategy::Decomposition:
      p = predictLocal(f, false);
      break;
    case Strategy::LocalOptimisation:
      p = predictLocal(f, true);
      break;
    case Strategy::InverseDistance:
      p = predictIdw(f);
      break;
  }
  p = target_.backward(p.mean, p.variance);
  if (!std::isfinite(p.mean) || !std::isfinite(p.variance)) {
    p.mean = mean_;  // never hand NaN to a planner: fall back to the trivial model
    p.variance = var_;
  }
  p.mean = std::max(p.mean, 0.0);
  return p;
}

Prediction CostModel::predictIdw(const double* f) const {
  Scratch& s = scratch();
  const int m = std::min(neighbors_, size());
  s.idx.resize(m);
  s.d2.resize(m);
  double q[7];
  const int fd = static_cast<int>(features_.cols());
  for (int j = 0; j < fd; ++j) q[j] = j + 1 < fd ? f[j] * radius_ : f[j];
  const int found = index_->knn(q, m, s.idx.data(), s.d2.data());
  double wsum = 0, ysum = 0;
  for (int i = 0; i < found; ++i) {
    const double d = std::sqrt(s.d2[i]);
    if (d < 1e-12) return {y_[s.idx[i]], var_};
    wsum += 1.0 / d;
    ysum += y_[s.idx[i]] / d;
  }
  return {ysum / wsum, var_};
}

Prediction CostModel::predictLocal(const double* f, bool optimise) const {
  Scratch& s = scratch();
  const int m = std::min(neighbors_, size()), fd = static_cast<int>(features_.cols());
  const Eigen::Map<const Eigen::RowVectorXd> frow(f, fd);
  const Eigen::MatrixXd fm = frow;
  const Eigen::MatrixXd np = kernel_->neighborPoints(fm);
  s.idx.resize(m);
  s.d2.resize(m);
  const int found = index_->knn(np.data(), m, s.idx.data(), s.d2.data());
  s.y.resize(found);
  for (int i = 0; i < found; ++i) s.y[i] = y_[s.idx[i]] - priorMean_;
  if (optimise) {
    Eigen::MatrixXd xl(found, fd);
    for (int i = 0; i < found; ++i) xl.row(i) = features_.row(s.idx[i]);
    KernelPtr k = kernel_->clone();
    double ln = logNoise_;
    TrainOptions to;
    to.restarts = 1;
    to.maxIterations = localIterations_;
    to.restartSubset = found + 1;
    HyperparameterTrainer::train(*k, ln, xl, s.y, to, true);
    ExactGp gp(*k, ln);
    gp.fit(xl, s.y.array() + priorMean_, priorMean_);
    return gp.predict(frow.transpose());
  }
  const RowMatrix q = kernel_->prepare(fm);
  const int qd = static_cast<int>(prepared_.cols());
  s.local.resize(found, qd);
  for (int i = 0; i < found; ++i) s.local.row(i) = prepared_.row(s.idx[i]);
  // One buffer: rows 0 .. found - 1 the lower triangle of K + sn^2 I, row found the cross
  // covariances k*, row found + 1 the targets y - m. Factorising K turns the two extra rows
  // into v = L^-1 k* and w = L^-1 (y - m): mean = m + v.w, variance = k** - v.v + sn^2.
  const int ld = found + 2;
  const double sn2 = std::exp(2.0 * logNoise_);
  s.k.resize(ld, found);
  kernel_->gramLowerInto(s.local, s.k.data(), ld);
  s.k.diagonal().array() += sn2;
  kernel_->crossPrepared(s.local, q.data(), s.ks);
  s.k.row(found) = s.ks.transpose();
  s.k.row(found + 1) = s.y.transpose();
  Prediction p;
  const double kss = kernel_->selfPrepared(q.data(), qd);
  if (FastMath::choleskyInPlace(s.k.data(), found, ld, 2)) {
    p.mean = priorMean_ + s.k.row(found).dot(s.k.row(found + 1));
    p.variance = std::max(kss - s.k.row(found).squaredNorm(), 0.0) + sn2;
    return p;
  }
  // Rare: retry with growing jitter on a freshly built matrix.
  Eigen::MatrixXd kf;
  kernel_->gramPrepared(s.local, kf);
  kf.diagonal().array() += sn2;
  ExactGp::factorise(kf, s.llt);
  s.llt.matrixL().solveInPlace(s.ks);
  s.llt.matrixL().solveInPlace(s.y);
  p.mean = priorMean_ + s.ks.dot(s.y);
  p.variance = std::max(kss - s.ks.squaredNorm(), 0.0) + sn2;
  return p;
}

void CostModel::predictBatch(const Eigen::MatrixXd& inputs, Eigen::VectorXd& mean,
                             Eigen::VectorXd& variance, int threads) const {
  if (inputs.cols() != inputDim())
    throw GpError("CostModel::predictBatch: expected " + std::to_string(inputDim()) +
                  " input columns, got " + std::to_string(inputs.cols()));
  const int n = static_cast<int>(inputs.rows());
  mean.resize(n);
  variance.resize(n);
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::max(1, std::min(threads, n / 16 + 1));
  const RowMatrix rows = inputs;
  std::vector<std::exception_ptr> errors(threads);
  auto work = [&](int t) {
    try {
      for (int i = t * n / threads; i < (t + 1) * n / threads; ++i) {
        const Prediction p = predict(rows.row(i).data());
        mean[i] = p.mean;
        variance[i] = p.variance;
      }
    } catch (...) {
      errors[t] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work, t);
  work(0);
  for (auto& th : pool) th.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace ompl_deform::gp
