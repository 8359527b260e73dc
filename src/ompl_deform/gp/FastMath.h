#pragma once

namespace ompl_deform::gp {

/** \brief Vectorisable kernels for small local GPs: arcsine over arrays and an in-place
    Cholesky factorisation with triangular solves. Each runs an AVX2 build where the CPU has
    it (GCC function multi-versioning) and a portable one otherwise; results agree with
    std::asin and Eigen::LLT to rounding (a few ulp). */
class FastMath {
 public:
  /** \brief out[i] = scale * asin(clamp(in[i], -1, 1)) for i < n; \p in may equal \p out. */
  static void asinArray(const double* in, double* out, int n, double scale);
  /** \brief Overwrite the lower triangle of the column-major n x n matrix \p a (leading
      dimension \p lda) with its Cholesky factor L (A = L L^T); reads only the lower triangle.
      Returns false, leaving \p a partly overwritten, if A is not numerically positive
      definite. */
  static bool choleskyInPlace(double* a, int n, int lda);
  /** \brief Solve L x = b in place for the lower factor \p l of choleskyInPlace. */
  static void forwardSolve(const double* l, int n, int lda, double* b);
};

}  // namespace ompl_deform::gp
