#include "ompl_deform/fem/FemModel.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "ompl_deform/fem/FemError.h"

namespace ompl_deform::fem {

using Vector12d = Eigen::Matrix<double, 12, 1>;

namespace {
// Adds a 3x3 block whose rows start at dst, dst + stride, dst + 2 stride (row-major storage).
inline void addBlock(double* dst, int stride, const Eigen::Matrix3d& block) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) dst[r * stride + c] += block(r, c);
}
// Cross-product matrix: skew(v) w = v x w.
inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}
}  // namespace

void extractRotation(const Eigen::Matrix3d& A, Eigen::Quaterniond& q, int maxIterations,
                     double tolerance) {
  for (int it = 0; it < maxIterations; ++it) {
    const Eigen::Matrix3d R = q.toRotationMatrix();
    const Eigen::Vector3d omega =
        (R.col(0).cross(A.col(0)) + R.col(1).cross(A.col(1)) + R.col(2).cross(A.col(2))) /
        (std::abs(R.col(0).dot(A.col(0)) + R.col(1).dot(A.col(1)) + R.col(2).dot(A.col(2))) +
         1e-12);
    const double w2 = omega.squaredNorm();  // squared: no sqrt on the common small-step path
    if (w2 < tolerance * tolerance) break;
    if (w2 < 1e-6) {
      // Small update: first-order quaternion step, then normalise (avoids sin/cos).
      const Eigen::Quaterniond dq(1.0, 0.5 * omega.x(), 0.5 * omega.y(), 0.5 * omega.z());
      q = dq * q;
    } else {
      const double w = std::sqrt(w2);
      q = Eigen::Quaterniond(Eigen::AngleAxisd(w, omega / w)) * q;
    }
    q.normalize();
  }
}

FemModel::FemModel(TetMeshConstPtr mesh, const Material& material, Formulation formulation)
    : mesh_(std::move(mesh)), material_(material), formulation_(formulation) {
  if (!mesh_) throw FemError("FemModel: mesh is null");
  material_.validate();
  const int n = mesh_->numNodes();
  rest_.resize(3 * n);
  for (int i = 0; i < n; ++i) rest_.segment<3>(3 * i) = mesh_->nodes()[i];
  mass_ = Eigen::VectorXd::Zero(3 * n);
  const Eigen::Matrix<double, 6, 6> C = elasticityMatrix();
  lambda_ = C(0, 1);  // C = [lambda + 2 mu, lambda, ...; shear mu] in Voigt form
  mu_ = C(5, 5);
  elements_.resize(mesh_->numTets());
  for (int e = 0; e < mesh_->numTets(); ++e) {
    Element& el = elements_[e];
    el.nodes = mesh_->tets()[e];
    const auto& p = mesh_->nodes();
    Eigen::Matrix3d Dm;
    for (int k = 0; k < 3; ++k) Dm.col(k) = p[el.nodes[k + 1]] - p[el.nodes[0]];
    el.volume = Dm.determinant() / 6.0;
    el.restInverse = Dm.inverse();
    for (int a = 0; a < 4; ++a) el.rest.segment<3>(3 * a) = p[el.nodes[a]];
    // Shape-function gradients: rows of Dm^-1 for nodes 1..3, node 0 is minus their sum.
    Eigen::Matrix<double, 4, 3> grad;
    grad.bottomRows<3>() = el.restInverse;
    grad.row(0) = -el.restInverse.colwise().sum();
    el.B.setZero();
    for (int a = 0; a < 4; ++a) {
      const double bx = grad(a, 0), by = grad(a, 1), bz = grad(a, 2);
      const int c = 3 * a;
      el.B(0, c) = bx;
      el.B(1, c + 1) = by;
      el.B(2, c + 2) = bz;
      el.B(3, c + 1) = bz;
      el.B(3, c + 2) = by;
      el.B(4, c) = bz;
      el.B(4, c + 2) = bx;
      el.B(5, c) = by;
      el.B(5, c + 1) = bx;
    }
    el.K = el.volume * el.B.transpose() * C * el.B;
    el.grad = grad.transpose();
    el.gradDot = (el.volume * mu_) * (grad * grad.transpose());
    const double nodeMass = material_.density * el.volume / 4.0;
    for (int a = 0; a < 4; ++a) mass_.segment<3>(3 * el.nodes[a]).array() += nodeMass;
  }
  buildPattern();
}

Eigen::Matrix<double, 6, 6> FemModel::elasticityMatrix() const {
  const double E = material_.youngsModulus, nu = material_.poissonRatio;
  const double f = E / ((1 + nu) * (1 - 2 * nu));
  Eigen::Matrix<double, 6, 6> C = Eigen::Matrix<double, 6, 6>::Zero();
  C.topLeftCorner<3, 3>().setConstant(nu);
  C.topLeftCorner<3, 3>().diagonal().setConstant(1 - nu);
  C.bottomRightCorner<3, 3>().diagonal().setConstant(0.5 - nu);
  return f * C;
}

void FemModel::buildPattern() {
  const int n = mesh_->numNodes();
  std::vector<std::vector<int>> adjacency(n);
  for (const Element& el : elements_)
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) adjacency[el.nodes[a]].push_back(el.nodes[b]);
  std::vector<Eigen::Triplet<double>> triplets;
  rowStride_.assign(n, 0);
  for (int i = 0; i < n; ++i) {
    auto& adj = adjacency[i];
    std::sort(adj.begin(), adj.end());
    adj.erase(std::unique(adj.begin(), adj.end()), adj.end());
    rowStride_[i] = 3 * static_cast<int>(adj.size());
    for (int j : adj)
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) triplets.emplace_back(3 * i + r, 3 * j + c, 0.0);
  }
  pattern_.resize(3 * n, 3 * n);
  pattern_.setFromTriplets(triplets.begin(), triplets.end());
  pattern_.makeCompressed();
  const int* outer = pattern_.outerIndexPtr();
  const int* inner = pattern_.innerIndexPtr();
  for (Element& el : elements_)
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) {
        const int row = 3 * el.nodes[a], col = 3 * el.nodes[b];
        const int* pos = std::lower_bound(inner + outer[row], inner + outer[row + 1], col);
        el.blockOffset[4 * a + b] = static_cast<int>(pos - inner);
      }
}

RotationState FemModel::identityRotations() const {
  RotationState s;
  s.rotations.assign(elements_.size(), Eigen::Quaterniond::Identity());
  return s;
}

Eigen::Matrix3d FemModel::corotatedStrain(const Eigen::VectorXd& x, const Element& el,
                                          const Eigen::Matrix3d& R) const {
  // Gradient of the corotated displacement U Dm^-1, U = R^T [x_a - x_0] - [X_a - X_0]: edge
  // vectors relative to node 0 (no cancellation far from the origin), and exactly zero at rest.
  Eigen::Matrix3d u;
  const Eigen::Vector3d x0 = x.segment<3>(3 * el.nodes[0]);
  for (int k = 0; k < 3; ++k)
    u.col(k) = R.transpose() * (x.segment<3>(3 * el.nodes[k + 1]) - x0) -
               (el.rest.segment<3>(3 * k + 3) - el.rest.segment<3>(0));
  const Eigen::Matrix3d h = u * el.restInverse;
  return 0.5 * (h + h.transpose());
}

void FemModel::updateRotations(const Eigen::VectorXd& x, RotationState& state, int maxIterations,
                               double tolerance) const {
  if (state.rotations.size() != elements_.size()) state = identityRotations();
  if (formulation_ == Formulation::Linear) return;
  for (size_t e = 0; e < elements_.size(); ++e) {
    const Element& el = elements_[e];
    Eigen::Matrix3d Ds;
    const Eigen::Vector3d x0 = x.segment<3>(3 * el.nodes[0]);
    for (int k = 0; k < 3; ++k) Ds.col(k) = x.segment<3>(3 * el.nodes[k + 1]) - x0;
    extractRotation(Ds * el.restInverse, state.rotations[e], maxIterations, tolerance);
  }
}

void FemModel::elasticForces(const Eigen::VectorXd& x, const RotationState& state,
                             Eigen::VectorXd& f) const {
  f.setZero(numDofs());
  for (size_t e = 0; e < elements_.size(); ++e) {
    const Element& el = elements_[e];
    const Eigen::Matrix3d R = state.rotations[e].toRotationMatrix();
    // K_e u = V sigma g_a per node (B^T C B u without the 12x12 product).
    const Eigen::Matrix3d eps = corotatedStrain(x, el, R);
    Eigen::Matrix3d sigma = (2 * mu_ * el.volume) * eps;
    sigma.diagonal().array() += lambda_ * el.volume * eps.trace();
    const Eigen::Matrix<double, 3, 4> g = R * (sigma * el.grad);
    for (int a = 0; a < 4; ++a) f.segment<3>(3 * el.nodes[a]) -= g.col(a);
  }
}

void FemModel::addStiffnessProduct(const Eigen::VectorXd& v, const RotationState& state,
                                   double scale, Eigen::VectorXd& f) const {
  for (size_t e = 0; e < elements_.size(); ++e) {
    const Element& el = elements_[e];
    const Eigen::Matrix3d R = state.rotations[e].toRotationMatrix();
    Vector12d ve;
    for (int a = 0; a < 4; ++a)
      ve.segment<3>(3 * a) = R.transpose() * v.segment<3>(3 * el.nodes[a]);
    const Vector12d g = el.K * ve;
    for (int a = 0; a < 4; ++a) f.segment<3>(3 * el.nodes[a]) -= scale * (R * g.segment<3>(3 * a));
  }
}

double FemModel::highestFrequency(int iterations) const {
  // Power iteration on the symmetric M^-1/2 K M^-1/2 from a fixed alternating start vector
  // (the highest modes alternate between neighboring nodes).
  const RotationState rot = identityRotations();
  const Eigen::VectorXd sqrtMass = mass_.cwiseSqrt();
  Eigen::VectorXd v(numDofs()), Kv;
  for (int i = 0; i < v.size(); ++i) v[i] = ((i / 3 + i) % 2 ? 1.0 : -1.0) * (1 + 0.1 * (i % 7));
  v.normalize();
  double lambda = 0;
  for (int it = 0; it < iterations; ++it) {
    Kv.setZero(v.size());
    addStiffnessProduct(v.cwiseQuotient(sqrtMass), rot, -1.0, Kv);
    const Eigen::VectorXd w = Kv.cwiseQuotient(sqrtMass);
    lambda = v.dot(w);
    const double norm = w.norm();
    if (!(norm > 0)) break;
    v = w / norm;
  }
  return std::sqrt(std::max(lambda, 0.0));
}

double FemModel::elementEnergy(int e, const Eigen::VectorXd& x, const RotationState& state) const {
  const Element& el = elements_.at(e);
  // 0.5 u^T K_e u = V (mu eps : eps + lambda / 2 tr(eps)^2).
  const Eigen::Matrix3d eps = corotatedStrain(x, el, state.rotations[e].toRotationMatrix());
  return el.volume * (mu_ * eps.squaredNorm() + 0.5 * lambda_ * eps.trace() * eps.trace());
}

double FemModel::energy(const Eigen::VectorXd& x, const RotationState& state,
                        std::vector<double>* perElement) const {
  if (perElement) perElement->resize(elements_.size());
  double total = 0;
  for (int e = 0; e < static_cast<int>(elements_.size()); ++e) {
    const double w = elementEnergy(e, x, state);
    if (perElement) (*perElement)[e] = w;
    total += w;
  }
  return total;
}

void FemModel::assembleStiffness(const RotationState& state, SparseMatrix& K) const {
  if (K.nonZeros() != pattern_.nonZeros() || K.rows() != pattern_.rows())
    throw FemError("assembleStiffness: matrix does not carry the stiffness pattern");
  double* values = K.valuePtr();
  std::fill(values, values + K.nonZeros(), 0.0);
  const bool rotate = formulation_ == Formulation::Corotational;
  for (size_t e = 0; e < elements_.size(); ++e) {
    const Element& el = elements_[e];
    // Isotropic linear tet: K_ab = V (lambda g_a g_b^T + mu g_b g_a^T + mu (g_a . g_b) I), so
    // R K_ab R^T needs only the rotated gradients R g_a (a third of the flops of R K_ab R^T).
    const Eigen::Matrix<double, 3, 4> g =
        rotate ? Eigen::Matrix<double, 3, 4>(state.rotations[e].toRotationMatrix() * el.grad)
               : el.grad;
    const double lv = lambda_ * el.volume, mv = mu_ * el.volume;
    for (int a = 0; a < 4; ++a)
      for (int b = a; b < 4; ++b) {
        const Eigen::Matrix3d outer = g.col(a) * g.col(b).transpose();
        Eigen::Matrix3d block = lv * outer + mv * outer.transpose();
        block.diagonal().array() += el.gradDot(a, b);
        addBlock(values + el.blockOffset[4 * a + b], rowStride_[el.nodes[a]], block);
        if (b != a)
          addBlock(values + el.blockOffset[4 * b + a], rowStride_[el.nodes[b]], block.transpose());
      }
  }
}

void FemModel::assembleTangent(const Eigen::VectorXd& x, const RotationState& state,
                               SparseMatrix& K, bool project) const {
  assembleStiffness(state, K);
  if (formulation_ == Formulation::Linear) return;
  // P = R sigma(S - I) with S = R^T F gives dP = dP_warped + R [(mu I + c G^-1) a]_x, where
  // G = tr(S) I - S, c = lambda tr(S - I) - 2 mu and a = [g_b]_x R^T dx_b is the axial vector
  // of R^T dF - dF^T R (dR = R [G^-1 a]_x). Per node pair the added block is
  // V [R g_a]_x^T (R M R^T) [R g_b]_x with M = mu I + c G^-1 (zero at rest).
  double* values = K.valuePtr();
  for (size_t e = 0; e < elements_.size(); ++e) {
    const Element& el = elements_[e];
    const Eigen::Matrix3d R = state.rotations[e].toRotationMatrix();
    const Eigen::Matrix3d S = corotatedStrain(x, el, R) + Eigen::Matrix3d::Identity();
    const double c = lambda_ * (S.trace() - 3) - 2 * mu_;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(S);
    Eigen::Vector3d m;
    for (int k = 0; k < 3; ++k) {
      const double g = std::max(S.trace() - eig.eigenvalues()[k], 1e-9);
      m[k] = mu_ + c / g;
      if (project) m[k] = std::max(m[k], 0.0);
    }
    const Eigen::Matrix3d Q = R * eig.eigenvectors();
    const Eigen::Matrix3d Mr = el.volume * Q * m.asDiagonal() * Q.transpose();
    const Eigen::Matrix<double, 3, 4> g = R * el.grad;
    std::array<Eigen::Matrix3d, 4> cross;
    for (int a = 0; a < 4; ++a) cross[a] = skew(g.col(a));
    for (int a = 0; a < 4; ++a)
      for (int b = a; b < 4; ++b) {
        const Eigen::Matrix3d block = cross[a].transpose() * Mr * cross[b];
        addBlock(values + el.blockOffset[4 * a + b], rowStride_[el.nodes[a]], block);
        if (b != a)
          addBlock(values + el.blockOffset[4 * b + a], rowStride_[el.nodes[b]], block.transpose());
      }
  }
}

}  // namespace ompl_deform::fem
