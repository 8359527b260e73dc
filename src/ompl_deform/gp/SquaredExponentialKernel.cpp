#include "ompl_deform/gp/SquaredExponentialKernel.h"

#include <algorithm>
#include <cmath>

#include "ompl_deform/gp/FastMath.h"
#include "ompl_deform/gp/GpError.h"

namespace ompl_deform::gp {
namespace {

int countGroups(const std::vector<int>& groups) {
  int g = 0;
  for (int v : groups) {
    if (v < 0) throw GpError("SquaredExponentialKernel: negative group index");
    g = std::max(g, v + 1);
  }
  return g;
}

/* Great-circle angle from the chord length c between two unit vectors: 2 asin(c / 2). */
double arcSquared(double chord2) {
  const double a = 2.0 * std::asin(std::min(1.0, 0.5 * std::sqrt(chord2)));
  return a * a;
}

}  // namespace

SquaredExponentialKernel::SquaredExponentialKernel(std::vector<int> groups,
                                                   std::vector<bool> sphere, bool geodesic)
    : Kernel(static_cast<int>(groups.size()), countGroups(groups) + 1),
      groups_(std::move(groups)),
      sphere_(std::move(sphere)),
      geodesic_(geodesic),
      numGroups_(countGroups(groups_)) {
  if (static_cast<int>(sphere_.size()) != numGroups_)
    throw GpError("SquaredExponentialKernel: sphere flags must have one entry per group");
  paramsChanged();
}

std::vector<std::string> SquaredExponentialKernel::paramNames() const {
  std::vector<std::string> n;
  for (int g = 0; g < numGroups_; ++g) n.push_back("log_l" + std::to_string(g + 1));
  n.push_back("log_sigma_f");
  return n;
}

void SquaredExponentialKernel::paramsChanged() {
  invL2_.resize(numGroups_);
  for (int g = 0; g < numGroups_; ++g) invL2_[g] = std::exp(-2.0 * logParams_[g]);
  invScale_.resize(featureDim_);
  for (int j = 0; j < featureDim_; ++j) invScale_[j] = std::exp(-logParams_[groups_[j]]);
  sf2_ = std::exp(2.0 * logParams_[numGroups_]);
}

RowMatrix SquaredExponentialKernel::prepare(const Eigen::MatrixXd& x) const {
  if (x.cols() != featureDim_)
    throw GpError(name() + ": expected " + std::to_string(featureDim_) + " features, got " +
                  std::to_string(x.cols()));
  if (geodesic_) return x;  // distances need the unit vectors themselves
  return x * invScale_.asDiagonal();
}

void SquaredExponentialKernel::groupDistances(const double* a, const double* b, double* d) const {
  std::fill(d, d + numGroups_, 0.0);
  for (int j = 0; j < featureDim_; ++j) {
    const double t = a[j] - b[j];
    d[groups_[j]] += t * t;
  }
  if (geodesic_)
    for (int g = 0; g < numGroups_; ++g)
      if (sphere_[g]) d[g] = arcSquared(d[g]);
}

double SquaredExponentialKernel::evalPrepared(const double* a, const double* b, int q) const {
  double s = 0;
  if (!geodesic_) {
    for (int j = 0; j < q; ++j) {
      const double t = a[j] - b[j];
      s += t * t;
    }
  } else {
    double d[16];
    groupDistances(a, b, d);
    for (int g = 0; g < numGroups_; ++g) s += d[g] * invL2_[g];
  }
  return sf2_ * std::exp(-0.5 * s);
}

void SquaredExponentialKernel::gramPrepared(const RowMatrix& p, Eigen::MatrixXd& k) const {
  gramLowerPrepared(p, k);
  if (!geodesic_ && p.rows() >= 8) k.triangularView<Eigen::StrictlyUpper>() = k.transpose();
}

void SquaredExponentialKernel::gramLowerPrepared(const RowMatrix& p, Eigen::MatrixXd& k) const {
  if (geodesic_ || p.rows() < 8) {
    Kernel::gramPrepared(p, k);
    return;
  }
  k.resize(p.rows(), p.rows());
  gramLowerInto(p, k.data(), static_cast<int>(p.rows()));
}

void SquaredExponentialKernel::gramLowerInto(const RowMatrix& p, double* k, int ldk) const {
  if (geodesic_) {
    Kernel::gramLowerInto(p, k, ldk);
    return;
  }
  // |a - b|^2 = |a|^2 + |b|^2 - 2 a.b from the lower triangle of one product (its diagonal
  // holds the |a|^2, read before column j overwrites its own); a vectorised exp down each
  // column of the lower triangle.
  const int n = static_cast<int>(p.rows());
  FastMath::gramLower(p.data(), n, static_cast<int>(p.cols()), k, ldk);
  for (int j = 0; j < n; ++j) {
    double* col = k + static_cast<long>(j) * ldk;
    const double sqj = col[j];
    col[j] = sf2_;
    for (int i = j + 1; i < n; ++i) {
      const double sqi = k[i + static_cast<long>(i) * ldk];
      col[i] = -0.5 * std::max(sqi + sqj - 2.0 * col[i], 0.0);
    }
    FastMath::expArray(col + j + 1, col + j + 1, n - j - 1, sf2_);
  }
}

Eigen::VectorXd SquaredExponentialKernel::gradientTrace(const Eigen::MatrixXd& x,
                                                        const Eigen::MatrixXd& w) const {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(numParams());
  const int n = static_cast<int>(x.rows());
  if (!geodesic_) {
    // M = W o K; sum_ij M_ij D^g_ij = 2 s_g . (M 1) - 2 sum((M X_g) o X_g), s_g = |x_i,g|^2.
    Eigen::MatrixXd m;
    gramPrepared(prepare(x), m);
    g[numGroups_] = 2.0 * (w.array() * m.array()).sum();
    m.array() *= w.array();
    const Eigen::VectorXd m1 = m.rowwise().sum();
    const Eigen::MatrixXd mx = m * x;
    for (int j = 0; j < featureDim_; ++j) {
      const double t =
          2.0 * x.col(j).array().square().matrix().dot(m1) - 2.0 * mx.col(j).dot(x.col(j));
      g[groups_[j]] += t * invL2_[groups_[j]];
    }
    return g;
  }
  const RowMatrix r = x;
  double d[16];
  for (int j = 0; j < n; ++j) {
    g[numGroups_] += w(j, j) * 2.0 * sf2_;
    const double* b = r.row(j).data();
    for (int i = j + 1; i < n; ++i) {
      groupDistances(r.row(i).data(), b, d);
      double s = 0;
      for (int k = 0; k < numGroups_; ++k) s += d[k] * invL2_[k];
      const double wk = (w(i, j) + w(j, i)) * sf2_ * std::exp(-0.5 * s);
      for (int k = 0; k < numGroups_; ++k) g[k] += wk * d[k] * invL2_[k];
      g[numGroups_] += 2.0 * wk;
    }
  }
  return g;
}

Eigen::MatrixXd SquaredExponentialKernel::neighborPoints(const Eigen::MatrixXd& x) const {
  // Chordal-scaled points; exact kernel ranking for the chordal form, close for geodesic.
  return x * invScale_.asDiagonal();
}

Eigen::VectorXd SquaredExponentialKernel::initialLogParams(const Eigen::MatrixXd& x,
                                                           const Eigen::VectorXd& y) const {
  Eigen::VectorXd p(numParams());
  Eigen::VectorXd spread = Eigen::VectorXd::Zero(numGroups_);
  if (x.rows() > 1) {
    const Eigen::RowVectorXd mean = x.colwise().mean();
    for (int j = 0; j < featureDim_; ++j)
      spread[groups_[j]] += (x.col(j).array() - mean[j]).square().mean();
  }
  for (int g = 0; g < numGroups_; ++g) p[g] = std::log(std::max(0.5 * std::sqrt(spread[g]), 1e-6));
  const double sy = y.size() > 1 ? std::sqrt((y.array() - y.mean()).square().mean()) : 1.0;
  p[numGroups_] = std::log(std::max(sy, 1e-12));
  return p;
}

KernelPtr SquaredExponentialKernel::clone() const {
  return std::make_shared<SquaredExponentialKernel>(*this);
}

nlohmann::json SquaredExponentialKernel::toJson() const {
  nlohmann::json j = Kernel::toJson();
  j["geodesic"] = geodesic_;
  j["groups"] = groups_;
  return j;
}

}  // namespace ompl_deform::gp
