#include "ompl_deform/estimation/ProbeModel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "ompl_deform/estimation/EstimationError.h"
#include "ompl_deform/fem/StaticSolver.h"
#include "ompl_deform/fem/SurfaceMesh.h"

namespace ompl_deform::estimation {

ProbeModel::ProbeModel(fem::TetMeshConstPtr mesh, const Options& options)
    : mesh_(std::move(mesh)), options_(options) {
  if (!mesh_) throw EstimationError("probe model: mesh is null");
  if (!(options.tableTolerance >= 0))
    throw EstimationError("probe model: tableTolerance must be >= 0");
  if (options.latticeDivisions < 1 || options.latticeDivisions > 64)
    throw EstimationError("probe model: latticeDivisions must lie in [1, 64]");
  if (!(options.maxContactDistance > 0))
    throw EstimationError("probe model: maxContactDistance must be > 0");
  const auto& X = mesh_->nodes();
  double zMin = std::numeric_limits<double>::infinity();
  for (const auto& p : X) zMin = std::min(zMin, p.z());
  fixed_ = mesh_->nodesWhere(
      [&](const Eigen::Vector3d& p) { return p.z() <= zMin + options.tableTolerance; });
  isFixed_.assign(X.size(), 0);
  for (int i : fixed_) isFixed_[i] = 1;
  if (static_cast<int>(fixed_.size()) == mesh_->numNodes())
    throw EstimationError("probe model: every node lies on the table, none is free");

  normals_.assign(X.size(), Eigen::Vector3d::Zero());
  std::vector<char> observed(X.size(), 0);
  const int n = options.latticeDivisions;
  for (const fem::Triangle& t : mesh_->surface()) {
    const Eigen::Vector3d areaNormal = 0.5 * (X[t[1]] - X[t[0]]).cross(X[t[2]] - X[t[0]]);
    for (int v : t) normals_[v] += areaNormal;
    if (isFixed_[t[0]] && isFixed_[t[1]] && isFixed_[t[2]]) continue;  // on the table
    for (int v : t) observed[v] = 1;
    observedTriangles_.push_back(t);
    for (int i = 1; i < n; ++i)
      for (int j = 1; i + j < n; ++j) points_.push_back({t, Eigen::Vector3d(i, j, n - i - j) / n});
  }
  for (int v : mesh_->surfaceNodes()) {
    if (!observed[v]) continue;
    points_.push_back({{v, v, v}, Eigen::Vector3d(1, 0, 0)});
    if (!isFixed_[v]) freeSurfaceNodes_.push_back(v);
  }
  if (freeSurfaceNodes_.empty())
    throw EstimationError("probe model: the mesh has no free surface node to load");
  freeIndex_.assign(3 * X.size(), -1);
  int nFree = 0;
  for (size_t i = 0; i < X.size(); ++i)
    if (!isFixed_[i])
      for (int k = 0; k < 3; ++k) freeIndex_[3 * i + k] = nFree++;
}

int ProbeModel::closestTriangle(const Eigen::Vector3d& p, Eigen::Vector3d& closest) const {
  const auto& X = mesh_->nodes();
  int best = -1;
  double bestD = std::numeric_limits<double>::infinity();
  for (size_t t = 0; t < observedTriangles_.size(); ++t) {
    const fem::Triangle& tri = observedTriangles_[t];
    const Eigen::Vector3d c =
        fem::SurfaceMesh::closestOnTriangle(p, X[tri[0]], X[tri[1]], X[tri[2]]);
    const double d = (c - p).squaredNorm();
    if (d < bestD) {
      bestD = d;
      best = static_cast<int>(t);
      closest = c;
    }
  }
  return best;
}

Eigen::VectorXd ProbeModel::contactLoad(const Eigen::Vector3d& contact,
                                        const Eigen::Vector3d& force,
                                        const std::string& record) const {
  if (!contact.allFinite()) throw EstimationError(record + ": contact point is not finite");
  Eigen::Vector3d c;
  const fem::Triangle& t = observedTriangles_[closestTriangle(contact, c)];
  const double distance = (c - contact).norm();
  if (!(distance <= options_.maxContactDistance)) {
    std::ostringstream s;
    s << record << ": contact point (" << contact.transpose() << ") is " << distance
      << " m from the observed surface (limit " << options_.maxContactDistance
      << " m): it does not lie on the object's surface";
    throw EstimationError(s.str());
  }
  const auto& X = mesh_->nodes();
  // Barycentric weights of c in t.
  const Eigen::Vector3d e0 = X[t[1]] - X[t[0]], e1 = X[t[2]] - X[t[0]], d = c - X[t[0]];
  const double a = e0.dot(e0), b = e0.dot(e1), cc = e1.dot(e1), p = d.dot(e0), q = d.dot(e1);
  const double det = a * cc - b * b;
  const double w1 = (cc * p - b * q) / det, w2 = (a * q - b * p) / det;
  const Eigen::Vector3d w(1 - w1 - w2, w1, w2);
  Eigen::VectorXd loads = Eigen::VectorXd::Zero(3 * mesh_->numNodes());
  for (int k = 0; k < 3; ++k)
    if (!isFixed_[t[k]]) loads.segment<3>(3 * t[k]) += w[k] * force;
  return loads;
}

std::vector<Eigen::Vector3d> ProbeModel::surfacePositions(const Eigen::VectorXd& Q) const {
  const auto& X = mesh_->nodes();
  std::vector<Eigen::Vector3d> out(points_.size());
  for (size_t k = 0; k < points_.size(); ++k) {
    const SurfacePoint& s = points_[k];
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int a = 0; a < 3; ++a)
      if (s.weights[a] != 0) p += s.weights[a] * (X[s.nodes[a]] + Q.segment<3>(3 * s.nodes[a]));
    out[k] = p;
  }
  return out;
}

Eigen::VectorXd ProbeModel::surfaceDisplacements(const Eigen::VectorXd& dQ) const {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(3 * static_cast<Eigen::Index>(points_.size()));
  for (size_t k = 0; k < points_.size(); ++k) {
    const SurfacePoint& s = points_[k];
    for (int a = 0; a < 3; ++a)
      if (s.weights[a] != 0) out.segment<3>(3 * k) += s.weights[a] * dQ.segment<3>(3 * s.nodes[a]);
  }
  return out;
}

int ProbeModel::contactNode(const Eigen::Vector3d& contact, const std::string& record) const {
  if (!contact.allFinite()) throw EstimationError(record + ": contact point is not finite");
  int best = -1;
  double bestD = std::numeric_limits<double>::infinity();
  for (int v : freeSurfaceNodes_) {
    const double d = (mesh_->nodes()[v] - contact).squaredNorm();
    if (d < bestD) {
      bestD = d;
      best = v;
    }
  }
  if (std::sqrt(bestD) > options_.maxContactDistance) {
    std::ostringstream s;
    s << record << ": contact point (" << contact.transpose() << ") is " << std::sqrt(bestD)
      << " m from the nearest free surface node (limit " << options_.maxContactDistance
      << " m): it does not lie on the object's surface";
    throw EstimationError(s.str());
  }
  return best;
}

Eigen::Vector3d ProbeModel::outwardNormal(int node) const {
  if (node < 0 || node >= mesh_->numNodes())
    throw EstimationError("probe model: node " + std::to_string(node) + " out of range");
  const double len = normals_[node].norm();
  return len > 0 ? Eigen::Vector3d(normals_[node] / len) : Eigen::Vector3d::Zero();
}

void ProbeModel::checkSample(const Sample& sample) const {
  if (sample.points.empty()) throw EstimationError(sample.name + ": no observed points");
  for (size_t i = 0; i < sample.points.size(); ++i)
    if (!sample.points[i].allFinite())
      throw EstimationError(sample.name + ": observed point " + std::to_string(i + 1) +
                            " is not finite");
  if (!sample.force.allFinite()) throw EstimationError(sample.name + ": force is not finite");
  if (sample.force.norm() == 0) throw EstimationError(sample.name + ": force is zero");
  contactLoad(sample.contact, sample.force, sample.name);  // throws if off the surface
  Eigen::Vector3d c;
  const fem::Triangle& t = observedTriangles_[closestTriangle(sample.contact, c)];
  const auto& X = mesh_->nodes();
  const Eigen::Vector3d normal = (X[t[1]] - X[t[0]]).cross(X[t[2]] - X[t[0]]);
  if (sample.force.dot(normal) >= 0)
    throw EstimationError(sample.name +
                          ": force does not push into the object (its component along the "
                          "inward surface normal at the contact is zero or negative)");
}

fem::FemModelConstPtr ProbeModel::femModel(double E, double nu) const {
  fem::Material m;
  m.youngsModulus = E;
  m.poissonRatio = nu;
  m.density = options_.density;
  return asEstimationError(
      [&] { return std::make_shared<const fem::FemModel>(mesh_, m, fem::Formulation::Linear); });
}

std::shared_ptr<const ProbeModel::Factor> ProbeModel::unitFactor(double nu) const {
  {
    std::lock_guard<std::mutex> lock(cacheMutex_);
    for (const auto& [v, f] : factors_)
      if (v == nu) return f;
  }
  const fem::FemModelConstPtr model = femModel(1.0, nu);
  fem::FemModel::SparseMatrix K = model->stiffnessPattern();
  model->assembleStiffness(model->identityRotations(), K);
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(K.nonZeros());
  for (int r = 0; r < K.outerSize(); ++r)
    for (fem::FemModel::SparseMatrix::InnerIterator it(K, r); it; ++it)
      if (freeIndex_[it.row()] >= 0 && freeIndex_[it.col()] >= 0)
        trip.emplace_back(freeIndex_[it.row()], freeIndex_[it.col()], it.value());
  const int nFree = 3 * (mesh_->numNodes() - static_cast<int>(fixed_.size()));
  Eigen::SparseMatrix<double> A(nFree, nFree);
  A.setFromTriplets(trip.begin(), trip.end());
  auto factor = std::make_shared<Factor>(A);
  if (factor->info() != Eigen::Success)
    throw EstimationError(
        "probe model: the stiffness matrix is singular (nu = " + std::to_string(nu) + ")");
  std::lock_guard<std::mutex> lock(cacheMutex_);
  factors_.emplace_front(nu, factor);
  if (factors_.size() > 6) factors_.pop_back();
  return factor;
}

Eigen::VectorXd ProbeModel::solveLoads(double E, double nu, const Eigen::VectorXd& loads) const {
  if (!(E > 0) || !std::isfinite(E))
    throw EstimationError("probe model: Young's modulus must be finite and > 0");
  if (loads.size() != 3 * mesh_->numNodes())
    throw EstimationError("probe model: load vector has the wrong size");
  const auto factor = unitFactor(nu);
  Eigen::VectorXd b(factor->rows());
  for (Eigen::Index i = 0; i < loads.size(); ++i)
    if (freeIndex_[i] >= 0) b[freeIndex_[i]] = loads[i];
  const Eigen::VectorXd u = factor->solve(b);
  Eigen::VectorXd Q = Eigen::VectorXd::Zero(loads.size());
  for (Eigen::Index i = 0; i < loads.size(); ++i)
    if (freeIndex_[i] >= 0) Q[i] = u[freeIndex_[i]] / E;
  return Q;
}

Eigen::VectorXd ProbeModel::displacement(double E, double nu, int node,
                                         const Eigen::Vector3d& force) const {
  if (node < 0 || node >= mesh_->numNodes() || isFixed_[node])
    throw EstimationError("probe model: load node " + std::to_string(node) +
                          " is out of range or fixed");
  return asEstimationError([&] {
    fem::StaticSolver solver(femModel(E, nu));
    solver.fixNodes(fixed_);
    solver.addLoad(node, force);
    return solver.solve().displacement;
  });
}

Eigen::VectorXd ProbeModel::pushDown(double E, double nu, int node, double depth,
                                     Eigen::Vector3d& force) const {
  if (node < 0 || node >= mesh_->numNodes() || isFixed_[node])
    throw EstimationError("probe model: probed node " + std::to_string(node) +
                          " is out of range or fixed");
  const fem::FemModelConstPtr model = femModel(E, nu);
  return asEstimationError([&] {
    fem::StaticSolver solver(model);
    solver.fixNodes(fixed_);
    solver.prescribeComponent(node, 2, -depth);
    Eigen::VectorXd Q = solver.solve().displacement;
    Eigen::VectorXd fEl;
    model->elasticForces(model->restPositions() + Q, model->identityRotations(), fEl);
    force = -fEl.segment<3>(3 * node);
    return Q;
  });
}

Eigen::VectorXd ProbeModel::stiffnessNuDerivativeTimes(double E, double nu,
                                                       const Eigen::VectorXd& Q) const {
  // C = lambda C_lambda + mu C_mu (engineering shear strains), so
  // dC/dnu = lambda'(nu) C_lambda + mu'(nu) C_mu.
  const double dLambda =
      E * (1 + 2 * nu * nu) / ((1 + nu) * (1 + nu) * (1 - 2 * nu) * (1 - 2 * nu));
  const double dMu = -E / (2 * (1 + nu) * (1 + nu));
  Eigen::Matrix<double, 6, 6> dC = Eigen::Matrix<double, 6, 6>::Zero();
  dC.topLeftCorner<3, 3>().setConstant(dLambda);
  dC.diagonal().head<3>().array() += 2 * dMu;
  dC.diagonal().tail<3>().setConstant(dMu);
  const fem::FemModelConstPtr model = femModel(E, nu);
  Eigen::VectorXd out = Eigen::VectorXd::Zero(Q.size());
  for (int e = 0; e < mesh_->numTets(); ++e) {
    const fem::Tet& t = mesh_->tets()[e];
    Eigen::Matrix<double, 12, 1> q;
    for (int a = 0; a < 4; ++a) q.segment<3>(3 * a) = Q.segment<3>(3 * t[a]);
    const auto& B = model->strainMatrix(e);
    const Eigen::Matrix<double, 12, 1> f = mesh_->tetVolume(e) * (B.transpose() * (dC * (B * q)));
    for (int a = 0; a < 4; ++a) out.segment<3>(3 * t[a]) += f.segment<3>(3 * a);
  }
  return out;
}

Eigen::VectorXd ProbeModel::nuSensitivity(double E, double nu, const Eigen::VectorXd& Q) const {
  return solveLoads(E, nu, -stiffnessNuDerivativeTimes(E, nu, Q));
}

}  // namespace ompl_deform::estimation
