#include <gtest/gtest.h>

#include "EstimationTestUtil.h"
#include "ompl_deform/estimation/EstimationError.h"

using namespace ompl_deform;
using namespace ompl_deform::estimation;
using namespace ompl_deform::estimation::test;

TEST(ProbeModel, FixesTheTableAndObservesTheRest) {
  const auto model = cube(3, 3);
  for (int v : model->fixedNodes()) EXPECT_NEAR(model->mesh().nodes()[v].z(), 0, 1e-12);
  EXPECT_EQ(model->fixedNodes().size(), 16u);  // 4 x 4 bottom nodes
  // 5 faces of 9 squares, 2 triangles each, one interior point each, plus the surface nodes
  // of those faces: all 56 surface nodes but the 4 inner ones of the bottom.
  EXPECT_EQ(model->surfacePoints().size(), 5u * 9 * 2 + 52);
  const auto rest = model->surfacePositions(Eigen::VectorXd::Zero(model->mesh().numNodes() * 3));
  for (const auto& p : rest) EXPECT_GT(p.z() + 1e-12, 0);
}

// The elasticity matrix derivative is written with the Lame parameters; the model's own C
// (fem) must equal lambda C_lambda + mu C_mu for the derivative to be that of K.
TEST(ProbeModel, StiffnessNuDerivativeMatchesFiniteDifferenceOfK) {
  const auto model = cube(2, 2);
  const int n = model->mesh().numNodes();
  Eigen::VectorXd Q = Eigen::VectorXd::Random(3 * n) * 1e-3;
  const double E = 1e4, nu = 0.3, h = 1e-6;
  auto KQ = [&](double v) {
    const auto m = model->femModel(E, v);
    Eigen::VectorXd f;
    m->elasticForces(m->restPositions() + Q, m->identityRotations(), f);
    return Eigen::VectorXd(-f);
  };
  const Eigen::VectorXd fd = (KQ(nu + h) - KQ(nu - h)) / (2 * h);
  const Eigen::VectorXd exact = model->stiffnessNuDerivativeTimes(E, nu, Q);
  EXPECT_LT((fd - exact).norm(), 1e-6 * exact.norm());
}

TEST(ProbeModel, ExactSensitivitiesEqualFiniteDifferences) {
  const auto model = cube(3, 3);
  const int node = model->contactNode(topCentre(), "test");
  const Eigen::Vector3d f(0, 0, -10);
  const double E = 1e4, nu = 0.3;
  const Eigen::VectorXd Q = model->displacement(E, nu, node, f);
  // dQ/dnu
  const double h = 1e-5;
  const Eigen::VectorXd fdNu =
      (model->displacement(E, nu + h, node, f) - model->displacement(E, nu - h, node, f)) / (2 * h);
  const Eigen::VectorXd dNu = model->nuSensitivity(E, nu, Q);
  EXPECT_GT(dNu.norm(), 1e-3 * Q.norm());
  EXPECT_LT((fdNu - dNu).norm(), 1e-5 * dNu.norm());
  // dQ/dE = -Q / E
  const double hE = 1e-3 * E;
  const Eigen::VectorXd fdE =
      (model->displacement(E + hE, nu, node, f) - model->displacement(E - hE, nu, node, f)) /
      (2 * hE);
  EXPECT_LT((fdE + Q / E).norm(), 1e-5 * (Q / E).norm());
  // The cached factorisation agrees with fem::StaticSolver, also for the sensitivity.
  Eigen::VectorXd loads = Eigen::VectorXd::Zero(Q.size());
  loads.segment<3>(3 * node) = f;
  EXPECT_LT((model->solveLoads(E, nu, loads) - Q).norm(), 1e-9 * Q.norm());
  EXPECT_LT((model->contactLoad(model->mesh().nodes()[node], f, "test") - loads).norm(), 1e-12);
  // Fixed nodes do not move.
  for (int v : model->fixedNodes()) EXPECT_EQ(dNu.segment<3>(3 * v).norm(), 0);
}

TEST(ProbeModel, RejectsBadSamplesNamingTheRecord) {
  const auto model = cube(3, 3);
  Sample good = samples(model, {10})[0];
  good.name = "rec-7";
  EXPECT_NO_THROW(model->checkSample(good));
  auto expectError = [&](Sample s, const std::string& part) {
    try {
      model->checkSample(s);
      ADD_FAILURE() << "no error for " << part;
    } catch (const EstimationError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("rec-7"), std::string::npos) << what;
      EXPECT_NE(what.find(part), std::string::npos) << what;
    }
  };
  Sample s = good;
  s.points[5].y() = NAN;
  expectError(s, "point 6 is not finite");
  s = good;
  s.points.clear();
  expectError(s, "no observed points");
  s = good;
  s.contact = Eigen::Vector3d(0, 0, 0.5);
  expectError(s, "does not lie on the object's surface");
  s = good;
  s.force.setZero();
  expectError(s, "force is zero");
  s = good;
  s.force = -s.force;  // pulling the top up
  expectError(s, "does not push into the object");
  s = good;
  s.force.x() = NAN;
  expectError(s, "force is not finite");
}

// A contact point between nodes spreads the force over the nearest triangle's nodes.
TEST(ProbeModel, ContactLoadIsBarycentric) {
  const auto model = cube(3, 3);
  const Eigen::Vector3d c(0.01, -0.02, 0.2), f(0, 0, -6);
  const Eigen::VectorXd loads = model->contactLoad(c, f, "test");
  Eigen::Vector3d total = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  int loaded = 0;
  for (int i = 0; i < model->mesh().numNodes(); ++i) {
    const Eigen::Vector3d fi = loads.segment<3>(3 * i);
    if (fi.norm() == 0) continue;
    ++loaded;
    total += fi;
    moment += (model->mesh().nodes()[i] - c).cross(fi);
  }
  EXPECT_EQ(loaded, 3);
  EXPECT_LT((total - f).norm(), 1e-12);
  EXPECT_LT(moment.norm(), 1e-12);  // applied at c
}
