// Dynamics: damped settling to the static solution, long-run stability of stiff materials,
// kinematic targets and frictionless contact planes.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include "FemTestUtil.h"

#include "ompl_deform/fem/DynamicSimulator.h"
#include "ompl_deform/fem/FemError.h"

namespace ompl_deform::fem {
namespace {

struct Beam {
  TetMeshConstPtr mesh = test::bar(1.0, 0.1, 0.1, {10, 1, 1});
  std::vector<int> root = test::nodesOnPlane(*mesh, 0, 0.0);
};

Material dampedFoam() {
  Material m = test::material(5e5, 0.3, 100);
  m.massDamping = 20.0;
  m.stiffnessDamping = 1e-3;
  return m;
}

void expectSettlesToStatic(Integrator integrator, double dt, int steps) {
  Beam b;
  auto model = std::make_shared<FemModel>(b.mesh, dampedFoam(), Formulation::Corotational);
  const Eigen::Vector3d gravity(0, 0, -9.81);
  StaticSolver stat(model);
  stat.fixNodes(b.root);
  stat.setGravity(gravity);
  const auto ref = stat.solve();
  DynamicSettings s;
  s.timeStep = dt;
  s.integrator = integrator;
  s.gravity = gravity;
  s.solverTolerance = 1e-10;
  DynamicSimulator sim(model, s);
  sim.fixNodes(b.root);
  for (int i = 0; i < steps; ++i) sim.step();
  const double sag = ref.displacement.cwiseAbs().maxCoeff();
  ASSERT_GT(sag, 1e-3) << "the beam must bend visibly";
  EXPECT_LT((sim.displacement() - ref.displacement).cwiseAbs().maxCoeff(), 0.01 * sag);
  EXPECT_NEAR(sim.elasticEnergy(), ref.energy, 0.02 * ref.energy);
}

TEST(Dynamics, ReleasedBeamSettlesToStaticSagBackwardEuler) {
  expectSettlesToStatic(Integrator::BackwardEuler, 2e-3, 2000);
}

TEST(Dynamics, ReleasedBeamSettlesToStaticSagVerlet) {
  expectSettlesToStatic(Integrator::Verlet, 2e-4, 20000);
}

TEST(Dynamics, StiffMaterialTenThousandImplicitStepsStayBounded) {
  Beam b;
  Material steel = test::material(2e11, 0.3, 7800);
  auto model = std::make_shared<FemModel>(b.mesh, steel, Formulation::Corotational);
  DynamicSettings s;
  s.timeStep = 1e-2;  // orders of magnitude above the explicit limit (~1e-6 s)
  DynamicSimulator sim(model, s);
  sim.fixNodes(b.root);
  // Start from a bent, moving state: kinematically drag the tip for a few steps.
  const auto tip = test::nodesOnPlane(*b.mesh, 0, 1.0);
  for (int k = 0; k < 5; ++k) {
    for (int v : tip)
      sim.setKinematicTarget(v, b.mesh->nodes()[v] + Eigen::Vector3d(0, 0, 0.002 * (k + 1)));
    sim.step();
  }
  double energy = sim.elasticEnergy() + sim.kineticEnergy();
  ASSERT_GT(energy, 0);
  const double start = energy;
  for (int i = 0; i < 10000; ++i) {
    sim.step();
    ASSERT_TRUE(sim.positions().allFinite()) << "step " << i;
    const double e = sim.elasticEnergy() + sim.kineticEnergy();
    ASSERT_LE(e, energy * (1 + 1e-6) + 1e-12 * start) << "energy grew at step " << i;
    energy = e;
  }
  EXPECT_LT(energy, start);
}

TEST(Dynamics, KinematicTargetIsReachedExactly) {
  Beam b;
  auto model = std::make_shared<FemModel>(b.mesh, dampedFoam());
  for (Integrator integ : {Integrator::BackwardEuler, Integrator::Verlet}) {
    DynamicSettings s;
    s.integrator = integ;
    s.timeStep = integ == Integrator::Verlet ? 1e-5 : 1e-3;
    DynamicSimulator sim(model, s);
    sim.fixNodes(b.root);
    const int v = test::nodesOnPlane(*b.mesh, 0, 1.0).front();
    const Eigen::Vector3d target = b.mesh->nodes()[v] + Eigen::Vector3d(0, 0.001, 0);
    sim.setKinematicTarget(v, target);
    sim.step();
    EXPECT_LT((sim.positions().segment<3>(3 * v) - target).norm(), 1e-12);
    for (int r : b.root)
      EXPECT_LT((sim.positions().segment<3>(3 * r) - b.mesh->nodes()[r]).norm(), 1e-15);
  }
}

TEST(Dynamics, StepsFromRestWithoutLoadsLeaveTheStateExactlyAtRest) {
  // step() skips these; the integrators themselves would give the same state (zero forces).
  Beam b;
  auto model = std::make_shared<FemModel>(b.mesh, dampedFoam());
  DynamicSimulator sim(model);
  sim.fixNodes(b.root);
  for (int k = 0; k < 5; ++k) sim.step();
  EXPECT_EQ(sim.positions(), model->restPositions());
  EXPECT_EQ(sim.velocities(), Eigen::VectorXd::Zero(sim.velocities().size()));
  EXPECT_DOUBLE_EQ(sim.time(), 5 * sim.settings().timeStep);
  EXPECT_EQ(sim.elasticEnergy(), 0.0);
  const int v = test::nodesOnPlane(*b.mesh, 0, 1.0).front();
  sim.setExternalForce(v, Eigen::Vector3d(0, 0, -1));
  sim.step();
  EXPECT_GT(sim.elasticEnergy(), 0.0);
  // Back at rest through setState: skipped again, no factorisation needed.
  DynamicSimulator rest(model);
  rest.setState(model->restPositions());
  rest.step();
  EXPECT_EQ(rest.factorisations(), 0);
}

TEST(Dynamics, UpdateElasticEnergyKeepsTheSameTrajectory) {
  Beam b;
  auto model = std::make_shared<FemModel>(b.mesh, dampedFoam());
  DynamicSimulator plain(model), reusing(model);
  const int v = test::nodesOnPlane(*b.mesh, 0, 1.0).front();
  for (DynamicSimulator* s : {&plain, &reusing}) s->fixNodes(b.root);
  for (int k = 1; k <= 20; ++k) {
    const Eigen::Vector3d target = b.mesh->nodes()[v] + Eigen::Vector3d(0, 0, -0.002 * k);
    for (DynamicSimulator* s : {&plain, &reusing}) {
      s->setKinematicTarget(v, target);
      s->step();
    }
    if (k % 3 == 0) {
      EXPECT_EQ(reusing.updateElasticEnergy(), plain.elasticEnergy());
    }
  }
  EXPECT_EQ(reusing.positions(), plain.positions());
  EXPECT_GT(plain.elasticEnergy(), 0.0);
}

}  // namespace
}  // namespace ompl_deform::fem

namespace ompl_deform::fem {
namespace {

TEST(Dynamics, LaggedCholeskyAndJacobiPreconditionersAgree) {
  Beam b;
  auto model = std::make_shared<FemModel>(b.mesh, dampedFoam());
  Eigen::VectorXd result[2];
  for (int k = 0; k < 2; ++k) {
    DynamicSettings s;
    s.timeStep = 2e-3;
    s.gravity = {0, 0, -9.81};
    s.solverTolerance = 1e-12;
    s.maxSolverIterations = 2000;
    s.laggedCholesky = k == 0;
    DynamicSimulator sim(model, s);
    sim.fixNodes(b.root);
    for (int i = 0; i < 300; ++i) sim.step();
    if (k == 0) {
      EXPECT_GE(sim.factorisations(), 1);
    }
    result[k] = sim.displacement();
  }
  EXPECT_GT(result[1].norm(), 1e-3);
  EXPECT_LT((result[0] - result[1]).norm(), 1e-8 * result[1].norm());
}

// A block on a frictionless floor under tilted gravity: the contact planes push only along
// their normal, so the block's mass-weighted mean displacement along the floor follows the
// free fall exactly (both integrators, from rest: x_N = h^2 g_x N (N + 1) / 2) while the
// bottom stays on the floor. Run axis-aligned and with everything rotated by R (an oblique
// floor normal exercises the general rotated node basis).
TEST(Dynamics, ContactPlaneIsFrictionless) {
  const TetMeshConstPtr box = test::bar(0.2, 0.2, 0.1, {2, 2, 1});
  const std::vector<int> bottom = test::nodesOnPlane(*box, 2, -0.05);
  ASSERT_EQ(bottom.size(), 9u);
  Material mat = test::material(5e5, 0.3, 100);
  mat.massDamping = 0;
  mat.stiffnessDamping = 1e-3;
  const Eigen::Vector3d g(2.0, 0, -9.81);
  for (const Eigen::Matrix3d& R :
       {Eigen::Matrix3d(Eigen::Matrix3d::Identity()),
        Eigen::Matrix3d(Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 2, 3).normalized()))}) {
    std::vector<Eigen::Vector3d> nodes;
    for (const auto& x : box->nodes()) nodes.push_back(R * x);
    const auto mesh = std::make_shared<TetMesh>(nodes, box->tets());
    auto model = std::make_shared<FemModel>(mesh, mat);
    const Eigen::Vector3d normal = R * Eigen::Vector3d::UnitZ();
    for (Integrator integ : {Integrator::BackwardEuler, Integrator::Verlet}) {
      DynamicSettings s;
      s.integrator = integ;
      s.timeStep = integ == Integrator::Verlet ? 1e-4 : 1e-3;
      s.gravity = R * g;
      s.solverTolerance = 1e-12;
      s.maxSolverIterations = 1000;
      const int steps = integ == Integrator::Verlet ? 2000 : 200;
      DynamicSimulator sim(model, s);
      double worst = 0;  // distance of a bottom node from the floor
      for (int k = 0; k < steps; ++k) {
        for (int i : bottom) sim.setContactPlane(i, nodes[i], normal);
        sim.step();
        for (int i : bottom)
          worst =
              std::max(worst, std::abs((sim.positions().segment<3>(3 * i) - nodes[i]).dot(normal)));
      }
      const Eigen::VectorXd& m = model->lumpedMass();
      const Eigen::VectorXd u = sim.displacement();
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      double mass = 0;
      for (int i = 0; i < mesh->numNodes(); ++i) {
        mean += m[3 * i] * u.segment<3>(3 * i);
        mass += m[3 * i];
      }
      const Eigen::Vector3d local = R.transpose() * mean / mass;
      const double h = s.timeStep, expected = h * h * g.x() * steps * (steps + 1) / 2;
      EXPECT_GT(expected, 0.039);
      EXPECT_NEAR(local.x(), expected, 1e-6 * expected) << static_cast<int>(integ);
      EXPECT_NEAR(local.y(), 0.0, 1e-9) << static_cast<int>(integ);
      // The floor carries the block: without it the bottom would fall 0.2 m.
      EXPECT_LT(worst, 1e-4) << static_cast<int>(integ);
    }
  }
}

TEST(Dynamics, ContactPlaneRejectsBadInput) {
  Beam b;
  auto model = std::make_shared<FemModel>(b.mesh, dampedFoam());
  DynamicSimulator sim(model);
  EXPECT_THROW(sim.setContactPlane(0, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 2)), FemError);
  EXPECT_THROW(sim.setContactPlane(0, Eigen::Vector3d::Constant(NAN), Eigen::Vector3d::UnitZ()),
               FemError);
  EXPECT_THROW(sim.setContactPlane(-1, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()),
               FemError);
}

}  // namespace
}  // namespace ompl_deform::fem
