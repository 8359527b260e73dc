#include "ompl_deform/fem/StaticSolver.h"

#include <Eigen/SparseCholesky>
#include <cmath>
#include <limits>
#include <sstream>

#include "ompl_deform/fem/FemError.h"

namespace ompl_deform::fem {

StaticSolver::StaticSolver(FemModelPtr model) : model_(std::move(model)) {
  if (!model_) throw FemError("StaticSolver: model is null");
  loads_ = Eigen::VectorXd::Zero(model_->numDofs());
}

void StaticSolver::checkNode(int node, const char* what) const {
  if (node < 0 || node >= model_->mesh().numNodes()) {
    std::ostringstream s;
    s << "StaticSolver: " << what << " node " << node << " outside [0, "
      << model_->mesh().numNodes() << ")";
    throw FemError(s.str());
  }
}

void StaticSolver::fixNodes(const std::vector<int>& nodes) {
  for (int i : nodes) prescribeDisplacement(i, Eigen::Vector3d::Zero());
}

void StaticSolver::prescribeDisplacement(int node, const Eigen::Vector3d& u) {
  checkNode(node, "prescribed");
  for (int k = 0; k < 3; ++k) prescribeComponent(node, k, u[k]);
}

void StaticSolver::prescribeComponent(int node, int axis, double u) {
  checkNode(node, "prescribed");
  if (axis < 0 || axis > 2) throw FemError("StaticSolver: axis must be 0, 1 or 2");
  if (!std::isfinite(u)) throw FemError("StaticSolver: prescribed displacement is not finite");
  prescribed_[3 * node + axis] = u;
}

void StaticSolver::addLoad(int node, const Eigen::Vector3d& f) {
  checkNode(node, "loaded");
  if (!f.allFinite()) throw FemError("StaticSolver: load is not finite");
  loads_.segment<3>(3 * node) += f;
}

Eigen::VectorXd StaticSolver::externalForces() const {
  Eigen::VectorXd f = loads_;
  const Eigen::VectorXd& m = model_->lumpedMass();
  for (int i = 0; i < model_->mesh().numNodes(); ++i) f.segment<3>(3 * i) += m[3 * i] * gravity_;
  return f;
}

StaticSolver::Result StaticSolver::solve(int maxIterations, double tolerance) const {
  if (prescribed_.empty())
    throw FemError(
        "static solve: the problem is unconstrained (no fixed or prescribed nodes), so the "
        "stiffness matrix is singular; fix at least three non-collinear nodes");
  const int n = model_->numDofs();
  // Map each free DOF to its index in the reduced system; -1 marks a prescribed DOF.
  std::vector<int> freeIndex(n, 0);
  Eigen::VectorXd x = model_->restPositions();
  for (const auto& [dof, u] : prescribed_) {
    freeIndex[dof] = -1;
    x[dof] += u;
  }
  int nFree = 0;
  for (int& idx : freeIndex)
    if (idx >= 0) idx = nFree++;
  const Eigen::VectorXd fExt = externalForces();
  double fScale = 0;
  for (int i = 0; i < n; ++i)
    if (freeIndex[i] >= 0) fScale += fExt[i] * fExt[i];
  FemModel::SparseMatrix K = model_->stiffnessPattern();
  RotationState rot = model_->identityRotations();
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  Eigen::VectorXd fEl, rhs(nFree);
  Result result;
  double refResidual = -1, lastResidual = std::numeric_limits<double>::infinity();
  for (int it = 1; it <= maxIterations; ++it) {
    model_->updateRotations(x, rot, 50);
    model_->elasticForces(x, rot, fEl);
    for (int i = 0; i < n; ++i)
      if (freeIndex[i] >= 0) rhs[freeIndex[i]] = fExt[i] + fEl[i];
    const double residual = rhs.norm();
    if (refResidual < 0) refResidual = std::max(std::sqrt(fScale), residual);
    result.relativeResidual = refResidual > 0 ? residual / refResidual : 0;
    result.iterations = it - 1;
    // Converged, or stalled at the round-off floor of the internal forces.
    const bool stalled = result.relativeResidual < 1e-5 && residual > 0.5 * lastResidual;
    if (result.relativeResidual <= tolerance || stalled) break;
    lastResidual = residual;
    model_->assembleStiffness(rot, K);
    std::vector<Eigen::Triplet<double>> trip;
    trip.reserve(K.nonZeros());
    for (int r = 0; r < n; ++r) {
      if (freeIndex[r] < 0) continue;
      for (FemModel::SparseMatrix::InnerIterator itK(K, r); itK; ++itK)
        if (freeIndex[itK.col()] >= 0)
          trip.emplace_back(freeIndex[r], freeIndex[itK.col()], itK.value());
    }
    Eigen::SparseMatrix<double> Kff(nFree, nFree);
    Kff.setFromTriplets(trip.begin(), trip.end());
    if (it == 1) ldlt.analyzePattern(Kff);
    ldlt.factorize(Kff);
    const Eigen::VectorXd d = ldlt.vectorD();
    const double dMax = d.cwiseAbs().maxCoeff();
    if (ldlt.info() != Eigen::Success || d.minCoeff() <= 1e-12 * dMax)
      throw FemError(
          "static solve: the stiffness matrix is singular; the fixed nodes do not remove all "
          "rigid-body motions (fix at least three non-collinear nodes)");
    const Eigen::VectorXd dx = ldlt.solve(rhs);
    for (int i = 0; i < n; ++i)
      if (freeIndex[i] >= 0) x[i] += dx[freeIndex[i]];
    if (model_->formulation() == Formulation::Linear) {
      model_->elasticForces(x, rot, fEl);
      result.iterations = 1;
      result.relativeResidual = 0;
      break;
    }
    if (it == maxIterations) {
      std::ostringstream s;
      s << "static solve: corotational iteration did not converge in " << maxIterations
        << " iterations (relative residual " << result.relativeResidual << ")";
      throw FemError(s.str());
    }
  }
  result.displacement = x - model_->restPositions();
  model_->updateRotations(x, rot, 50);
  result.energy = model_->energy(x, rot);
  result.externalWork = fExt.dot(result.displacement);
  return result;
}

}  // namespace ompl_deform::fem
