// Corotational elements: invariance under rigid rotation, element matrices against theory.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "FemTestUtil.h"

namespace ompl_deform::fem {
namespace {

Eigen::VectorXd deformed(const FemModel& model, double amplitude) {
  // A smooth, clearly non-affine displacement field of the rest shape.
  Eigen::VectorXd x = model.restPositions();
  for (int i = 0; i < x.size() / 3; ++i) {
    const Eigen::Vector3d p = x.segment<3>(3 * i);
    x.segment<3>(3 * i) += amplitude * Eigen::Vector3d(std::sin(2 * p.y()), 0.5 * p.x() * p.x(),
                                                       std::cos(3 * p.x()) * p.z());
  }
  return x;
}

struct Measured {
  double energy;
  Eigen::VectorXd forces;
};

Measured measure(const FemModel& model, const Eigen::VectorXd& x) {
  RotationState rot = model.identityRotations();
  model.updateRotations(x, rot, 100);
  Measured m;
  m.energy = model.energy(x, rot);
  model.elasticForces(x, rot, m.forces);
  return m;
}

Eigen::VectorXd rigidlyMoved(const Eigen::VectorXd& x, const Eigen::Matrix3d& Q,
                             const Eigen::Vector3d& t) {
  Eigen::VectorXd y(x.size());
  for (int i = 0; i < x.size() / 3; ++i) y.segment<3>(3 * i) = Q * x.segment<3>(3 * i) + t;
  return y;
}

TEST(Corotation, EnergyAndForcesInvariantUnderRigidRotation) {
  auto mesh = test::bar(1, 0.3, 0.3, {5, 2, 2});
  const Eigen::Matrix3d Q =
      Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(0.3, -1.0, 2.0);
  FemModel corot(mesh, test::material(1e5, 0.3), Formulation::Corotational);
  const Eigen::VectorXd x = deformed(corot, 0.05);
  const Measured a = measure(corot, x), b = measure(corot, rigidlyMoved(x, Q, t));
  ASSERT_GT(a.energy, 0);
  EXPECT_NEAR(b.energy, a.energy, 1e-9 * a.energy);
  Eigen::VectorXd rotatedForces(a.forces.size());
  for (int i = 0; i < a.forces.size() / 3; ++i)
    rotatedForces.segment<3>(3 * i) = Q * a.forces.segment<3>(3 * i);
  EXPECT_LT((b.forces - rotatedForces).norm(), 1e-8 * a.forces.norm());

  FemModel linear(mesh, test::material(1e5, 0.3), Formulation::Linear);
  const Measured c = measure(linear, x), d = measure(linear, rigidlyMoved(x, Q, t));
  EXPECT_GT(std::abs(d.energy - c.energy), 0.5 * c.energy) << "linear elements see ghost forces";
}

TEST(Corotation, RigidMotionOfRestShapeHasZeroEnergy) {
  auto mesh = test::bar(1, 0.3, 0.3, {3, 2, 1});
  FemModel corot(mesh, test::material(1e5, 0.3), Formulation::Corotational);
  const Eigen::Matrix3d Q = Eigen::AngleAxisd(2.5, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Measured m = measure(corot, rigidlyMoved(corot.restPositions(), Q, {1, 2, 3}));
  EXPECT_LT(m.energy, 1e-18);
  EXPECT_LT(m.forces.norm(), 1e-8);
}

TEST(Corotation, PolarRotationMatchesSvd) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Matrix3d A;
    for (int k = 0; k < 9; ++k) A(k / 3, k % 3) = (k % 4 == 0 ? 1.0 : 0.0) + 0.3 * g(rng);
    if (A.determinant() <= 0.05) continue;
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Matrix3d Rsvd = svd.matrixU() * svd.matrixV().transpose();
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    extractRotation(A, q, 200);
    EXPECT_LT((q.toRotationMatrix() - Rsvd).norm(), 1e-8);
  }
}

TEST(Element, StiffnessIsSymmetricWithSixRigidModes) {
  auto mesh = test::bar(1, 1, 1, {1, 1, 1});
  FemModel model(mesh, test::material(1e5, 0.3));
  for (int e = 0; e < mesh->numTets(); ++e) {
    const auto& K = model.elementStiffness(e);
    EXPECT_LT((K - K.transpose()).norm(), 1e-9 * K.norm());
    Eigen::SelfAdjointEigenSolver<FemModel::Matrix12d> eig(K);
    int zero = 0;
    for (int k = 0; k < 12; ++k) {
      EXPECT_GT(eig.eigenvalues()[k], -1e-9 * K.norm());
      if (std::abs(eig.eigenvalues()[k]) < 1e-9 * K.norm()) ++zero;
    }
    EXPECT_EQ(zero, 6);
    // Strain matrix gives exactly the strain of an affine field u = G X.
    Eigen::Matrix3d G;
    G << 0.1, 0.2, 0.0, -0.1, 0.05, 0.3, 0.0, 0.1, -0.2;
    Eigen::Matrix<double, 12, 1> q;
    for (int a = 0; a < 4; ++a) q.segment<3>(3 * a) = G * mesh->nodes()[mesh->tets()[e][a]];
    Eigen::Matrix<double, 6, 1> eps = model.strainMatrix(e) * q, expect;
    expect << G(0, 0), G(1, 1), G(2, 2), G(1, 2) + G(2, 1), G(2, 0) + G(0, 2), G(0, 1) + G(1, 0);
    EXPECT_LT((eps - expect).norm(), 1e-12);
  }
}

}  // namespace
}  // namespace ompl_deform::fem
