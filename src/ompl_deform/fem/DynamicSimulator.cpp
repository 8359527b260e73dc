#include "ompl_deform/fem/DynamicSimulator.h"

#include <Eigen/Geometry>
#include <Eigen/IterativeLinearSolvers>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "ompl_deform/fem/FemError.h"

namespace ompl_deform::fem {

void DynamicSettings::validate() const {
  if (!(timeStep > 0) || !std::isfinite(timeStep))
    throw FemError("dynamic settings: time_step must be finite and > 0");
  if (!gravity.allFinite()) throw FemError("dynamic settings: gravity must be finite");
  if (!(solverTolerance > 0) || !std::isfinite(solverTolerance))
    throw FemError("dynamic settings: solver_tolerance must be finite and > 0");
  if (maxSolverIterations < 1)
    throw FemError("dynamic settings: max_solver_iterations must be >= 1");
  if (rotationIterations < 1) throw FemError("dynamic settings: rotation_iterations must be >= 1");
}

DynamicSimulator::DynamicSimulator(FemModelConstPtr model, const DynamicSettings& settings)
    : model_(std::move(model)), settings_(settings) {
  if (!model_) throw FemError("DynamicSimulator: model is null");
  settings_.validate();
  if (settings_.integrator == Integrator::Verlet) {
    const double omega = model_->highestFrequency();
    const Material& mat = model_->material();
    const double xi = 0.5 * (mat.massDamping / omega + mat.stiffnessDamping * omega);
    stableTimeStep_ = omega > 0 ? 2 / omega * (std::sqrt(1 + xi * xi) - xi)
                                : std::numeric_limits<double>::infinity();
    if (settings_.timeStep > stableTimeStep_) {
      std::ostringstream s;
      s << "dynamic settings: time_step = " << settings_.timeStep
        << " s exceeds the Verlet stability limit " << stableTimeStep_
        << " s (highest natural frequency " << omega
        << " rad/s); use a smaller time_step or the backward Euler integrator";
      throw FemError(s.str());
    }
  }
  x_ = model_->restPositions();
  v_ = Eigen::VectorXd::Zero(x_.size());
  xPrev_ = x_;
  fixed_.assign(model_->mesh().numNodes(), 0);
  rot_ = model_->identityRotations();
  A_ = model_->stiffnessPattern();
  dvGuess_ = Eigen::VectorXd::Zero(x_.size());
  // Value index of each diagonal entry and of the mirror (c, r) of each entry (r, c).
  const int* outer = A_.outerIndexPtr();
  const int* inner = A_.innerIndexPtr();
  diagonal_.resize(A_.rows());
  transpose_.resize(A_.nonZeros());
  for (int r = 0; r < A_.rows(); ++r) {
    diagonal_[r] =
        static_cast<int>(std::lower_bound(inner + outer[r], inner + outer[r + 1], r) - inner);
    for (int k = outer[r]; k < outer[r + 1]; ++k) {
      const int c = inner[k];
      transpose_[k] =
          static_cast<int>(std::lower_bound(inner + outer[c], inner + outer[c + 1], r) - inner);
    }
  }
}

void DynamicSimulator::checkNode(int node, const char* what) const {
  if (node < 0 || node >= model_->mesh().numNodes()) {
    std::ostringstream s;
    s << "DynamicSimulator: " << what << " node " << node << " outside [0, "
      << model_->mesh().numNodes() << ")";
    throw FemError(s.str());
  }
}

void DynamicSimulator::fixNodes(const std::vector<int>& nodes) {
  for (int i : nodes) {
    checkNode(i, "fixed");
    fixed_[i] = 1;
    x_.segment<3>(3 * i) = model_->restPositions().segment<3>(3 * i);
    xPrev_.segment<3>(3 * i) = x_.segment<3>(3 * i);
    v_.segment<3>(3 * i).setZero();
  }
  rotationsCurrent_ = false;
}

void DynamicSimulator::setKinematicTarget(int node, const Eigen::Vector3d& position) {
  checkNode(node, "kinematic");
  if (!position.allFinite()) throw FemError("DynamicSimulator: kinematic target is not finite");
  targets_.emplace_back(node, position);
}

void DynamicSimulator::setContactPlane(int node, const Eigen::Vector3d& point,
                                       const Eigen::Vector3d& normal) {
  checkNode(node, "contact");
  if (!point.allFinite() || !normal.allFinite() || std::abs(normal.norm() - 1) > 1e-6)
    throw FemError("DynamicSimulator: contact plane needs a finite point and a unit normal");
  planes_.push_back({node, point, normal});
}

void DynamicSimulator::setExternalForce(int node, const Eigen::Vector3d& force) {
  checkNode(node, "loaded");
  if (!force.allFinite()) throw FemError("DynamicSimulator: external force is not finite");
  forces_.emplace_back(node, force);
}

void DynamicSimulator::setState(const Eigen::VectorXd& positions,
                                const Eigen::VectorXd& velocities) {
  if (positions.size() != x_.size() || !positions.allFinite())
    throw FemError("DynamicSimulator: state positions have the wrong size or are not finite");
  x_ = positions;
  v_ = velocities.size() == 0 ? Eigen::VectorXd::Zero(x_.size()) : velocities;
  if (v_.size() != x_.size() || !v_.allFinite())
    throw FemError("DynamicSimulator: state velocities have the wrong size or are not finite");
  xPrev_ = x_ - settings_.timeStep * v_;
  rot_ = model_->identityRotations();
  model_->updateRotations(x_, rot_, 50);
  atRest_ = x_ == model_->restPositions() && v_.isZero(0.0);
  rotationsCurrent_ = false;
}

Eigen::VectorXd DynamicSimulator::externalForces() const {
  const Eigen::VectorXd& m = model_->lumpedMass();
  Eigen::VectorXd f(x_.size());
  for (int i = 0; i < model_->mesh().numNodes(); ++i)
    f.segment<3>(3 * i) = m[3 * i] * settings_.gravity;
  for (const auto& [node, force] : forces_) f.segment<3>(3 * node) += force;
  return f;
}

void DynamicSimulator::step() {
  // At exact rest with no load the elastic forces are exactly zero (the corotated strain is
  // computed from rest-relative edges), so both integrators would return the same state.
  const bool unloaded =
      targets_.empty() && planes_.empty() && forces_.empty() && settings_.gravity.isZero();
  if (!(atRest_ && unloaded)) {
    if (settings_.integrator == Integrator::Verlet)
      stepVerlet();
    else
      stepBackwardEuler();
    atRest_ = false;
    rotationsCurrent_ = false;
  }
  targets_.clear();
  planes_.clear();
  time_ += settings_.timeStep;
  if (!x_.allFinite() || !v_.allFinite()) {
    std::ostringstream s;
    s << "dynamic simulation became non-finite at t = " << time_
      << " s; reduce time_step (Verlet needs dt below the highest eigenperiod) or use the "
         "backward Euler integrator";
    throw FemError(s.str());
  }
}

void DynamicSimulator::stepVerlet() {
  const double h = settings_.timeStep;
  const Material& mat = model_->material();
  refreshRotations();
  Eigen::VectorXd f;
  model_->elasticForces(x_, rot_, f);
  f += externalForces();
  const Eigen::VectorXd& m = model_->lumpedMass();
  f -= mat.massDamping * m.cwiseProduct(v_);
  if (mat.stiffnessDamping > 0) model_->addStiffnessProduct(v_, rot_, mat.stiffnessDamping, f);
  Eigen::VectorXd xNew = 2 * x_ - xPrev_ + (h * h) * f.cwiseQuotient(m);
  const Eigen::VectorXd& rest = model_->restPositions();
  for (int i = 0; i < model_->mesh().numNodes(); ++i)
    if (fixed_[i]) xNew.segment<3>(3 * i) = rest.segment<3>(3 * i);
  for (const auto& c : planes_)
    if (!fixed_[c.node]) {
      auto xi = xNew.segment<3>(3 * c.node);
      xi += c.normal * (c.point - xi).dot(c.normal);
    }
  for (const auto& [node, target] : targets_) xNew.segment<3>(3 * node) = target;
  xPrev_ = x_;
  x_ = xNew;
  v_ = (x_ - xPrev_) / h;
}

void DynamicSimulator::stepBackwardEuler() {
  // (M + h D + h^2 K) dv = h (f_el + f_ext - D v - h K v), D = a M + b K, then x += h v_new.
  const double h = settings_.timeStep;
  const Material& mat = model_->material();
  const int n = static_cast<int>(x_.size());
  refreshRotations();
  model_->assembleStiffness(rot_, A_);
  Eigen::VectorXd f;
  model_->elasticForces(x_, rot_, f);
  f += externalForces();
  const Eigen::VectorXd& m = model_->lumpedMass();
  const Eigen::VectorXd Kv = A_ * v_;
  Eigen::VectorXd b =
      h * (f - mat.massDamping * m.cwiseProduct(v_) - (mat.stiffnessDamping + h) * Kv);
  const double kScale = h * mat.stiffnessDamping + h * h, mScale = 1 + h * mat.massDamping;
  double* val = A_.valuePtr();
  const int* outer = A_.outerIndexPtr();
  const int* inner = A_.innerIndexPtr();
  Eigen::Map<Eigen::VectorXd>(val, A_.nonZeros()) *= kScale;
  for (int r = 0; r < n; ++r) val[diagonal_[r]] += mScale * m[r];
  std::vector<char> contact(n / 3, 0);
  const std::vector<Eigen::Matrix3d> basis = rotateToContactBases(b, contact);
  // Constrained DOFs: known dv; move their columns to the right-hand side, then make their
  // rows and columns identity so CG solves only for the free DOFs. A is symmetric, so row c
  // also holds column c: only the constrained rows are visited.
  std::vector<char> constrained(n, 0);
  Eigen::VectorXd dvc = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < model_->mesh().numNodes(); ++i)
    if (fixed_[i]) {
      for (int k = 0; k < 3; ++k) constrained[3 * i + k] = 1;
      dvc.segment<3>(3 * i) = -v_.segment<3>(3 * i);
    }
  for (const auto& [node, target] : targets_) {
    for (int k = 0; k < 3; ++k) constrained[3 * node + k] = 1;
    dvc.segment<3>(3 * node) = (target - x_.segment<3>(3 * node)) / h - v_.segment<3>(3 * node);
  }
  for (const auto& pl : planes_) {  // rotated basis: DOF 3 i is the normal one
    const int i = pl.node;
    if (!contact[i]) continue;
    constrained[3 * i] = 1;
    dvc[3 * i] =
        (pl.point - x_.segment<3>(3 * i)).dot(pl.normal) / h - v_.segment<3>(3 * i).dot(pl.normal);
  }
  std::vector<int> rows;
  for (int r = 0; r < n; ++r)
    if (constrained[r]) rows.push_back(r);
  for (int c : rows)
    for (int k = outer[c]; k < outer[c + 1]; ++k) b[inner[k]] -= val[k] * dvc[c];
  for (int c : rows)
    for (int k = outer[c]; k < outer[c + 1]; ++k)
      val[k] = val[transpose_[k]] = (inner[k] == c) ? 1.0 : 0.0;
  for (int c : rows) {
    b[c] = dvc[c];
    dvGuess_[c] = dvc[c];
  }
  Eigen::VectorXd dv;
  if (settings_.laggedCholesky) {
    // Refresh when CG struggled last step or the constrained DOFs changed (contact; a contact
    // node constrains only its normal DOF, so its set shows here too): a factor with other
    // identity rows is a poor preconditioner.
    if (refactor_ || !factor_ || constrained != factorConstrained_) {
      factorConstrained_ = constrained;
      if (!factor_) {  // the pattern never changes: order and analyse once
        factor_ = std::make_unique<LaggedCholeskyPreconditioner::Factor>();
        factor_->analyzePattern(A_);
      }
      // Nodes with all three DOFs constrained have identity rows: the factor skips them.
      std::vector<char> identityNode(n / 3);
      for (int i = 0; i < n / 3; ++i)
        identityNode[i] = constrained[3 * i] && constrained[3 * i + 1] && constrained[3 * i + 2];
      factorOk_ = factor_->factorize(A_, identityNode);
      ++factorisations_;
      refactor_ = false;
    }
    Eigen::ConjugateGradient<FemModel::SparseMatrix, Eigen::Lower | Eigen::Upper,
                             LaggedCholeskyPreconditioner>
        cg;
    cg.setTolerance(settings_.solverTolerance);
    cg.setMaxIterations(settings_.maxSolverIterations);
    cg.compute(A_);
    cg.preconditioner().setFactor(factorOk_ ? factor_.get() : nullptr);
    dv = cg.solveWithGuess(b, dvGuess_);
    lastIterations_ = static_cast<int>(cg.iterations());
    refactor_ = lastIterations_ > settings_.refactorIterations;
  } else {
    Eigen::ConjugateGradient<FemModel::SparseMatrix, Eigen::Lower | Eigen::Upper> cg;
    cg.setTolerance(settings_.solverTolerance);
    cg.setMaxIterations(settings_.maxSolverIterations);
    cg.compute(A_);
    dv = cg.solveWithGuess(b, dvGuess_);
    lastIterations_ = static_cast<int>(cg.iterations());
  }
  for (int i = 0; i < n / 3; ++i)
    if (contact[i]) dv.segment<3>(3 * i) = basis[i] * dv.segment<3>(3 * i);
  dvGuess_ = dv;
  v_ += dv;
  x_ += h * v_;
  xPrev_ = x_ - h * v_;
}

std::vector<Eigen::Matrix3d> DynamicSimulator::rotateToContactBases(Eigen::VectorXd& b,
                                                                    std::vector<char>& contact) {
  // Each contact node's DOFs are expressed in the basis [n t1 t2] (Q^T A Q, Q^T b), so its
  // normal DOF can be constrained like a kinematic one while the tangential ones stay free.
  const int nodes = model_->mesh().numNodes();
  std::vector<Eigen::Matrix3d> basis(nodes);
  std::vector<char> target(nodes, 0);
  for (const auto& t : targets_) target[t.first] = 1;
  for (const auto& pl : planes_) {
    if (fixed_[pl.node] || target[pl.node]) continue;
    const Eigen::Vector3d& nrm = pl.normal;
    const Eigen::Vector3d t1 =
        (std::abs(nrm.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY())
            .cross(nrm)
            .normalized();
    basis[pl.node] << nrm, t1, nrm.cross(t1);
    contact[pl.node] = 1;
  }
  if (std::find(contact.begin(), contact.end(), 1) == contact.end()) return basis;
  double* val = A_.valuePtr();
  const int* outer = A_.outerIndexPtr();
  const int* inner = A_.innerIndexPtr();
  for (int bi = 0; bi < nodes; ++bi) {
    const int r0 = 3 * bi, len = outer[r0 + 1] - outer[r0];
    for (int off = 0; off < len; off += 3) {
      const int bj = inner[outer[r0] + off] / 3;
      if (!contact[bi] && !contact[bj]) continue;
      Eigen::Matrix3d block;
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c) block(a, c) = val[outer[r0 + a] + off + c];
      if (contact[bi]) block = basis[bi].transpose() * block;
      if (contact[bj]) block = block * basis[bj];
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c) val[outer[r0 + a] + off + c] = block(a, c);
    }
    if (contact[bi]) {
      b.segment<3>(r0) = basis[bi].transpose() * b.segment<3>(r0);
      dvGuess_.segment<3>(r0) = basis[bi].transpose() * dvGuess_.segment<3>(r0);
    }
  }
  return basis;
}

double DynamicSimulator::elasticEnergy(std::vector<double>* perElement) const {
  // Warm-started from the last step's rotations. The energy is stationary in the rotation,
  // so the few iterations of a step (error ~1e-4 rad) change it only at second order.
  // Rotations already refined for this state (updateElasticEnergy) are used as they are.
  if (rotationsCurrent_) return model_->energy(x_, rot_, perElement);
  RotationState rot = rot_;
  model_->updateRotations(x_, rot, settings_.rotationIterations, settings_.rotationTolerance);
  return model_->energy(x_, rot, perElement);
}

double DynamicSimulator::updateElasticEnergy() {
  refreshRotations();
  return model_->energy(x_, rot_);
}

void DynamicSimulator::refreshRotations() {
  if (!rotationsCurrent_)
    model_->updateRotations(x_, rot_, settings_.rotationIterations, settings_.rotationTolerance);
  rotationsCurrent_ = true;
}

double DynamicSimulator::kineticEnergy() const {
  return 0.5 * v_.dot(model_->lumpedMass().cwiseProduct(v_));
}

}  // namespace ompl_deform::fem
