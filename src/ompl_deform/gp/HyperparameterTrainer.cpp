#include "ompl_deform/gp/HyperparameterTrainer.h"

#include <LBFGSB.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>
#include <thread>
#include <vector>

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
  int threads = 1;  // of one evaluation
  int evaluations = 0, failures = 0;
  double bestF = std::numeric_limits<double>::infinity();
  Eigen::VectorXd bestTheta;

  double operator()(const Eigen::VectorXd& theta, Eigen::VectorXd& grad) {
    ++evaluations;
    const int p = kernel.numParams();
    try {
      kernel.setLogParams(theta.head(p));
      Eigen::VectorXd g;
      const double lml = ExactGp::logMarginalLikelihood(kernel, theta[p], x, y, &g, threads);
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
  lb << klb, std::log(opt.minNoiseRatio * sy);
  ub << kub, std::log(std::max(1.0, 1.0001 * opt.minNoiseRatio) * sy);
  if (fixedStart)
    theta0 << kernel.logParams(), logNoise;
  else
    theta0 << kernel.initialLogParams(x, y), std::log(std::max(0.1, opt.minNoiseRatio) * sy);
  if (fixedStart) {
    // Local re-optimisation: widen the box around the given start if needed.
    lb = lb.cwiseMin((theta0.array() - 3.0).matrix());
    ub = ub.cwiseMax((theta0.array() + 3.0).matrix());
  }
  theta0 = theta0.cwiseMax(lb).cwiseMin(ub);

  TrainResult res;
  const int threads = opt.threads > 0
                          ? opt.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  Objective full{kernel, x, y, threads, 0, 0, std::numeric_limits<double>::infinity(), {}};
  {
    // The start's value only (no gradient), for the report and as the fallback result.
    ++full.evaluations;
    kernel.setLogParams(theta0.head(p));
    try {
      res.initialLml = ExactGp::logMarginalLikelihood(kernel, theta0[p], x, y, nullptr, threads);
    } catch (const GpError&) {
      ++full.failures;
      res.initialLml = -std::numeric_limits<double>::infinity();
    }
  }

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
  // Starts are drawn in order, restarts run in batches of `threads` on kernel copies and are
  // then taken in order, so the result is the same for any thread count.
  const int restarts = std::max(1, opt.restarts);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<Eigen::VectorXd> starts(restarts, theta0);
  for (int r = 1; r < restarts; ++r)
    for (int k = 0; k < theta0.size(); ++k) starts[r][k] += normal(rng);
  struct Run {
    double f = std::numeric_limits<double>::infinity();
    Eigen::VectorXd theta;
    int evaluations = 0, failures = 0;
    std::exception_ptr error;
  };
  std::vector<Run> runs(restarts);
  auto runOne = [&](int r) {
    try {
      const KernelPtr k = kernel.clone();
      // Restarts side by side run their evaluations single-threaded.
      Objective f{*k,
                  useSubset ? xs : x,
                  useSubset ? ys : y,
                  threads > 1 ? 1 : threads,
                  0,
                  0,
                  std::numeric_limits<double>::infinity(),
                  {}};
      optimise(f, starts[r], lb, ub, opt.maxIterations);
      runs[r] = {f.bestF, f.bestTheta, f.evaluations, f.failures, nullptr};
    } catch (...) {
      runs[r].error = std::current_exception();
    }
  };
  Eigen::VectorXd bestStart = theta0;
  double bestSub = std::numeric_limits<double>::infinity();
  int subEvaluations = 0, subFailures = 0;
  bool converged = false;
  for (int r0 = 0; r0 < restarts && !converged; r0 += threads) {
    const int r1 = std::min(restarts, r0 + threads);
    std::vector<std::thread> pool;
    for (int r = r0 + 1; r < r1; ++r) pool.emplace_back(runOne, r);
    runOne(r0);
    for (auto& t : pool) t.join();
    for (int r = r0; r < r1 && !converged; ++r) {
      if (runs[r].error) std::rethrow_exception(runs[r].error);
      const Run& u = runs[r];
      subEvaluations += u.evaluations;
      subFailures += u.failures;
      ++res.restartsRun;
      std::ostringstream os;
      os << "restart " << r + 1 << "/" << restarts << " on " << (useSubset ? xs.rows() : n)
         << " rows: log marginal likelihood " << -u.f;
      say(os.str());
      if (!u.theta.size()) continue;
      converged = opt.stopWhenConverged && std::isfinite(bestSub) &&
                  std::abs(u.f - bestSub) <= 1e-4 * std::abs(bestSub) + 0.1 &&
                  (u.theta - bestStart).cwiseAbs().maxCoeff() <= 0.1;
      if (u.f < bestSub) {
        bestSub = u.f;
        bestStart = u.theta;
      }
      if (converged && r + 1 < restarts) say("restarts stopped: two reached the same optimum");
    }
  }
  full.bestF = -res.initialLml;
  full.bestTheta = theta0;
  if (useSubset) {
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
  res.evaluations = full.evaluations + subEvaluations;
  res.failedFactorisations = full.failures + subFailures;
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace ompl_deform::gp
