#include <gtest/gtest.h>

#include <random>

#include "ompl_deform/estimation/EstimationError.h"
#include "ompl_deform/estimation/PointIndex.h"
#include "ompl_deform/estimation/ProbeModel.h"
#include "ompl_deform/estimation/TrimmedIcp.h"
#include "ompl_deform/fem/BoxMesher.h"

using namespace ompl_deform;
using namespace ompl_deform::estimation;

TEST(PointIndex, NearestMatchesBruteForce) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Eigen::Vector3d> pts(500);
  for (auto& p : pts) p = Eigen::Vector3d(u(rng), u(rng), u(rng));
  PointIndex index(pts);
  for (int q = 0; q < 200; ++q) {
    const Eigen::Vector3d x(u(rng), u(rng), u(rng));
    double best = INFINITY;
    for (const auto& p : pts) best = std::min(best, (p - x).squaredNorm());
    double d;
    const int i = index.nearest(x, d);
    EXPECT_DOUBLE_EQ(d, best);
    EXPECT_DOUBLE_EQ((pts[i] - x).squaredNorm(), best);
  }
  double unused;
  EXPECT_THROW(PointIndex({}).nearest(Eigen::Vector3d::Zero(), unused), EstimationError);
}

TEST(TrimmedIcp, RigidAlignIsExactOnPairs) {
  std::vector<Eigen::Vector3d> a = {{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {0, 0, 3}, {1, 1, 1}};
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  T.pretranslate(Eigen::Vector3d(0.3, -0.2, 0.5));
  std::vector<Eigen::Vector3d> b;
  for (const auto& p : a) b.push_back(T * p);
  EXPECT_TRUE(TrimmedIcp::rigidAlign(a, b).isApprox(T, 1e-12));
}

// A partial, noisy copy of a box surface (top and sides, densely sampled), moved by a known
// rigid transform, is registered back onto the full surface.
TEST(TrimmedIcp, RecoversKnownTransformOfPartialNoisyCopy) {
  auto mesh = std::make_shared<fem::TetMesh>(
      fem::BoxMesher::mesh(Eigen::Vector3d(0.2, 0.3, 0.15), Eigen::Vector3i(4, 6, 3)));
  ProbeModel::Options po;
  po.latticeDivisions = 4;
  const ProbeModel model(mesh, po);
  const PointIndex target(model.surfacePositions(Eigen::VectorXd::Zero(3 * mesh->numNodes())));
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();  // maps the copy back onto the target
  T.rotate(Eigen::AngleAxisd(0.12, Eigen::Vector3d(0.3, -1, 0.5).normalized()));
  T.pretranslate(Eigen::Vector3d(0.015, -0.01, 0.02));
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0, 0.001);
  std::vector<Eigen::Vector3d> source;
  for (const auto& p : target.points())
    if (p.x() > -0.04)  // about two thirds of the surface
      source.push_back(T.inverse() * p + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
  ASSERT_LT(source.size(), target.points().size() * 0.7);
  TrimmedIcp::Options o;
  o.trimRatio = 0.8;
  o.maxIterations = 200;
  const auto r = TrimmedIcp(o).align(source, target);
  const Eigen::AngleAxisd dR(r.transform.rotation() * T.rotation().transpose());
  EXPECT_LT(dR.angle(), 0.005);  // rad
  EXPECT_LT((r.transform.translation() - T.translation()).norm(), 0.002);
  EXPECT_LT(r.trimmedMse, 3 * 0.001 * 0.001);
  // Without registration the copy is far off.
  double d, far = 0;
  for (const auto& p : source) {
    target.nearest(p, d);
    far += d;
  }
  EXPECT_GT(far / source.size(), 10 * r.trimmedMse);
}

TEST(TrimmedIcp, RejectsBadInput) {
  const PointIndex target({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  EXPECT_THROW(TrimmedIcp().align({}, target), EstimationError);
  EXPECT_THROW(TrimmedIcp().align({{NAN, 0, 0}}, target), EstimationError);
  TrimmedIcp::Options o;
  o.trimRatio = 0;
  EXPECT_THROW(TrimmedIcp{o}, EstimationError);
}
