// Verlet's stability limit: estimated from the highest eigenvalue before the first step.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <complex>
#include <random>

#include "FemTestUtil.h"
#include "ompl_deform/fem/DynamicSimulator.h"
#include "ompl_deform/fem/FemError.h"

namespace ompl_deform::fem {
namespace {

struct System {
  std::shared_ptr<FemModel> model;
  Eigen::MatrixXd K;
  double omegaMax = 0;  // exact, from a dense eigen decomposition
};

System makeSystem(const Material& m) {
  System s;
  s.model = std::make_shared<FemModel>(test::bar(1.0, 0.1, 0.1, {6, 1, 1}), m);
  FemModel::SparseMatrix K = s.model->stiffnessPattern();
  s.model->assembleStiffness(s.model->identityRotations(), K);
  s.K = Eigen::MatrixXd(K);
  const Eigen::VectorXd w = s.model->lumpedMass().cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd A = w.asDiagonal() * s.K * w.asDiagonal();
  s.omegaMax =
      std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A).eigenvalues().maxCoeff());
  return s;
}

DynamicSettings verlet(double dt) {
  DynamicSettings d;
  d.integrator = Integrator::Verlet;
  d.timeStep = dt;
  return d;
}

Eigen::VectorXd perturbation(int n, double scale) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

TEST(VerletStability, StableStepMatchesTheExactHighestEigenvalue) {
  const System s = makeSystem(test::material(5e5, 0.3, 100));
  const DynamicSimulator sim(s.model, verlet(1e-7));
  const double exact = 2 / s.omegaMax;
  EXPECT_GE(sim.stableTimeStep(), exact * (1 - 1e-9));  // power iteration converges from below
  EXPECT_LT(sim.stableTimeStep(), 1.02 * exact);
  DynamicSettings be;
  EXPECT_EQ(DynamicSimulator(s.model, be).stableTimeStep(), 0.0);
}

TEST(VerletStability, DampingShrinksTheLimitAsTheCharacteristicRootsSay) {
  Material m = test::material(5e5, 0.3, 100);
  m.massDamping = 5;
  m.stiffnessDamping = 2e-5;
  const System s = makeSystem(m);
  const double h = DynamicSimulator(s.model, verlet(1e-7)).stableTimeStep();
  // Highest mode under Verlet with backward-difference damping c = a + b w^2:
  // z^2 - (2 - h^2 w^2 - h c) z + (1 - h c) = 0; stable iff both roots have |z| <= 1.
  auto spectralRadius = [&](double dt) {
    const double w2 = s.omegaMax * s.omegaMax, c = m.massDamping + m.stiffnessDamping * w2;
    const double p = 2 - dt * dt * w2 - dt * c, q = 1 - dt * c;
    const std::complex<double> root = std::sqrt(std::complex<double>(p * p - 4 * q));
    return std::max(std::abs((p + root) / 2.0), std::abs((p - root) / 2.0));
  };
  EXPECT_LE(spectralRadius(0.99 * h), 1.0);
  EXPECT_GT(spectralRadius(1.03 * h), 1.0);
  EXPECT_LT(h, 2 / s.omegaMax);
}

TEST(VerletStability, ShortRunAboveTheLimitIsRefusedBeforeItExplodes) {
  const System s = makeSystem(test::material(5e5, 0.3, 100));
  const double limit = 2 / s.omegaMax, dt = 1.2 * limit;
  // Independent: the undamped Verlet recurrence with the same K and M grows by orders of
  // magnitude within 100 steps at this step.
  const Eigen::VectorXd minv = s.model->lumpedMass().cwiseInverse();
  Eigen::VectorXd u = perturbation(s.K.rows(), 1e-6), uPrev = u;
  for (int i = 0; i < 100; ++i) {
    const Eigen::VectorXd next = 2 * u - uPrev - dt * dt * minv.cwiseProduct(s.K * u);
    uPrev = u;
    u = next;
  }
  EXPECT_GT(u.cwiseAbs().maxCoeff(), 1e3);
  try {
    DynamicSimulator sim(s.model, verlet(dt));
    FAIL() << "a Verlet step above the stability limit was accepted";
  } catch (const FemError& e) {
    EXPECT_NE(std::string(e.what()).find("exceeds the Verlet stability limit"), std::string::npos)
        << e.what();
  }
}

TEST(VerletStability, RunJustBelowTheLimitStaysBounded) {
  const System s = makeSystem(test::material(5e5, 0.3, 100));
  DynamicSimulator sim(s.model, verlet(0.95 * 2 / s.omegaMax));
  const Eigen::VectorXd u0 = perturbation(s.K.rows(), 1e-6);
  sim.setState(s.model->restPositions() + u0);
  for (int i = 0; i < 5000; ++i) sim.step();
  EXPECT_LT(sim.displacement().cwiseAbs().maxCoeff(), 100 * u0.cwiseAbs().maxCoeff());
}

}  // namespace
}  // namespace ompl_deform::fem
