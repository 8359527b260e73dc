#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "ompl_deform/gp/CostModel.h"
#include "ompl_deform/gp/NeuralNetworkKernel.h"
#include "ompl_deform/gp/SeArdKernel.h"
#include "ompl_deform/gp/TrajectoryFeatures.h"
#include "ompl_deform/gp/TrajectorySeKernel.h"

using namespace ompl_deform::gp;

namespace {

Eigen::MatrixXd randomFeatures(int n, int dim, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  Eigen::MatrixXd raw(n, TrajectoryFeatures::inputDim(dim));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < raw.cols(); ++j) raw(i, j) = 2 * u(rng);
  return TrajectoryFeatures::embed(raw, dim);
}

std::vector<KernelPtr> allKernels(int dim) {
  return {makeKernel("se", dim), makeKernel("se_geodesic", dim), makeKernel("se_ard", dim),
          makeKernel("nn", dim)};
}

void randomise(Kernel& k, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.7, 0.7);
  Eigen::VectorXd p(k.numParams());
  for (int i = 0; i < p.size(); ++i) p[i] = u(rng);
  k.setLogParams(p);
}

}  // namespace

TEST(Kernel, GradientTraceMatchesFiniteDifferences) {
  for (int dim : {2, 3}) {
    const Eigen::MatrixXd x = randomFeatures(12, dim, 3 + dim);
    std::mt19937 rng(5);
    std::normal_distribution<double> nd;
    Eigen::MatrixXd w(12, 12);
    for (int i = 0; i < 12; ++i)
      for (int j = 0; j < 12; ++j) w(i, j) = nd(rng);
    w = (w + w.transpose()).eval();
    for (const auto& k : allKernels(dim)) {
      randomise(*k, 11);
      const Eigen::VectorXd g = k->gradientTrace(x, w);
      const Eigen::VectorXd p0 = k->logParams();
      for (int i = 0; i < k->numParams(); ++i) {
        const double h = 1e-6;
        Eigen::VectorXd p = p0;
        p[i] += h;
        k->setLogParams(p);
        const double fp = (w.array() * k->gram(x).array()).sum();
        p[i] -= 2 * h;
        k->setLogParams(p);
        const double fm = (w.array() * k->gram(x).array()).sum();
        k->setLogParams(p0);
        const double fd = (fp - fm) / (2 * h);
        EXPECT_NEAR(g[i], fd, 1e-6 * (1 + std::abs(fd)))
            << k->name() << " dim " << dim << " param " << k->paramNames()[i];
      }
    }
  }
}

TEST(Kernel, MatricesArePositiveSemiDefinite) {
  for (int dim : {2, 3})
    for (const auto& name : {"se", "se_ard", "nn"}) {
      KernelPtr k = makeKernel(name, dim);
      for (unsigned s = 0; s < 5; ++s) {
        randomise(*k, 100 + s);
        const Eigen::MatrixXd kk = k->gram(randomFeatures(60, dim, s));
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(kk);
        const double scale = kk.diagonal().maxCoeff();
        EXPECT_GE(es.eigenvalues().minCoeff(), -1e-9 * scale) << name << " dim " << dim;
        EXPECT_TRUE(kk.isApprox(kk.transpose()));
      }
    }
}

TEST(Kernel, TrajectorySeIsChordalSquaredExponential) {
  // Independent formula: sf^2 exp(-|us-us'|^2/2ls^2 - |ue-ue'|^2/2le^2 - (l-l')^2/2ll^2).
  TrajectorySeKernel k(3);
  Eigen::VectorXd p(4);
  p << std::log(0.7), std::log(1.3), std::log(0.4), std::log(2.0);
  k.setLogParams(p);
  const Eigen::MatrixXd x = randomFeatures(2, 3, 9);
  const Eigen::VectorXd a = x.row(0), b = x.row(1);
  const double ds = (a.head(3) - b.head(3)).squaredNorm(),
               de = (a.segment(3, 3) - b.segment(3, 3)).squaredNorm();
  const double dl = (a[6] - b[6]) * (a[6] - b[6]);
  const double want = 4.0 * std::exp(-ds / (2 * 0.49) - de / (2 * 1.69) - dl / (2 * 0.16));
  EXPECT_NEAR(k.eval(a, b), want, 1e-12);
}

TEST(Kernel, GeodesicUsesGreatCircleAngle) {
  TrajectorySeKernel k(2, true);
  Eigen::VectorXd p = Eigen::VectorXd::Zero(4);
  k.setLogParams(p);
  Eigen::MatrixXd raw(2, 3);
  raw << 0.0, 0.0, 1.0, 2.0, 0.0, 1.0;  // start angles 2 rad apart, same end and length
  const Eigen::MatrixXd f = TrajectoryFeatures::embed(raw, 2);
  EXPECT_NEAR(k.eval(f.row(0), f.row(1)), std::exp(-0.5 * 4.0), 1e-12);
}

TEST(Kernel, NeuralNetworkMatchesEquation510) {
  NeuralNetworkKernel k(5);
  Eigen::VectorXd p(7);
  p << 0.1, -0.2, 0.3, 0.0, 0.5, std::log(0.8), std::log(1.5);
  k.setLogParams(p);
  const Eigen::MatrixXd x = randomFeatures(2, 2, 4);
  const Eigen::VectorXd a = x.row(0), b = x.row(1);
  Eigen::VectorXd s(5);
  for (int j = 0; j < 5; ++j) s[j] = std::exp(-2 * p[j]);
  auto q = [&](const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
    return (u.array() * s.array() * v.array()).sum();
  };
  const double beta = 0.8;
  const double want = 2.25 * std::asin((beta + 2 * q(a, b)) / std::sqrt((1 + beta + 2 * q(a, a)) *
                                                                        (1 + beta + 2 * q(b, b))));
  EXPECT_NEAR(k.eval(a, b), want, 1e-12);
}

TEST(Kernel, JsonRoundTrip) {
  for (const auto& k : allKernels(3)) {
    randomise(*k, 3);
    const KernelPtr r = Kernel::fromJson(k->toJson());
    EXPECT_EQ(r->name(), k->name());
    EXPECT_TRUE(r->logParams().isApprox(k->logParams()));
    const Eigen::MatrixXd x = randomFeatures(5, 3, 1);
    EXPECT_TRUE(r->gram(x).isApprox(k->gram(x), 1e-14));
  }
  EXPECT_THROW(Kernel::fromJson(nlohmann::json{{"name", "rbf"}}), std::runtime_error);
}
