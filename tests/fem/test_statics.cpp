// Static FEM against analytic truths: patch test, uniaxial bar, cantilever, energy balance.
#include <gtest/gtest.h>

#include "FemTestUtil.h"

namespace ompl_deform::fem {
namespace {
using test::bar;
using test::material;
using test::nodesOnPlane;

class PatchTest : public ::testing::TestWithParam<Formulation> {};

TEST_P(PatchTest, AffineBoundaryDisplacementIsReproducedInside) {
  auto mesh = std::make_shared<TetMesh>(BoxMesher::mesh({1, 0.8, 0.6}, {4, 3, 3}));
  auto model = std::make_shared<FemModel>(mesh, material(1e5, 0.3), GetParam());
  Eigen::Matrix3d A;
  A << 0.010, 0.002, -0.001, 0.003, -0.004, 0.002, 0.001, 0.000, 0.005;
  const Eigen::Vector3d c(0.01, -0.02, 0.005);
  StaticSolver solver(model);
  for (int v : mesh->surfaceNodes()) solver.prescribeDisplacement(v, A * mesh->nodes()[v] + c);
  ASSERT_LT(mesh->surfaceNodes().size(), static_cast<size_t>(mesh->numNodes()));
  const auto result = solver.solve();
  double maxErr = 0;
  for (int i = 0; i < mesh->numNodes(); ++i)
    maxErr = std::max(maxErr,
                      (result.displacement.segment<3>(3 * i) - (A * mesh->nodes()[i] + c)).norm());
  EXPECT_LT(maxErr, 1e-10);
}

INSTANTIATE_TEST_SUITE_P(Formulations, PatchTest,
                         ::testing::Values(Formulation::Linear, Formulation::Corotational));

class UniaxialBar : public ::testing::TestWithParam<double> {};

TEST_P(UniaxialBar, AxialAndLateralStrainMatchHooke) {
  const double nu = GetParam(), E = 2e6, L = 1.0, w = 0.2, h = 0.1, F = 50.0;
  auto mesh = bar(L, w, h, {10, 4, 2});
  auto model = std::make_shared<FemModel>(mesh, material(E, nu), Formulation::Linear);
  StaticSolver solver(model);
  // Remove rigid modes only: u_x = 0 on x = 0, one corner pinned, one more node held in z.
  for (int v : nodesOnPlane(*mesh, 0, 0.0)) solver.prescribeComponent(v, 0, 0.0);
  int pin = -1, roll = -1;
  for (int v : nodesOnPlane(*mesh, 0, 0.0)) {
    const auto& p = mesh->nodes()[v];
    if (std::abs(p.y() + w / 2) < 1e-9 && std::abs(p.z() + h / 2) < 1e-9) pin = v;
    if (std::abs(p.y() - w / 2) < 1e-9 && std::abs(p.z() + h / 2) < 1e-9) roll = v;
  }
  ASSERT_GE(pin, 0);
  ASSERT_GE(roll, 0);
  solver.prescribeComponent(pin, 1, 0.0);
  solver.prescribeComponent(pin, 2, 0.0);
  solver.prescribeComponent(roll, 2, 0.0);
  test::applyLoad(solver, test::faceLoad(*mesh, 0, L, {F, 0, 0}));
  const auto r = solver.solve();
  const double strain = F / (E * w * h);
  // Measure strains from the displacement of the far corner relative to the pinned one.
  int far = -1;
  for (int v = 0; v < mesh->numNodes(); ++v) {
    const auto& p = mesh->nodes()[v];
    if (std::abs(p.x() - L) < 1e-9 && std::abs(p.y() - w / 2) < 1e-9 &&
        std::abs(p.z() - h / 2) < 1e-9)
      far = v;
  }
  ASSERT_GE(far, 0);
  const Eigen::Vector3d du =
      r.displacement.segment<3>(3 * far) - r.displacement.segment<3>(3 * pin);
  EXPECT_NEAR(du.x() / L, strain, 0.01 * strain);
  const double lateral = -nu * strain;
  EXPECT_NEAR(du.y() / w, lateral, 0.01 * strain);
  EXPECT_NEAR(du.z() / h, lateral, 0.01 * strain);
}

INSTANTIATE_TEST_SUITE_P(PoissonRatios, UniaxialBar, ::testing::Values(0.0, 0.3, 0.45));

double cantileverTip(int refine, Formulation f, double P) {
  const double L = 10, E = 1e6;
  auto mesh = bar(L, 1, 1, {10 * refine, refine, refine});
  auto model = std::make_shared<FemModel>(mesh, material(E, 0.0), f);
  StaticSolver solver(model);
  solver.fixNodes(nodesOnPlane(*mesh, 0, 0.0));
  test::applyLoad(solver, test::faceLoad(*mesh, 0, L, {0, 0, -P}));
  const auto r = solver.solve();
  double sum = 0;
  auto tip = nodesOnPlane(*mesh, 0, L);
  for (int v : tip) sum += r.displacement[3 * v + 2];
  return -sum / tip.size();
}

TEST(Cantilever, TipDeflectionConvergesToBeamTheory) {
  const double L = 10, E = 1e6, I = 1.0 / 12, P = 1.0;
  const double exact = P * L * L * L / (3 * E * I);
  double prevErr = 1e9;
  for (int refine : {1, 2, 4, 6}) {
    const double err = std::abs(cantileverTip(refine, Formulation::Linear, P) - exact) / exact;
    EXPECT_LT(err, prevErr) << "refinement " << refine;
    prevErr = err;
  }
  EXPECT_LT(prevErr, 0.10);
}

TEST(Cantilever, CorotationalMatchesLinearForSmallLoads) {
  const double lin = cantileverTip(2, Formulation::Linear, 0.01);
  const double cor = cantileverTip(2, Formulation::Corotational, 0.01);
  EXPECT_NEAR(cor, lin, 1e-3 * lin);
}

TEST(Energy, ElasticEnergyEqualsHalfTheWorkOfTheLoads) {
  auto mesh = bar(2, 0.4, 0.3, {8, 2, 2});
  auto model = std::make_shared<FemModel>(mesh, material(1e5, 0.3), Formulation::Linear);
  StaticSolver solver(model);
  solver.fixNodes(nodesOnPlane(*mesh, 0, 0.0));
  test::applyLoad(solver, test::faceLoad(*mesh, 0, 2.0, {1.0, 2.0, -3.0}));
  const auto r = solver.solve();
  // Clapeyron: Lambda = 0.5 Q^T K Q = 0.5 f . Q at equilibrium.
  EXPECT_GT(r.energy, 0);
  EXPECT_NEAR(r.energy, 0.5 * r.externalWork, 1e-9 * r.energy);
  // And Lambda equals 0.5 Q^T K Q from the assembled global matrix (second computation).
  FemModel::SparseMatrix K = model->stiffnessPattern();
  model->assembleStiffness(model->identityRotations(), K);
  EXPECT_NEAR(0.5 * r.displacement.dot(K * r.displacement), r.energy, 1e-9 * r.energy);
}

}  // namespace
}  // namespace ompl_deform::fem
