#pragma once
#include "ompl_deform/gp/Kernel.h"

namespace ompl_deform::gp {

/** \brief Neural-network kernel of Eq. 5.10 (Williams 1998; GPML covNN):
    k = sigma_f^2 asin((beta + 2 a'S b) / sqrt((1 + beta + 2 a'S a)(1 + beta + 2 b'S b))),
    S = diag(l_1 .. l_d)^-2. Hyperparameters [log l_1 .. log l_d, log beta, log sigma_f].

    Prepared rows are w = (sqrt(beta), sqrt(2) x / l) / sqrt(1 + beta + 2 x'S x), so that
    k = sigma_f^2 asin(w_a . w_b). Neighbors are ranked by Euclidean distance of x / l (the
    kernel is not stationary, so no distance ranks exactly as it does). */
class NeuralNetworkKernel : public Kernel {
 public:
  /** \brief Kernel over \p featureDim dimensions, all length-scales 1, beta 1, sigma_f 1. */
  explicit NeuralNetworkKernel(int featureDim);
  std::string name() const override { return "nn"; }
  std::vector<std::string> paramNames() const override;
  RowMatrix prepare(const Eigen::MatrixXd& x) const override;
  double evalPrepared(const double* a, const double* b, int q) const override;
  void gramPrepared(const RowMatrix& p, Eigen::MatrixXd& k) const override;
  void gramLowerPrepared(const RowMatrix& p, Eigen::MatrixXd& k) const override;
  void gramLowerInto(const RowMatrix& p, double* k, int ldk) const override;
  void crossPrepared(const RowMatrix& p, const double* q, Eigen::VectorXd& k) const override;
  Eigen::VectorXd gradientTrace(const Eigen::MatrixXd& x, const Eigen::MatrixXd& w) const override;
  Eigen::MatrixXd neighborPoints(const Eigen::MatrixXd& x) const override;
  Eigen::VectorXd initialLogParams(const Eigen::MatrixXd& x,
                                   const Eigen::VectorXd& y) const override;
  KernelPtr clone() const override { return std::make_shared<NeuralNetworkKernel>(*this); }

 protected:
  void paramsChanged() override;

 private:
  Eigen::VectorXd invL2_;
  double beta_ = 1, sf2_ = 1;
};

/** \brief Shared pointer to a neural-network kernel. */
using NeuralNetworkKernelPtr = std::shared_ptr<NeuralNetworkKernel>;

}  // namespace ompl_deform::gp
