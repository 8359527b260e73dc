#include "ompl_deform/fem/StaticSolver.h"

#include <Eigen/SparseCholesky>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "ompl_deform/fem/FemError.h"

namespace ompl_deform::fem {

StaticSolver::StaticSolver(FemModelConstPtr model) : model_(std::move(model)) {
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

namespace {

// Reduced system of the free DOFs shared by the Newton iterations of one solve.
struct FreeSystem {
  FreeSystem(const FemModel& m, int dofs) : model(m), freeIndex(dofs, 0) {}
  const FemModel& model;
  std::vector<int> freeIndex;  // DOF -> free index, -1 for a prescribed DOF
  int nFree = 0;
  FemModel::SparseMatrix K;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  bool analysed = false;

  // Free rows of fExt + fEl(x) into r; returns its norm.
  double residual(const Eigen::VectorXd& x, const RotationState& rot, const Eigen::VectorXd& fExt,
                  Eigen::VectorXd& r) const {
    Eigen::VectorXd fEl;
    model.elasticForces(x, rot, fEl);
    r.resize(nFree);
    for (int i = 0; i < fEl.size(); ++i)
      if (freeIndex[i] >= 0) r[freeIndex[i]] = fExt[i] + fEl[i];
    return r.norm();
  }
  // Factor the free block of K; false if it is not positive definite.
  bool factor() {
    std::vector<Eigen::Triplet<double>> trip;
    trip.reserve(K.nonZeros());
    for (int r = 0; r < K.rows(); ++r) {
      if (freeIndex[r] < 0) continue;
      for (FemModel::SparseMatrix::InnerIterator it(K, r); it; ++it)
        if (freeIndex[it.col()] >= 0)
          trip.emplace_back(freeIndex[r], freeIndex[it.col()], it.value());
    }
    Eigen::SparseMatrix<double> Kff(nFree, nFree);
    Kff.setFromTriplets(trip.begin(), trip.end());
    if (!analysed) ldlt.analyzePattern(Kff);
    analysed = true;
    ldlt.factorize(Kff);
    if (ldlt.info() != Eigen::Success) return false;
    const Eigen::VectorXd d = ldlt.vectorD();
    return d.allFinite() && d.minCoeff() > 1e-12 * d.cwiseAbs().maxCoeff();
  }
  void addStep(Eigen::VectorXd& x, const Eigen::VectorXd& dx, double alpha) const {
    for (int i = 0; i < x.size(); ++i)
      if (freeIndex[i] >= 0) x[i] += alpha * dx[freeIndex[i]];
  }
};

[[noreturn]] void throwSingular() {
  throw FemError(
      "static solve: the stiffness matrix is singular; the fixed nodes do not remove all "
      "rigid-body motions (fix at least three non-collinear nodes)");
}

// Total potential: elastic energy minus the work of f.
double potential(const FemModel& model, const Eigen::VectorXd& x, const RotationState& rot,
                 const Eigen::VectorXd& f) {
  return model.energy(x, rot) - f.dot(x - model.restPositions());
}

// Newton iterations at fixed load f from (x, rot) with the consistent tangent (its projected
// form where it is not positive definite) and a backtracking line search that accepts a step
// once the potential drops by the Armijo amount or the residual norm drops. Appends relative
// residuals to history; false if not converged within cap iterations or no step descends.
bool newton(FreeSystem& sys, Eigen::VectorXd& x, RotationState& rot, const Eigen::VectorXd& f,
            double ref, int cap, double tolerance, int& iterations, std::vector<double>& history) {
  const FemModel& model = sys.model;
  Eigen::VectorXd r, rTrial, xTrial;
  model.updateRotations(x, rot, 50);
  double res = sys.residual(x, rot, f, r);
  double last = std::numeric_limits<double>::infinity();
  bool projected = false;
  history.push_back(res / ref);
  for (int k = 0;; ++k) {
    const double rel = res / ref;
    // Converged, or stalled at the round-off floor of the internal forces (close to the
    // solution a consistent Newton step reduces the residual far more than tenfold).
    if (rel <= tolerance || (rel < 1e-5 && res > (projected ? 0.5 : 0.1) * last)) return true;
    if (k == cap) return false;
    ++iterations;
    model.assembleTangent(x, rot, sys.K);
    projected = !sys.factor();
    if (projected) {
      model.assembleTangent(x, rot, sys.K, true);
      if (!sys.factor()) throwSingular();
    }
    const Eigen::VectorXd dx = sys.ldlt.solve(r);
    const double slope = r.dot(dx);  // -dPotential/dalpha at alpha = 0
    const double pi0 = potential(model, x, rot, f);
    RotationState rotTrial;
    double alpha = 1, resTrial = 0;
    bool accepted = false;
    for (int ls = 0; ls < 30 && !accepted; ++ls, alpha *= 0.5) {
      xTrial = x;
      sys.addStep(xTrial, dx, alpha);
      rotTrial = rot;
      model.updateRotations(xTrial, rotTrial, 50);
      resTrial = sys.residual(xTrial, rotTrial, f, rTrial);
      if (!std::isfinite(resTrial)) continue;
      accepted = resTrial < (1 - 1e-4 * alpha) * res ||
                 potential(model, xTrial, rotTrial, f) <= pi0 - 1e-4 * alpha * slope;
    }
    if (!accepted) return rel < 1e-5;  // no descent left: the round-off floor, or a failure
    x.swap(xTrial);
    std::swap(rot, rotTrial);
    r.swap(rTrial);
    last = res;
    res = resTrial;
    history.push_back(res / ref);
  }
}

void solveCorotational(FreeSystem& sys, const std::map<int, double>& prescribed, Eigen::VectorXd& x,
                       RotationState& rot, const Eigen::VectorXd& fExt, double ref,
                       int maxIterations, double tolerance, StaticSolver::Result& result) {
  const Eigen::VectorXd& rest = sys.model.restPositions();
  constexpr int kStepCap = 10;   // Newton iterations before a load increment is halved
  constexpr int kQuickStep = 4;  // a step converged in this many doubles the next increment
  // Load stepping: the full load first; a failed increment is halved and retried from the
  // last converged state, extrapolated along the previous increment. Intermediate steps stop
  // at a looser tolerance (one more Newton step of the next increment removes the rest).
  Eigen::VectorXd xDone = rest, lastDelta;
  RotationState rotDone = sys.model.identityRotations();
  double done = 0, increment = 1, lastIncrement = 0;
  int iterations = 0;
  while (true) {
    const double lambda = std::min(1.0, done + increment);
    if (done > 0 || lambda < 1) {
      x = xDone;
      if (lastIncrement > 0) x += lastDelta * ((lambda - done) / lastIncrement);
      rot = rotDone;
      for (const auto& [dof, u] : prescribed) x[dof] = rest[dof] + lambda * u;
    }
    result.residuals.clear();
    const int before = iterations;
    const int cap = std::min(kStepCap, maxIterations - iterations);
    const double tol = lambda < 1 ? std::max(tolerance, 1e-6) : tolerance;
    if (newton(sys, x, rot, lambda * fExt, ref, cap, tol, iterations, result.residuals)) {
      ++result.loadSteps;
      if (lambda == 1) break;
      lastDelta = x - xDone;
      lastIncrement = lambda - done;
      xDone = x;
      rotDone = rot;
      done = lambda;
      if (iterations - before <= kQuickStep) increment *= 2;
      continue;
    }
    increment *= 0.5;
    if (iterations >= maxIterations || increment < 1e-3) {
      std::ostringstream s;
      s << "static solve: corotational iteration did not converge in " << iterations
        << " iterations (relative residual " << result.residuals.back() << " at load factor "
        << lambda << ", " << result.loadSteps << " load steps converged)";
      throw FemError(s.str());
    }
  }
  result.iterations = iterations;
  result.relativeResidual = result.residuals.back();
}

}  // namespace

StaticSolver::Result StaticSolver::solve(int maxIterations, double tolerance) const {
  if (prescribed_.empty())
    throw FemError(
        "static solve: the problem is unconstrained (no fixed or prescribed nodes), so the "
        "stiffness matrix is singular; fix at least three non-collinear nodes");
  if (maxIterations < 1) throw FemError("static solve: maxIterations must be >= 1");
  if (!(tolerance > 0) || !std::isfinite(tolerance))
    throw FemError("static solve: tolerance must be finite and > 0");
  const int n = model_->numDofs();
  const Eigen::VectorXd& rest = model_->restPositions();
  FreeSystem sys(*model_, n);
  Eigen::VectorXd x = rest;
  for (const auto& [dof, u] : prescribed_) {
    sys.freeIndex[dof] = -1;
    x[dof] += u;
  }
  for (int& idx : sys.freeIndex)
    if (idx >= 0) idx = sys.nFree++;
  const Eigen::VectorXd fExt = externalForces();
  double fScale = 0;
  for (int i = 0; i < n; ++i)
    if (sys.freeIndex[i] >= 0) fScale += fExt[i] * fExt[i];
  sys.K = model_->stiffnessPattern();
  RotationState rot = model_->identityRotations();
  Result result;
  Eigen::VectorXd r;
  model_->updateRotations(x, rot, 50);
  const double r0 = sys.residual(x, rot, fExt, r);
  const double refResidual = std::max(std::sqrt(fScale), r0);
  if (model_->formulation() == Formulation::Linear) {
    if (refResidual > 0) {
      model_->assembleStiffness(rot, sys.K);
      if (!sys.factor()) throwSingular();
      sys.addStep(x, sys.ldlt.solve(r), 1.0);
    }
    result.iterations = refResidual > 0 ? 1 : 0;
    result.relativeResidual = 0;
    result.residuals = {refResidual > 0 ? 1.0 : 0.0, 0.0};
  } else {
    if (refResidual > 0)
      solveCorotational(sys, prescribed_, x, rot, fExt, refResidual, maxIterations, tolerance,
                        result);
  }
  result.displacement = x - rest;
  model_->updateRotations(x, rot, 50);
  result.energy = model_->energy(x, rot);
  result.externalWork = fExt.dot(result.displacement);
  return result;
}

}  // namespace ompl_deform::fem
