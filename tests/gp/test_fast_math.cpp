#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <random>
#include <vector>

#include "ompl_deform/gp/FastMath.h"

using namespace ompl_deform::gp;

TEST(FastMath, AsinMatchesStdAsin) {
  // Dense grid over [-1, 1], values near +-1 and +-0.5 (the branch switch), and clamping.
  std::vector<double> x;
  for (int i = -20000; i <= 20000; ++i) x.push_back(i / 20000.0);
  for (double e = 1e-16; e < 1e-1; e *= 3.1) {
    for (double c : {1.0, -1.0}) x.push_back(c * (1.0 - e));
    for (double c : {0.5, -0.5}) x.push_back(c + e), x.push_back(c - e);
  }
  x.push_back(1.0 + 1e-12);
  x.push_back(-1.0 - 1e-12);
  std::vector<double> y(x.size());
  FastMath::asinArray(x.data(), y.data(), static_cast<int>(x.size()), 2.0);
  for (size_t i = 0; i < x.size(); ++i) {
    const double t = 2.0 * std::asin(std::clamp(x[i], -1.0, 1.0));
    EXPECT_NEAR(y[i], t, 1e-15 * std::max(1.0, std::abs(t))) << x[i];  // a few ulp
  }
}

TEST(FastMath, CholeskyMatchesEigen) {
  std::mt19937 rng(3);
  std::normal_distribution<double> nd;
  for (int n : {1, 2, 7, 19, 33, 50, 64}) {
    Eigen::MatrixXd b(n, n + 3);
    for (int i = 0; i < b.size(); ++i) b.data()[i] = nd(rng);
    const Eigen::MatrixXd a = b * b.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
    Eigen::MatrixXd l = a;
    l.triangularView<Eigen::StrictlyUpper>().setConstant(7.0);  // must not be read
    ASSERT_TRUE(FastMath::choleskyInPlace(l.data(), n, n));
    const Eigen::MatrixXd lower = l.triangularView<Eigen::Lower>();
    EXPECT_LT((lower * lower.transpose() - a).norm(), 1e-12 * a.norm()) << n;
  }
  Eigen::MatrixXd indefinite(2, 2);
  indefinite << 1, 2, 2, 1;
  EXPECT_FALSE(FastMath::choleskyInPlace(indefinite.data(), 2, 2));
}

TEST(FastMath, GramLowerMatchesEigenProduct) {
  // The specialised widths (5 to 8), a generic one, and more rows than the stack buffer.
  std::mt19937 rng(4);
  std::normal_distribution<double> nd;
  for (int q : {1, 5, 6, 7, 8, 11}) {
    for (int n : {1, 3, 50, 300}) {
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> p(n, q);
      for (int i = 0; i < p.size(); ++i) p.data()[i] = nd(rng);
      const Eigen::MatrixXd truth = p * p.transpose();
      const int ldk = n + 2;
      Eigen::MatrixXd k = Eigen::MatrixXd::Constant(ldk, n, 7.0);
      FastMath::gramLower(p.data(), n, q, k.data(), ldk);
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i < ldk; ++i) {
          if (i >= j && i < n)
            EXPECT_NEAR(k(i, j), truth(i, j), 1e-14 * q) << q << " " << n;
          else
            EXPECT_EQ(k(i, j), 7.0) << "wrote outside the lower triangle";
        }
      }
    }
  }
}

TEST(FastMath, CholeskyExtraRowsAreForwardSolves) {
  // Rows appended below the matrix come out as (L^-1 b)^T, b from Eigen's triangular solve.
  std::mt19937 rng(5);
  std::normal_distribution<double> nd;
  for (int n : {1, 5, 50}) {
    for (int m : {1, 2, 3}) {
      Eigen::MatrixXd g(n, n + 2);
      for (int i = 0; i < g.size(); ++i) g.data()[i] = nd(rng);
      const Eigen::MatrixXd a = g * g.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
      Eigen::MatrixXd b(m, n);
      for (int i = 0; i < b.size(); ++i) b.data()[i] = nd(rng);
      Eigen::MatrixXd buf(n + m, n);
      buf.topRows(n) = a;
      buf.bottomRows(m) = b;
      ASSERT_TRUE(FastMath::choleskyInPlace(buf.data(), n, n + m, m));
      const Eigen::LLT<Eigen::MatrixXd> llt(a);
      const Eigen::MatrixXd truth = llt.matrixL().solve(b.transpose()).transpose();
      EXPECT_LT((buf.bottomRows(m) - truth).norm(), 1e-12 * (1 + truth.norm())) << n << " " << m;
      const Eigen::MatrixXd lower = buf.topRows(n).triangularView<Eigen::Lower>();
      const Eigen::MatrixXd eigenL = llt.matrixL();
      EXPECT_LT((lower - eigenL).norm(), 1e-12 * eigenL.norm());
    }
  }
}

TEST(FastMath, ExpMatchesStdExp) {
  // The whole range where exp is finite, with subnormal results, the clamps and +-0.
  std::vector<double> x;
  for (int i = 0; i <= 200000; ++i) x.push_back(-745.0 + 1454.7 * i / 200000.0);
  for (double v : {0.0, -0.0, 1e-300, -1e-300, 1e-10, -1e-10, -708.5, -744.9, -746.0, -800.0})
    x.push_back(v);
  std::vector<double> y(x.size());
  FastMath::expArray(x.data(), y.data(), static_cast<int>(x.size()), 0.25);
  for (size_t i = 0; i < x.size(); ++i) {
    const double t = 0.25 * std::exp(x[i]);
    // A few ulp where the result is normal; a few of the smallest subnormal below.
    EXPECT_NEAR(y[i], t, std::max(1e-15 * t, 2e-323)) << x[i];
  }
}
