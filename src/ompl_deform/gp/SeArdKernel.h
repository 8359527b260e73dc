#pragma once
#include "ompl_deform/gp/SquaredExponentialKernel.h"

namespace ompl_deform::gp {

/** \brief Squared exponential with one length-scale per feature dimension (ARD, Eq. 5.6). */
class SeArdKernel : public SquaredExponentialKernel {
 public:
  /** \brief ARD kernel over \p featureDim dimensions, all length-scales 1, sigma_f 1. */
  explicit SeArdKernel(int featureDim);
  std::string name() const override { return "se_ard"; }
  KernelPtr clone() const override { return std::make_shared<SeArdKernel>(*this); }
};

/** \brief Shared pointer to an SE-ARD kernel. */
using SeArdKernelPtr = std::shared_ptr<SeArdKernel>;

}  // namespace ompl_deform::gp
