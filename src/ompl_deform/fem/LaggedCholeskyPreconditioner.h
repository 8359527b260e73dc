#pragma once
#include <Eigen/Core>
#include <memory>

#include "ompl_deform/fem/BlockLdltFactor.h"

namespace ompl_deform::fem {

/** \brief CG preconditioner that applies a sparse Cholesky factorisation of an earlier
    system matrix (BlockLdltFactor).

    The implicit step's matrix M + h D + h^2 R K R^T changes slowly with the rotations, so a
    factorisation from a few steps ago is a near-exact inverse: CG then needs a handful of
    iterations instead of dozens. DynamicSimulator refreshes the factorisation when CG needed
    too many iterations. Plugs into Eigen::ConjugateGradient as its Preconditioner. */
class LaggedCholeskyPreconditioner {
 public:
  /** \brief Factorisation type. */
  using Factor = BlockLdltFactor;
  /** \brief Called by Eigen's CG; the factor is set with setFactor() instead. */
  template <class MatType>
  LaggedCholeskyPreconditioner& compute(const MatType&) {
    return *this;
  }
  /** \brief Called by Eigen's CG; no-op. */
  template <class MatType>
  LaggedCholeskyPreconditioner& analyzePattern(const MatType&) {
    return *this;
  }
  /** \brief Called by Eigen's CG; no-op. */
  template <class MatType>
  LaggedCholeskyPreconditioner& factorize(const MatType&) {
    return *this;
  }
  /** \brief Use \p factor (may be null: identity preconditioner). */
  void setFactor(const Factor* factor) { factor_ = factor; }
  /** \brief Apply the preconditioner: solve with the lagged factor. */
  template <class Rhs>
  Eigen::VectorXd solve(const Eigen::MatrixBase<Rhs>& b) const {
    if (!factor_) return b;
    return factor_->solve(Eigen::VectorXd(b));
  }
  /** \brief Always Success: a failed factorisation is never installed. */
  Eigen::ComputationInfo info() const { return Eigen::Success; }

 private:
  const Factor* factor_ = nullptr;
};

}  // namespace ompl_deform::fem
