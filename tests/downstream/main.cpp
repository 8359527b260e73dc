// Downstream check: solve a cantilever with the installed library and compare to beam theory.
#include <ompl_deform/fem/BoxMesher.h>
#include <ompl_deform/fem/StaticSolver.h>

#include <cmath>
#include <iostream>
#include <memory>

int main() {
  using namespace ompl_deform::fem;
  auto mesh =
      std::make_shared<TetMesh>(BoxMesher::mesh({1.0, 0.1, 0.1}, {40, 4, 4}, {0.5, 0.0, 0.0}));
  Material m;
  m.youngsModulus = 1e6;
  m.poissonRatio = 0.0;
  auto model = std::make_shared<FemModel>(mesh, m, Formulation::Linear);
  StaticSolver solver(model);
  solver.fixNodes(mesh->nodesWhere([](const Eigen::Vector3d& p) { return p.x() < 1e-9; }));
  const auto tip = mesh->nodesWhere([](const Eigen::Vector3d& p) { return p.x() > 1 - 1e-9; });
  for (int v : tip) solver.addLoad(v, {0, 0, -1.0 / tip.size()});
  const auto r = solver.solve();
  double sag = 0;
  for (int v : tip) sag -= r.displacement[3 * v + 2] / tip.size();
  const double exact = 1.0 / (3 * 1e6 * (0.1 * 0.001 / 12));
  std::cout << "downstream: tip sag " << sag << " m, beam theory " << exact << " m\n";
  return (sag > 0.8 * exact && sag < 1.05 * exact) ? 0 : 1;
}
