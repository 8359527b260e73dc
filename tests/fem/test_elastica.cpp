// Large-deflection statics: the corotational cantilever against the elastica, the consistent
// tangent against finite differences, and Newton's quadratic convergence.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "FemTestUtil.h"

namespace ompl_deform::fem {
namespace {
using test::bar;
using test::material;
using test::nodesOnPlane;

/** Tip of the elastica of a cantilever of length 1 under a dead tip load with P L^2 / EI = k:
    EI theta'' = -P cos(theta), theta(0) = 0, theta'(1) = 0 (no moment at the tip), solved by
    bisection on theta'(0) with RK4. Returns (L - x_tip, deflection) / L. */
Eigen::Vector2d elasticaTip(double k) {
  constexpr int kSteps = 4000;
  // Integrates (theta, theta', x, z) from s = 0 to 1; returns theta'(1) and the tip.
  auto shoot = [&](double kappa0, Eigen::Vector2d& tip) {
    Eigen::Vector4d y(0, kappa0, 0, 0);
    auto f = [&](const Eigen::Vector4d& v) {
      return Eigen::Vector4d(v[1], -k * std::cos(v[0]), std::cos(v[0]), std::sin(v[0]));
    };
    const double h = 1.0 / kSteps;
    for (int i = 0; i < kSteps; ++i) {
      const Eigen::Vector4d k1 = f(y), k2 = f(y + 0.5 * h * k1), k3 = f(y + 0.5 * h * k2),
                            k4 = f(y + h * k3);
      y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    tip = Eigen::Vector2d(1 - y[2], y[3]);
    return y[1];
  };
  // theta'(0) = k x_tip lies in (0, k]; theta'(1) < 0 at 0 and >= 0 at k.
  double lo = 0, hi = k;
  Eigen::Vector2d tip;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (shoot(mid, tip) < 0 ? lo : hi) = mid;
  }
  shoot(0.5 * (lo + hi), tip);
  return tip;
}

TEST(Elastica, ShootingReferenceMatchesKnownLimits) {
  // Small load: beam theory k / 3; k = 1: 0.3017 L down, 0.0566 L in (Bisshopp & Drucker 1945).
  EXPECT_NEAR(elasticaTip(1e-3)[1], 1e-3 / 3, 1e-8);
  const Eigen::Vector2d t1 = elasticaTip(1.0);
  EXPECT_NEAR(t1[1], 0.3017, 2e-4);
  EXPECT_NEAR(t1[0], 0.0566, 2e-4);
}

struct Cantilever {
  double b;  // square cross-section side; length 1, E = 1e6, nu = 0
  TetMeshConstPtr mesh;
  std::vector<int> tip;
  Cantilever(double side, int cells)
      : b(side), mesh(bar(1.0, side, side, {cells, 2, 2})), tip(nodesOnPlane(*mesh, 0, 1.0)) {}
  double EI() const { return 1e6 * std::pow(b, 4) / 12; }
  StaticSolver::Result solve(Formulation f, double P) const {
    auto model = std::make_shared<FemModel>(mesh, material(1e6, 0.0), f);
    StaticSolver solver(model);
    solver.fixNodes(nodesOnPlane(*mesh, 0, 0.0));
    test::applyLoad(solver, test::faceLoad(*mesh, 0, 1.0, {0, 0, -P}));
    return solver.solve();
  }
  // Mean tip displacement (inward, downward) / L.
  Eigen::Vector2d tipOf(const Eigen::VectorXd& u) const {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (int v : tip) sum += Eigen::Vector2d(-u[3 * v], -u[3 * v + 2]);
    return sum / tip.size();
  }
};

TEST(Elastica, CorotationalCantileverFollowsTheElasticaUpToTenTimesTheBeamLoad) {
  // Two cantilevers of cubic cells, L / b = 20 and 40, two cells through the thickness.
  const Cantilever beams[] = {Cantilever(0.05, 40), Cantilever(0.025, 80)};
  // Deviation from the elastica beyond the calibrated EI: finite thickness (root strain
  // kappa b / 2 reaches 12 % and 6 % at P L^2 / EI = 10, where the corotated material is no
  // longer linear in curvature) and shear; both shrink with b^2.
  const double tolerance[] = {4e-3, 1.5e-3};
  double deviationAtTen[2] = {0, 0};
  for (int m = 0; m < 2; ++m) {
    const Cantilever& c = beams[m];
    // Linear tets with two cells through the thickness are stiff in bending (about 55 %):
    // the effective EI of the mesh comes from its small-load deflection P L^3 / (3 EI_eff).
    const double pSmall = 1e-3 * c.EI();
    const double EIeff =
        pSmall / (3 * c.tipOf(c.solve(Formulation::Linear, pSmall).displacement)[1]);
    EXPECT_GT(EIeff, c.EI());
    EXPECT_LT(EIeff, 2 * c.EI());
    for (double k : {2.5, 5.0, 10.0}) {
      const double P = k * c.EI();
      const auto r = c.solve(Formulation::Corotational, P);
      const Eigen::Vector2d fem = c.tipOf(r.displacement), ref = elasticaTip(P / EIeff);
      std::cout << "L/b = " << 1 / c.b << ", P L^2/EI = " << k << ": FEM tip (" << fem[0] << ", "
                << fem[1] << ") L, elastica (" << ref[0] << ", " << ref[1] << ") L; "
                << r.iterations << " Newton iterations in " << r.loadSteps
                << " load steps; last step's relative residuals";
      for (double res : r.residuals) std::cout << " " << res;
      std::cout << "\n";
      EXPECT_NEAR(fem[1], ref[1], tolerance[m]) << "L/b = " << 1 / c.b << ", k = " << k;
      EXPECT_NEAR(fem[0], ref[0], tolerance[m]) << "L/b = " << 1 / c.b << ", k = " << k;
      if (k == 10.0) deviationAtTen[m] = (fem - ref).norm();
      EXPECT_LT(r.relativeResidual, 1e-9);
      // Quadratic convergence: the last load step takes few iterations, and once the residual
      // is below 1e-3 each step at least squares it (up to a constant), down to the round-off
      // floor of the internal forces (about 1e-10 of these small loads). A linearly converging
      // iteration (ratio 0.3-0.9) fails this.
      EXPECT_LE(r.residuals.size() - 1, 10u) << "k = " << k;
      for (size_t i = 0; i + 1 < r.residuals.size(); ++i) {
        if (r.residuals[i] < 1e-3 && r.residuals[i + 1] > 1e-9) {
          EXPECT_LT(r.residuals[i + 1], 1e3 * r.residuals[i] * r.residuals[i])
              << "k = " << k << ", iteration " << i;
        }
      }
    }
  }
  // The deviation is the beam's thickness, not the solver: halving b cuts it at least twofold.
  EXPECT_LT(deviationAtTen[1], 0.5 * deviationAtTen[0]);
}

TEST(Elastica, ConsistentTangentMatchesFiniteDifferencesOfTheForces) {
  auto mesh = std::make_shared<TetMesh>(BoxMesher::mesh({1, 0.5, 0.5}, {2, 1, 1}));
  const FemModel model(mesh, material(1e5, 0.3), Formulation::Corotational);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise;
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.8, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Eigen::VectorXd x = model.restPositions();
  for (int i = 0; i < mesh->numNodes(); ++i)
    x.segment<3>(3 * i) = R * (1.1 * x.segment<3>(3 * i)) +
                          0.05 * Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  RotationState rot = model.identityRotations();
  model.updateRotations(x, rot, 100);
  FemModel::SparseMatrix K = model.stiffnessPattern(), Kw = K;
  model.assembleTangent(x, rot, K);
  model.assembleStiffness(rot, Kw);
  Eigen::MatrixXd fd(x.size(), x.size());
  const double h = 1e-6;
  for (int j = 0; j < x.size(); ++j) {
    Eigen::VectorXd xp = x, xm = x, fp, fm;
    xp[j] += h;
    xm[j] -= h;
    RotationState rp = rot, rm = rot;
    model.updateRotations(xp, rp, 100);
    model.updateRotations(xm, rm, 100);
    model.elasticForces(xp, rp, fp);
    model.elasticForces(xm, rm, fm);
    fd.col(j) = -(fp - fm) / (2 * h);
  }
  const Eigen::MatrixXd Kd(K), Kwd(Kw);
  EXPECT_LT((Kd - fd).norm(), 1e-8 * fd.norm());
  EXPECT_GT((Kwd - fd).norm(), 1e-2 * fd.norm());  // the warped stiffness is not the tangent
  EXPECT_LT((Kd - Kd.transpose()).norm(), 1e-12 * fd.norm());
  // The projected tangent is positive semi-definite per tet on top of the warped stiffness.
  FemModel::SparseMatrix Kp = K;
  model.assembleTangent(x, rot, Kp, true);
  const Eigen::MatrixXd diff = Eigen::MatrixXd(Kp) - Kwd;
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(diff).eigenvalues().minCoeff(),
            -1e-9 * fd.norm());
}

TEST(Elastica, TangentEqualsWarpedStiffnessAtRestAndForLinearTets) {
  auto mesh = std::make_shared<TetMesh>(BoxMesher::mesh({1, 0.5, 0.5}, {2, 1, 1}));
  for (Formulation f : {Formulation::Linear, Formulation::Corotational}) {
    const FemModel model(mesh, material(1e5, 0.3), f);
    FemModel::SparseMatrix K = model.stiffnessPattern(), Kw = K;
    const RotationState rot = model.identityRotations();
    model.assembleTangent(model.restPositions(), rot, K);
    model.assembleStiffness(rot, Kw);
    EXPECT_LT((Eigen::MatrixXd(K) - Eigen::MatrixXd(Kw)).norm(),
              1e-12 * Eigen::MatrixXd(Kw).norm());
  }
}

}  // namespace
}  // namespace ompl_deform::fem
