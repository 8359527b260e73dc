#include "ompl_deform/gp/HyperparameterTrainer.h"

#include <LBFGSB.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>

#include "ompl_deform/gp/ExactGp.h"
#include "ompl_deform/gp/GpError.h"

namespace ompl_deform::gp {
namespace {

/* Negative log marginal likelihood over theta = [kernel log-params, log sigma_n]; remembers
   the best point seen, so that an optimiser exception loses nothing. */
struct Objective {
  Kernel& kernel;
  const Eigen::MatrixXd& x;
  const Eigen::VectorXd& y;
  int evaluations = 0, failures = 0;
  double bestF = std::numeric_limits<double>::infinity();
  Eigen::VectorXd bestTheta;

  double operator()(const Eigen::VectorXd& theta, Eigen::VectorXd& grad) {
    ++evaluations;
    const int p = kernel.numParams();
    try {
      kernel.setLogParams(theta.head(p));
      Eigen::VectorXd g;
      const double lml = ExactGp::logMarginalLikelihood(kernel, theta[p], x, y, &g);
      if (!g.allFinite()) throw GpError("non-finite gradient");
      grad = -g;
      if (-lml < bestF) {
        bestF = -lml;
        bestTheta = theta;
      }
      return -lml;
    } catch (const GpError&) {
      ++failures;
      grad.setZero(theta.size());
      return std::isfinite(bestF) ? bestF + 1e6 * (1.0 + std::abs(bestF)) : 1e300;
    }
  }
};

void optimise(Objective& f, Eigen::VectorXd theta, const Eigen::VectorXd& lb,
              const Eigen::VectorXd& ub, int iterations) {
  LBFGSpp::LBFGSBParam<double> param;
  param.max_iterations = iterations;
  param.epsilon = 1e-5;
  param.epsilon_rel = 1e-7;
  param.past = 3;
  param.delta = 1e-8;
  param.max_linesearch = 30;
  LBFGSpp::LBFGSBSolver<double> solver(param);
  theta = theta.cwiseMax(lb).cwiseMin(ub);
  double fx = 0;
  try {
    solver.minimize(f, theta, fx, lb, ub);
  } catch (const std::exception&) {
    // Line-search failures near the optimum are common; the best point is kept in f.
  }
}

}  // namespace

TrainResult HyperparameterTrainer::train(Kernel& kernel, double& logNoise, const Eigen::MatrixXd& x,
                                         const Eigen::VectorXd& y, const TrainOptions& opt,
                                         bool fixedStart) {
  const auto t0 = std::chrono::steady_clock::now();
  const int n = static_cast<int>(y.size()), p = kernel.numParams();
  if (n < 2) throw GpError("HyperparameterTrainer: need at least 2 rows, got " + std::to_string(n));
  auto say = [&](const std::string& s) {
    if (opt.progress) opt.progress(s);
  };
  const double sy = std::max(std::sqrt(y.squaredNorm() / n), 1e-12);
  Eigen::VectorXd theta0(p + 1), lb(p + 1), ub(p + 1);
  Eigen::VectorXd klb, kub;
  kernel.logParamBounds(x, y, klb, kub);
  lb << klb, std::log(1e-3 * sy);  // a small nugget keeps K well conditioned
  ub << kub, std::log(sy);
  if (fixedStart)
    theta0 << kernel.logParams(), logNoise;
  else
    theta0 << kernel.initialLogParams(x, y), std::log(0.1 * sy);
  if (fixedStart) {
    // Local re-optimisation: widen the box around the given start if needed.
    lb = lb.cwiseMin((theta0.array() - 3.0).matrix());
    ub = ub.cwiseMax((theta0.array() + 3.0).matrix());
  }
  theta0 = theta0.cwiseMax(lb).cwiseMin(ub);

  TrainResult res;
  Objective full{kernel, x, y, 0, 0, std::numeric_limits<double>::infinity(), {}};
  Eigen::VectorXd g;
  res.initialLml = -full(theta0, g);

  std::mt19937_64 rng(opt.seed);
  Eigen::MatrixXd xs = x;
  Eigen::VectorXd ys = y;
  const bool useSubset = n > opt.restartSubset && opt.restartSubset >= 10;
  if (useSubset) {
    std::vector<int> idx(n);
    std::iota(idx.begin(), idx.end(), 0);
    std::shuffle(idx.begin(), idx.end(), rng);
    xs.resize(opt.restartSubset, x.cols());
    ys.resize(opt.restartSubset);
    for (int i = 0; i < opt.restartSubset; ++i) {
      xs.row(i) = x.row(idx[i]);
      ys[i] = y[idx[i]];
    }
  }
  Objective sub{kernel, xs, ys, 0, 0, std::numeric_limits<double>::infinity(), {}};
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::VectorXd bestStart = theta0;
  double bestSub = std::numeric_limits<double>::infinity();
  for (int r = 0; r < std::max(1, opt.restarts); ++r) {
    Eigen::VectorXd start = theta0;
    if (r > 0)
      for (int k = 0; k < start.size(); ++k) start[k] += normal(rng);
    Objective& f = useSubset ? sub : full;
    f.bestF = std::numeric_limits<double>::infinity();
    optimise(f, start, lb, ub, opt.maxIterations);
    std::ostringstream os;
    os << "restart " << r + 1 << "/" << opt.restarts << " on " << (useSubset ? xs.rows() : n)
       << " rows: log marginal likelihood " << -f.bestF;
    say(os.str());
    if (f.bestF < bestSub && f.bestTheta.size()) {
      bestSub = f.bestF;
      bestStart = f.bestTheta;
    }
  }
  full.bestF = -res.initialLml;
  full.bestTheta = theta0;
  if (useSubset) {
    Eigen::VectorXd gg;
    full(bestStart, gg);
    optimise(full, bestStart, lb, ub, opt.polishIterations);
    std::ostringstream os;
    os << "polish on " << n << " rows: log marginal likelihood " << -full.bestF;
    say(os.str());
  } else if (bestSub < full.bestF) {
    full.bestF = bestSub;
    full.bestTheta = bestStart;
  }
  kernel.setLogParams(full.bestTheta.head(p));
  logNoise = full.bestTheta[p];
  res.finalLml = -full.bestF;
  res.evaluations = full.evaluations + sub.evaluations;
  res.failedFactorisations = full.failures + sub.failures;
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace ompl_deform::gp
