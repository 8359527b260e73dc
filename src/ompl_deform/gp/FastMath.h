#pragma once

// Functions marked OMPL_DEFORM_CLONES are compiled three times on x86-64 GCC 11 or later, for
// x86-64-v4 (AVX-512), x86-64-v3 (AVX2, FMA) and the baseline, and the build for the CPU at
// hand is chosen at load time (function multi-versioning); elsewhere they are compiled once.
// For the gp library's own sources.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 11 && defined(__x86_64__) && \
    defined(__linux__)
#define OMPL_DEFORM_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
// AVX2 without FMA: for code that must round exactly as the baseline build does (a fused
// multiply-add rounds once where a multiply and an add round twice).
#define OMPL_DEFORM_CLONES_NO_FMA __attribute__((target_clones("avx2", "default")))
#else
#define OMPL_DEFORM_CLONES
#define OMPL_DEFORM_CLONES_NO_FMA
#endif

namespace ompl_deform::gp {

/** \brief Vectorisable kernels for small local GPs: arcsine and exponential over arrays, the
    lower triangle of a Gram matrix of dot products, and an in-place Cholesky factorisation
    with triangular solves. Each runs an AVX-512 or AVX2 build where the CPU has it
    (OMPL_DEFORM_CLONES) and a portable one otherwise; results agree with std::asin, std::exp
    and Eigen::LLT to rounding (a few ulp). */
class FastMath {
 public:
  /** \brief out[i] = scale * asin(clamp(in[i], -1, 1)) for i < n; \p in may equal \p out. */
  static void asinArray(const double* in, double* out, int n, double scale);
  /** \brief out[i] = scale * exp(in[i]) for i < n, within an ulp of std::exp (arguments
      clamped to [-746, 709.75]: below, exp underflows to 0); \p in may equal \p out. */
  static void expArray(const double* in, double* out, int n, double scale);
  /** \brief k[i + j * ldk] = p_i . p_j for n >= i >= j, the lower triangle of P P^T for the
      row-major n x q matrix \p p (rows p_i); the upper triangle is not written. Each dot
      product sums over the q coordinates in order. */
  static void gramLower(const double* p, int n, int q, double* k, int ldk);
  /** \brief Overwrite the lower triangle of the column-major n x n matrix \p a (leading
      dimension \p lda) with its Cholesky factor L (A = L L^T); reads only the lower triangle.
      With \p extraRows = m > 0 the m x n block B stored below it (rows n .. n + m - 1,
      lda >= n + m) is overwritten with B L^-T: each of its rows b^T by (L^-1 b)^T, the
      forward solves done with the factorisation. Returns false, leaving \p a partly
      overwritten, if A is not numerically positive definite. */
  static bool choleskyInPlace(double* a, int n, int lda, int extraRows = 0);
};

}  // namespace ompl_deform::gp
