#pragma once
// Shared helpers for FEM tests: meshes, boundary selections and consistent face loads.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "ompl_deform/fem/BoxMesher.h"
#include "ompl_deform/fem/FemModel.h"
#include "ompl_deform/fem/StaticSolver.h"

namespace ompl_deform::fem::test {

/** Box [0,L]x[-w/2,w/2]x[-h/2,h/2] meshed with the given cells. */
inline TetMeshConstPtr bar(double L, double w, double h, const Eigen::Vector3i& cells) {
  return std::make_shared<TetMesh>(
      BoxMesher::mesh(Eigen::Vector3d(L, w, h), cells, Eigen::Vector3d(L / 2, 0, 0)));
}

inline Material material(double E, double nu, double density = 1000) {
  Material m;
  m.youngsModulus = E;
  m.poissonRatio = nu;
  m.density = density;
  return m;
}

/** Nodes with |x_axis - value| < tol. */
inline std::vector<int> nodesOnPlane(const TetMesh& mesh, int axis, double value,
                                     double tol = 1e-9) {
  return mesh.nodesWhere([&](const Eigen::Vector3d& p) { return std::abs(p[axis] - value) < tol; });
}

/** Consistent nodal forces of a uniform traction with resultant \p total on the surface
    triangles lying in the plane x_axis = value (each triangle's share split over its nodes). */
inline Eigen::VectorXd faceLoad(const TetMesh& mesh, int axis, double value,
                                const Eigen::Vector3d& total) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * mesh.numNodes());
  double area = 0;
  std::vector<std::pair<Triangle, double>> tris;
  for (const Triangle& t : mesh.surface()) {
    bool on = true;
    for (int v : t) on = on && std::abs(mesh.nodes()[v][axis] - value) < 1e-9;
    if (!on) continue;
    const auto& p = mesh.nodes();
    double a = 0.5 * (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]).norm();
    tris.emplace_back(t, a);
    area += a;
  }
  for (const auto& [t, a] : tris)
    for (int v : t) f.segment<3>(3 * v) += total * (a / area / 3.0);
  return f;
}

inline void applyLoad(StaticSolver& solver, const Eigen::VectorXd& f) {
  for (int i = 0; i < f.size() / 3; ++i)
    if (f.segment<3>(3 * i).squaredNorm() > 0) solver.addLoad(i, f.segment<3>(3 * i));
}

}  // namespace ompl_deform::fem::test
