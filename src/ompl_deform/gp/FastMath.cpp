#include "ompl_deform/gp/FastMath.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace ompl_deform::gp {
namespace {

// Rational approximation asin(x) = x + x^3 R(x^2) on [0, 0.5] (the coefficients of FreeBSD
// msun / fdlibm e_asin.c, error below one ulp there).
constexpr double kP0 = 1.66666666666666657415e-01, kP1 = -3.25565818622400915405e-01,
                 kP2 = 2.01212532134862925881e-01, kP3 = -4.00555345006794114027e-02,
                 kP4 = 7.91534994289814532176e-04, kP5 = 3.47933107596021167570e-05,
                 kQ1 = -2.40339491173441421878e+00, kQ2 = 2.02094576023350569471e+00,
                 kQ3 = -6.88283971605453293030e-01, kQ4 = 7.70381505559019352791e-02;
constexpr double kHalfPi = 1.57079632679489661923;

}  // namespace

OMPL_DEFORM_CLONES
void FastMath::asinArray(const double* in, double* out, int n, double scale) {
  // Branch-free: |x| < 0.5 directly, otherwise asin(a) = pi/2 - 2 asin(sqrt((1 - a) / 2)).
  for (int i = 0; i < n; ++i) {
    const double x = in[i];
    const double a = std::min(std::fabs(x), 1.0);
    const bool small = a < 0.5;
    const double z = small ? a * a : 0.5 * (1.0 - a);
    const double root = std::sqrt(z);  // z >= 0; computed for both branches
    const double s = small ? a : root;
    const double p = z * (kP0 + z * (kP1 + z * (kP2 + z * (kP3 + z * (kP4 + z * kP5)))));
    const double q = 1.0 + z * (kQ1 + z * (kQ2 + z * (kQ3 + z * kQ4)));
    const double v = s + s * (p / q);
    const double r = small ? v : kHalfPi - 2.0 * v;
    out[i] = scale * std::copysign(r, x);
  }
}

namespace {

/* Rows [i, i + B) of column j of the left-looking update, a(r, j) -= sum_k<j a(r, k) a(j, k),
   summed in registers over k (ascending, as a column-by-column axpy would). Updating the
   column in memory once per k instead made each step wait for the previous store. */
template <int B>
inline void updateRows(double* a, int lda, int j, int i) {
  double* cj = a + static_cast<long>(j) * lda;
  double acc[B];
  for (int r = 0; r < B; ++r) acc[r] = cj[i + r];
  for (int k = 0; k < j; ++k) {
    const double* ck = a + static_cast<long>(k) * lda;
    const double f = ck[j];
    for (int r = 0; r < B; ++r) acc[r] -= f * ck[i + r];
  }
  for (int r = 0; r < B; ++r) cj[i + r] = acc[r];
}

}  // namespace

namespace {

// exp(x) = 2^k e^r with k the integer nearest x / ln 2 and |r| <= ln 2 / 2; ln 2 in two parts
// (fdlibm's) so that r is exact; e^r by its Taylor series to r^13 / 13! (truncation below
// 5e-18 relative).
constexpr double kLog2e = 1.44269504088896338700e+00, kLn2Hi = 6.93147180369123816490e-01,
                 kLn2Lo = 1.90821492927058770002e-10;
constexpr double kRound = 6755399441055744.0, kTwo52 = 4503599627370496.0;  // 1.5 2^52, 2^52
constexpr double kInvFactorial[] = {
    1.0 / 2,     1.0 / 6,      1.0 / 24,      1.0 / 120,      1.0 / 720,       1.0 / 5040,
    1.0 / 40320, 1.0 / 362880, 1.0 / 3628800, 1.0 / 39916800, 1.0 / 479001600, 1.0 / 6227020800.0};

/* 2^e for an integer-valued e in [-1022, 1023], from the bits of e + 1023 + 2^52. */
inline double pow2(double e) {
  const double biased = e + (1023.0 + kTwo52), two52 = kTwo52;
  std::uint64_t b, z;
  std::memcpy(&b, &biased, sizeof b);
  std::memcpy(&z, &two52, sizeof z);
  const std::uint64_t bits = (b - z) << 52;
  double r;
  std::memcpy(&r, &bits, sizeof r);
  return r;
}

}  // namespace

OMPL_DEFORM_CLONES
void FastMath::expArray(const double* in, double* out, int n, double scale) {
  // Branch-free; rounding to an integer by adding and subtracting 1.5 2^52. 2^k is applied
  // as 2^h 2^(k - h), h = k / 2 rounded, so that results down to the subnormals are right.
  for (int i = 0; i < n; ++i) {
    const double x = std::min(std::max(in[i], -746.0), 709.75);
    const double k = (x * kLog2e + kRound) - kRound;
    const double r = (x - k * kLn2Hi) - k * kLn2Lo;
    double p = kInvFactorial[11];
    for (int m = 10; m >= 0; --m) p = kInvFactorial[m] + r * p;
    p = 1.0 + r * (1.0 + r * p);
    const double h = (k * 0.5 + kRound) - kRound;
    out[i] = scale * (p * pow2(h)) * pow2(k - h);
  }
}

namespace {

/* gramLower with the coordinates of all rows transposed into \p t (t[c * n + i] = p_i[c]),
   so that a column of K is a vector loop over rows; Q > 0 fixes q at compile time. */
template <int Q>
inline void gramLowerTransposed(const double* p, int n, int qDyn, double* t, double* k, int ldk) {
  const int q = Q > 0 ? Q : qDyn;
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < q; ++c) t[c * n + i] = p[i * q + c];
  for (int j = 0; j < n; ++j) {
    double* col = k + static_cast<long>(j) * ldk;
    const double* pj = p + static_cast<long>(j) * q;
    for (int i = j; i < n; ++i) {
      double s = 0;
      for (int c = 0; c < q; ++c) s += t[c * n + i] * pj[c];
      col[i] = s;
    }
  }
}

}  // namespace

OMPL_DEFORM_CLONES
void FastMath::gramLower(const double* p, int n, int q, double* k, int ldk) {
  // Hand-written, faster than Eigen's general product at these sizes (docs/performance.md):
  // vectorised over rows with q fixed.
  constexpr int kStack = 2048;
  double stack[kStack];
  std::vector<double> heap;
  double* t = stack;
  if (static_cast<long>(n) * q > kStack) {
    heap.resize(static_cast<size_t>(n) * q);
    t = heap.data();
  }
  switch (q) {
    case 5:
      gramLowerTransposed<5>(p, n, q, t, k, ldk);
      break;
    case 6:
      gramLowerTransposed<6>(p, n, q, t, k, ldk);
      break;
    case 7:
      gramLowerTransposed<7>(p, n, q, t, k, ldk);
      break;
    case 8:
      gramLowerTransposed<8>(p, n, q, t, k, ldk);
      break;
    default:
      gramLowerTransposed<-1>(p, n, q, t, k, ldk);
  }
}

OMPL_DEFORM_CLONES
bool FastMath::choleskyInPlace(double* a, int n, int lda, int extraRows) {
  // Left-looking, column by column; each column's rows in blocks of 16, 4 and 1. Rows below
  // the n x n block take the same updates, which is the forward solve of those rows.
  const int rows = n + extraRows;
  for (int j = 0; j < n; ++j) {
    int i = j;
    for (; i + 16 <= rows; i += 16) updateRows<16>(a, lda, j, i);
    for (; i + 4 <= rows; i += 4) updateRows<4>(a, lda, j, i);
    for (; i < rows; ++i) updateRows<1>(a, lda, j, i);
    double* cj = a + static_cast<long>(j) * lda;
    const double d = cj[j];
    if (!(d > 0.0) || !std::isfinite(d)) return false;
    const double s = std::sqrt(d), inv = 1.0 / s;
    cj[j] = s;
    for (int r = j + 1; r < rows; ++r) cj[r] *= inv;
  }
  return true;
}

}  // namespace ompl_deform::gp
