#include "ompl_deform/gp/ExactGp.h"

#include <algorithm>
#include <cmath>
#include <thread>
#include <vector>

#include "ompl_deform/gp/GpError.h"

namespace ompl_deform::gp {

ExactGp::ExactGp(const Kernel& kernel, double logNoise)
    : kernel_(kernel.clone()), logNoise_(logNoise) {}

double ExactGp::factorise(Eigen::MatrixXd& k, Eigen::LLT<Eigen::MatrixXd>& llt) {
  llt.compute(k);
  if (llt.info() == Eigen::Success) return 0.0;
  const double scale = std::max(k.diagonal().mean(), 1e-300);
  for (double rel = 1e-10; rel <= 1e-4 * 1.0001; rel *= 100.0) {
    const double j = rel * scale;
    k.diagonal().array() += j;
    llt.compute(k);
    k.diagonal().array() -= j;
    if (llt.info() == Eigen::Success) return j;
  }
  throw GpError("Cholesky factorisation of the " + std::to_string(k.rows()) + " x " +
                std::to_string(k.rows()) +
                " covariance matrix failed even with jitter 1e-4 of its mean diagonal "
                "(hyperparameters degenerate or inputs non-finite)");
}

void ExactGp::fit(const Eigen::MatrixXd& x, const Eigen::VectorXd& y) {
  fit(x, y, y.size() ? y.mean() : 0.0);
}

void ExactGp::fit(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, double mean) {
  if (x.rows() != y.size() || x.rows() == 0)
    throw GpError("ExactGp::fit: " + std::to_string(x.rows()) + " input rows but " +
                  std::to_string(y.size()) + " targets");
  prepared_ = kernel_->prepare(x);
  mean_ = mean;
  Eigen::MatrixXd k;
  kernel_->gramPrepared(prepared_, k);
  k.diagonal().array() += std::exp(2.0 * logNoise_);
  Eigen::LLT<Eigen::MatrixXd> llt;
  jitter_ = factorise(k, llt);
  const Eigen::VectorXd yc = y.array() - mean_;
  alpha_ = llt.solve(yc);
  lower_ = llt.matrixL();
  const double n = static_cast<double>(y.size());
  lml_ = -0.5 * yc.dot(alpha_) - lower_.diagonal().array().log().sum() -
         0.5 * n * std::log(2.0 * M_PI);
}

void ExactGp::restore(const Eigen::MatrixXd& x, double mean, Eigen::MatrixXd lower,
                      Eigen::VectorXd alpha) {
  prepared_ = kernel_->prepare(x);
  mean_ = mean;
  if (lower.rows() != x.rows() || lower.cols() != x.rows() || alpha.size() != x.rows() ||
      !(lower.diagonal().array() > 0).all())
    throw GpError("ExactGp::restore: stored Cholesky factor or alpha does not fit " +
                  std::to_string(x.rows()) + " training rows");
  lower_ = std::move(lower);
  alpha_ = std::move(alpha);
}

Prediction ExactGp::predict(const Eigen::VectorXd& x) const {
  Eigen::MatrixXd row = x.transpose();
  const RowMatrix q = kernel_->prepare(row);
  Eigen::VectorXd ks;
  kernel_->crossPrepared(prepared_, q.data(), ks);
  Prediction p;
  p.mean = mean_ + ks.dot(alpha_);
  lower_.triangularView<Eigen::Lower>().solveInPlace(ks);
  const double latent =
      kernel_->selfPrepared(q.data(), static_cast<int>(q.cols())) - ks.squaredNorm();
  p.variance = std::max(latent, 0.0) + std::exp(2.0 * logNoise_);
  return p;
}

double ExactGp::logMarginalLikelihood(const Kernel& kernel, double logNoise,
                                      const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                                      Eigen::VectorXd* grad, int threads) {
  const int n = static_cast<int>(y.size());
  Eigen::MatrixXd k;
  kernel.gramLowerPrepared(kernel.prepare(x), k);  // LLT reads the lower triangle only
  const double sn2 = std::exp(2.0 * logNoise);
  k.diagonal().array() += sn2;
  Eigen::LLT<Eigen::MatrixXd> llt;
  factorise(k, llt);
  const Eigen::VectorXd alpha = llt.solve(y);
  const double lml = -0.5 * y.dot(alpha) - llt.matrixLLT().diagonal().array().log().sum() -
                     0.5 * n * std::log(2.0 * M_PI);
  if (!std::isfinite(lml)) throw GpError("log marginal likelihood is not finite");
  if (grad) {
    // W = alpha alpha^T - K^-1, with K^-1 = L^-T L^-1 (Eq. 5.15). Both steps skip the zero
    // triangles: column block J of X = L^-1 solves L[c0:, c0:] X[c0:, J] = I, and the lower
    // part of K^-1[:, J] is X[c0:, c0:]^T X[c0:, J] (about 2n^3/3 flops instead of 2n^3).
    // Blocks are independent: they are dealt round-robin to threads (Eigen runs without
    // OpenMP here).
    Eigen::MatrixXd linv = Eigen::MatrixXd::Zero(n, n), kinv(n, n);
    const Eigen::MatrixXd& l = llt.matrixLLT();
    constexpr int kBlock = 32;
    const int blocks = (n + kBlock - 1) / kBlock;
    const int cores = threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
    const int nt = n >= 256 ? std::clamp(cores, 1, 4) : 1;
    auto block = [&](int t, bool second) {
      for (int b = t; b < blocks; b += nt) {
        const int c0 = b * kBlock;  // neighboring blocks cost about the same
        const int bs = std::min(kBlock, n - c0), m = n - c0;
        if (!second) {
          linv.block(c0, c0, bs, bs).setIdentity();
          l.block(c0, c0, m, m)
              .triangularView<Eigen::Lower>()
              .solveInPlace(linv.block(c0, c0, m, bs));
        } else {
          kinv.block(c0, c0, m, bs).noalias() =
              linv.block(c0, c0, m, m).transpose().triangularView<Eigen::Upper>() *
              linv.block(c0, c0, m, bs);
        }
      }
    };
    for (bool second : {false, true}) {
      std::vector<std::thread> pool;
      for (int t = 1; t < nt; ++t) pool.emplace_back(block, t, second);
      block(0, second);
      for (auto& th : pool) th.join();
    }
    kinv.triangularView<Eigen::StrictlyUpper>() = kinv.transpose();
    Eigen::MatrixXd& w = linv;
    w.noalias() = alpha * alpha.transpose() - kinv;
    grad->resize(kernel.numParams() + 1);
    grad->head(kernel.numParams()) = 0.5 * kernel.gradientTrace(x, w);
    (*grad)[kernel.numParams()] = sn2 * w.trace();
  }
  return lml;
}

}  // namespace ompl_deform::gp
