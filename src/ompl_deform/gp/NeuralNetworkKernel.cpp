#include "ompl_deform/gp/NeuralNetworkKernel.h"

#include <algorithm>
#include <cmath>

#include "ompl_deform/gp/FastMath.h"
#include "ompl_deform/gp/GpError.h"

namespace ompl_deform::gp {

NeuralNetworkKernel::NeuralNetworkKernel(int featureDim) : Kernel(featureDim, featureDim + 2) {
  paramsChanged();
}

std::vector<std::string> NeuralNetworkKernel::paramNames() const {
  std::vector<std::string> n;
  for (int j = 0; j < featureDim_; ++j) n.push_back("log_l" + std::to_string(j + 1));
  n.push_back("log_beta");
  n.push_back("log_sigma_f");
  return n;
}

void NeuralNetworkKernel::paramsChanged() {
  invL2_ = (-2.0 * logParams_.head(featureDim_)).array().exp();
  beta_ = std::exp(logParams_[featureDim_]);
  sf2_ = std::exp(2.0 * logParams_[featureDim_ + 1]);
}

RowMatrix NeuralNetworkKernel::prepare(const Eigen::MatrixXd& x) const {
  if (x.cols() != featureDim_)
    throw GpError("nn kernel: expected " + std::to_string(featureDim_) + " features, got " +
                  std::to_string(x.cols()));
  const int n = static_cast<int>(x.rows());
  RowMatrix w(n, featureDim_ + 1);
  const double sb = std::sqrt(beta_);
  for (int i = 0; i < n; ++i) {
    double s = 1.0 + beta_;
    w(i, 0) = sb;
    for (int j = 0; j < featureDim_; ++j) {
      const double z = std::sqrt(2.0 * invL2_[j]) * x(i, j);
      w(i, j + 1) = z;
      s += z * z;
    }
    w.row(i) /= std::sqrt(s);
  }
  return w;
}

double NeuralNetworkKernel::evalPrepared(const double* a, const double* b, int q) const {
  double s = 0;
  for (int j = 0; j < q; ++j) s += a[j] * b[j];
  return sf2_ * std::asin(std::clamp(s, -1.0, 1.0));
}

void NeuralNetworkKernel::gramLowerInto(const RowMatrix& p, double* k, int ldk) const {
  // Dot products of the lower triangle, then a vectorised asin down each of its columns.
  const int n = static_cast<int>(p.rows());
  FastMath::gramLower(p.data(), n, static_cast<int>(p.cols()), k, ldk);
  for (int j = 0; j < n; ++j) {
    double* col = k + static_cast<long>(j) * ldk + j;
    FastMath::asinArray(col, col, n - j, sf2_);
  }
}

void NeuralNetworkKernel::gramLowerPrepared(const RowMatrix& p, Eigen::MatrixXd& k) const {
  k.resize(p.rows(), p.rows());
  gramLowerInto(p, k.data(), static_cast<int>(p.rows()));
}

void NeuralNetworkKernel::gramPrepared(const RowMatrix& p, Eigen::MatrixXd& k) const {
  gramLowerPrepared(p, k);
  k.triangularView<Eigen::StrictlyUpper>() = k.transpose();
}

void NeuralNetworkKernel::crossPrepared(const RowMatrix& p, const double* q,
                                        Eigen::VectorXd& k) const {
  const Eigen::Map<const Eigen::VectorXd> qv(q, p.cols());
  k.noalias() = p * qv;
  FastMath::asinArray(k.data(), k.data(), static_cast<int>(k.size()), sf2_);
}

Eigen::VectorXd NeuralNetworkKernel::gradientTrace(const Eigen::MatrixXd& x,
                                                   const Eigen::MatrixXd& w) const {
  // Pairwise loop over the lower triangle (W symmetric, read column by column); it needs no
  // n x n temporaries, which matters more than vectorisation for n ~ 1000.
  // With r = A / sqrt(N_i N_j): dr = dA / sqrt(N_i N_j) - r / 2 (dN_i / N_i + dN_j / N_j).
  const int n = static_cast<int>(x.rows()), d = featureDim_;
  const RowMatrix t = x * invL2_.cwiseSqrt().asDiagonal();  // t = x / l
  Eigen::VectorXd nrm(n);
  for (int i = 0; i < n; ++i) nrm[i] = 1.0 + beta_ + 2.0 * t.row(i).squaredNorm();
  Eigen::VectorXd g = Eigen::VectorXd::Zero(numParams());
  for (int j = 0; j < n; ++j) {
    const double* tj = t.row(j).data();
    const double* col = w.col(j).data();
    for (int i = j; i < n; ++i) {
      const double* ti = t.row(i).data();
      const double wij = i == j ? col[i] : 2.0 * col[i];
      double dot = 0;
      for (int k = 0; k < d; ++k) dot += ti[k] * tj[k];
      const double sq = std::sqrt(nrm[i] * nrm[j]);
      const double r = std::clamp((beta_ + 2.0 * dot) / sq, -1.0, 1.0);
      const double c = wij * sf2_ / std::sqrt(std::max(1.0 - r * r, 1e-300));
      const double hi = 0.5 * r / nrm[i], hj = 0.5 * r / nrm[j];
      for (int k = 0; k < d; ++k)
        g[k] += c * (-4.0 * ti[k] * tj[k] / sq + 4.0 * (hi * ti[k] * ti[k] + hj * tj[k] * tj[k]));
      g[d] += c * beta_ * (1.0 / sq - hi - hj);
      g[d + 1] += wij * 2.0 * sf2_ * std::asin(r);
    }
  }
  return g;
}

Eigen::MatrixXd NeuralNetworkKernel::neighborPoints(const Eigen::MatrixXd& x) const {
  return x * invL2_.cwiseSqrt().asDiagonal();
}

Eigen::VectorXd NeuralNetworkKernel::initialLogParams(const Eigen::MatrixXd& x,
                                                      const Eigen::VectorXd& y) const {
  Eigen::VectorXd p(numParams());
  for (int j = 0; j < featureDim_; ++j) {
    const double sd =
        x.rows() > 1 ? std::sqrt((x.col(j).array() - x.col(j).mean()).square().mean()) : 1.0;
    p[j] = std::log(std::max(sd, 1e-6));
  }
  p[featureDim_] = 0.0;
  const double sy = y.size() > 1 ? std::sqrt((y.array() - y.mean()).square().mean()) : 1.0;
  p[featureDim_ + 1] = std::log(std::max(sy, 1e-12));
  return p;
}

}  // namespace ompl_deform::gp
