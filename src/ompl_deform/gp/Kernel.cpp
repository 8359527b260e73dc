#include "ompl_deform/gp/Kernel.h"

#include <cmath>

#include "ompl_deform/gp/GpError.h"
#include "ompl_deform/gp/NeuralNetworkKernel.h"
#include "ompl_deform/gp/SeArdKernel.h"
#include "ompl_deform/gp/TrajectorySeKernel.h"

namespace ompl_deform::gp {

Kernel::Kernel(int featureDim, int numParams)
    : logParams_(Eigen::VectorXd::Zero(numParams)), featureDim_(featureDim) {}

void Kernel::setLogParams(const Eigen::VectorXd& p) {
  if (p.size() != logParams_.size())
    throw GpError("kernel '" + name() + "': expected " + std::to_string(logParams_.size()) +
                  " hyperparameters, got " + std::to_string(p.size()));
  if (!p.allFinite()) throw GpError("kernel '" + name() + "': non-finite hyperparameter");
  logParams_ = p;
  paramsChanged();
}

double Kernel::signalVariance() const { return std::exp(2.0 * logParams_[numParams() - 1]); }

void Kernel::gramPrepared(const RowMatrix& p, Eigen::MatrixXd& k) const {
  const int n = static_cast<int>(p.rows()), q = static_cast<int>(p.cols());
  k.resize(n, n);
  for (int j = 0; j < n; ++j) {
    double* col = k.col(j).data();
    const double* b = p.row(j).data();
    col[j] = selfPrepared(b, q);
    for (int i = j + 1; i < n; ++i) col[i] = evalPrepared(p.row(i).data(), b, q);
  }
  k.triangularView<Eigen::StrictlyUpper>() = k.transpose();
}

void Kernel::gramLowerInto(const RowMatrix& p, double* k, int ldk) const {
  Eigen::MatrixXd full;
  gramLowerPrepared(p, full);
  for (Eigen::Index j = 0; j < full.cols(); ++j)
    for (Eigen::Index i = j; i < full.rows(); ++i) k[i + j * ldk] = full(i, j);
}

void Kernel::crossPrepared(const RowMatrix& p, const double* q, Eigen::VectorXd& k) const {
  const int n = static_cast<int>(p.rows()), d = static_cast<int>(p.cols());
  k.resize(n);
  for (int i = 0; i < n; ++i) k[i] = evalPrepared(p.row(i).data(), q, d);
}

Eigen::MatrixXd Kernel::gram(const Eigen::MatrixXd& x) const {
  Eigen::MatrixXd k;
  gramPrepared(prepare(x), k);
  return k;
}

double Kernel::eval(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
  Eigen::MatrixXd x(2, a.size());
  x.row(0) = a.transpose();
  x.row(1) = b.transpose();
  const RowMatrix p = prepare(x);
  return evalPrepared(p.row(0).data(), p.row(1).data(), static_cast<int>(p.cols()));
}

void Kernel::logParamBounds(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                            Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  const Eigen::VectorXd init = initialLogParams(x, y);
  // e^7 ~ 1100: three orders of magnitude either side of the data-driven start.
  lower = init.array() - 7.0;
  upper = init.array() + 7.0;
}

nlohmann::json Kernel::toJson() const {
  nlohmann::json j;
  j["name"] = name();
  j["feature_dim"] = featureDim_;
  j["param_names"] = paramNames();
  j["log_params"] = std::vector<double>(logParams_.data(), logParams_.data() + logParams_.size());
  return j;
}

KernelPtr Kernel::fromJson(const nlohmann::json& j) {
  auto need = [&](const char* f) -> const nlohmann::json& {
    if (!j.contains(f)) throw GpError(std::string("kernel: field '") + f + "' is missing");
    return j.at(f);
  };
  try {
    const std::string name = need("name").get<std::string>();
    const nlohmann::json& dim = need("feature_dim");
    if (!dim.is_number_integer() || dim.get<long long>() < 1 || dim.get<long long>() > 64)
      throw GpError("kernel: field 'feature_dim' must be an integer in [1, 64], is " + dim.dump());
    KernelPtr k;
    if (name == "trajectory_se")
      k = std::make_shared<TrajectorySeKernel>(need("feature_dim").get<int>() == 5 ? 2 : 3,
                                               need("geodesic").get<bool>());
    else if (name == "se_ard")
      k = std::make_shared<SeArdKernel>(need("feature_dim").get<int>());
    else if (name == "nn")
      k = std::make_shared<NeuralNetworkKernel>(need("feature_dim").get<int>());
    else
      throw GpError("kernel: unknown name '" + name + "' (trajectory_se, se_ard, nn)");
    const auto p = need("log_params").get<std::vector<double>>();
    k->setLogParams(Eigen::Map<const Eigen::VectorXd>(p.data(), static_cast<int>(p.size())));
    if (need("feature_dim").get<int>() != k->featureDim())
      throw GpError("kernel: field 'feature_dim' does not match the kernel");
    return k;
  } catch (const nlohmann::json::exception& e) {
    throw GpError(std::string("kernel: malformed field: ") + e.what());
  }
}

}  // namespace ompl_deform::gp
