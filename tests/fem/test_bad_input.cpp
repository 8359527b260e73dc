// Every rejected input gives the documented error naming the field, node or element.
#include <gtest/gtest.h>

#include <limits>

#include "FemTestUtil.h"
#include "ompl_deform/fem/BoxMesher.h"
#include "ompl_deform/fem/DynamicSimulator.h"
#include "ompl_deform/fem/FemError.h"

namespace ompl_deform::fem {
namespace {

std::vector<Eigen::Vector3d> unitTetNodes() { return {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}; }

void expectError(const std::function<void()>& f, const std::string& needle) {
  try {
    f();
    FAIL() << "expected FemError containing '" << needle << "'";
  } catch (const FemError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(BadInput, MeshChecks) {
  auto nodes = unitTetNodes();
  nodes[2].y() = std::numeric_limits<double>::quiet_NaN();
  expectError([&] { TetMesh(nodes, {{0, 1, 2, 3}}, true, "m.node"); }, "m.node: node 2");
  expectError([&] { TetMesh(unitTetNodes(), {{0, 1, 2, 7}}); }, "tet 0 references node 7");
  expectError([&] { TetMesh(unitTetNodes(), {{0, 1, 1, 3}}); }, "repeats node 1");
  auto flat = unitTetNodes();
  flat[3].z() = 0;
  expectError([&] { TetMesh(flat, {{0, 1, 2, 3}}); }, "tet 0 is degenerate");
  expectError([&] { TetMesh(unitTetNodes(), {{0, 2, 1, 3}}, false); }, "tet 0 is inverted");
  TetMesh fixed(unitTetNodes(), {{0, 2, 1, 3}}, true);
  EXPECT_EQ(fixed.flippedTets(), 1);
  EXPECT_GT(fixed.tetVolume(0), 0);
  EXPECT_EQ(fixed.surface().size(), 4u);
}

// Crashed fuzz/fuzz_fem_scene (ASan): 10^5 cells per axis overflowed the int cell count and asked
// for 2.4e16 bytes.
TEST(BadInput, BoxMesherRefusesMoreThanMaxCells) {
  expectError(
      [] {
        BoxMesher::mesh({1, 1, 1}, {100000, 100000, 100000});
      },
      "box mesher: 100000 x 100000 x 100000 cells, at most 1000000 in all");
  expectError([] { BoxMesher::mesh({1, 1, 1}, {1001, 1000, 1}); }, "at most 1000000 in all");
  EXPECT_EQ(BoxMesher::mesh({1, 1, 1}, {1000, 1, 1}).numTets(), 5000);
}

TEST(BadInput, MaterialChecks) {
  auto mesh = std::make_shared<TetMesh>(unitTetNodes(), std::vector<Tet>{{0, 1, 2, 3}});
  expectError([&] { FemModel(mesh, test::material(0, 0.3)); }, "youngs_modulus = 0");
  expectError([&] { FemModel(mesh, test::material(-5, 0.3)); }, "youngs_modulus");
  expectError([&] { FemModel(mesh, test::material(1e4, 0.5)); }, "poisson_ratio = 0.5");
  expectError([&] { FemModel(mesh, test::material(1e4, -0.1)); }, "poisson_ratio");
  expectError([&] { FemModel(mesh, test::material(1e4, 0.3, 0)); }, "density");
  expectError([] { modulusToPascal(1, "psi", "material.E"); }, "material.E: unknown unit 'psi'");
  EXPECT_DOUBLE_EQ(modulusToPascal(148.9, "N/dm^2", "E"), 14890.0);
}

TEST(BadInput, UnconstrainedAndSingularStaticProblems) {
  auto mesh = test::bar(1, 0.2, 0.2, {3, 1, 1});
  auto model = std::make_shared<FemModel>(mesh, test::material(1e5, 0.3), Formulation::Linear);
  StaticSolver free(model);
  free.addLoad(0, {0, 0, 1});
  expectError([&] { free.solve(); }, "unconstrained");
  StaticSolver onePin(model);
  onePin.fixNodes({0});
  onePin.addLoad(5, {0, 0, 1});
  expectError([&] { onePin.solve(); }, "singular");
  expectError([&] { onePin.addLoad(9999, {0, 0, 1}); }, "node 9999");
  // The corotational singular problem is caught by the projected tangent too.
  auto corot = std::make_shared<FemModel>(mesh, test::material(1e5, 0.3));
  StaticSolver corotPin(corot);
  corotPin.fixNodes({0});
  corotPin.addLoad(5, {0, 0, 1});
  expectError([&] { corotPin.solve(); }, "singular");
}

TEST(BadInput, StaticIterationLimitAndTolerance) {
  auto mesh = test::bar(1, 0.1, 0.1, {10, 1, 1});
  auto model = std::make_shared<FemModel>(mesh, test::material(1e6, 0.0));
  StaticSolver solver(model);
  solver.fixNodes(test::nodesOnPlane(*mesh, 0, 0.0));
  // P L^2 / EI = 10: far beyond one Newton step from the straight beam.
  for (int v : test::nodesOnPlane(*mesh, 0, 1.0))
    solver.addLoad(v, {0, 0, -10 * 1e6 * 1e-4 / 12 / 4});
  expectError([&] { solver.solve(3); }, "did not converge in 3 iterations");
  expectError([&] { solver.solve(0); }, "maxIterations");
  expectError([&] { solver.solve(10, 0.0); }, "tolerance");
  // A loose tolerance stops earlier, at a residual below it.
  const auto tight = solver.solve(), loose = solver.solve(200, 1e-3);
  EXPECT_LT(tight.relativeResidual, 1e-9);
  EXPECT_LE(loose.relativeResidual, 1e-3);
  EXPECT_LT(loose.iterations, tight.iterations);
}

TEST(BadInput, DynamicChecks) {
  auto mesh = test::bar(1, 0.2, 0.2, {3, 1, 1});
  auto model = std::make_shared<FemModel>(mesh, test::material(1e5, 0.3));
  DynamicSettings s;
  s.timeStep = 0;
  expectError([&] { DynamicSimulator(model, s); }, "time_step");
  DynamicSimulator sim(model);
  expectError([&] { sim.fixNodes({-1}); }, "fixed node -1");
  // An explicit step far above the stability limit is refused before the first step.
  DynamicSettings fast;
  fast.integrator = Integrator::Verlet;
  fast.timeStep = 1.0;
  expectError([&] { DynamicSimulator(model, fast); }, "exceeds the Verlet stability limit");
  // A state that becomes non-finite is reported, not silently NaN.
  DynamicSimulator sim2(model);
  sim2.fixNodes(test::nodesOnPlane(*mesh, 0, 0.0));
  sim2.setExternalForce(mesh->numNodes() - 1, {0, 0, 1e308});
  expectError(
      [&] {
        for (int i = 0; i < 10; ++i) sim2.step();
      },
      "non-finite");
}

}  // namespace
}  // namespace ompl_deform::fem
