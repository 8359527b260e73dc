// The chord embedding of trajectories (FeatureKind::Chord): values against the line's own
// geometry, its relation to the endpoint embedding, options and model files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "ModelFileTestUtil.h"
#include "Synthetic.h"
#include "ompl_deform/gp/CostModel.h"
#include "ompl_deform/gp/GpError.h"
#include "ompl_deform/gp/TrajectoryFeatures.h"

namespace {

using namespace ompl_deform;
using namespace ompl_deform::gp;
using test::asVersion3;
using test::expectLoadError;
using test::readAll;
using test::replaced;
using test::writeAll;

Eigen::Vector3d onSphere(double th, double ph) {
  return {std::cos(ph) * std::cos(th), std::cos(ph) * std::sin(th), std::sin(ph)};
}

TEST(TrajectoryFeatures, ChordOfAQuarterLine) {
  // From (r, 0, 0) towards (0, r, 0), r = 0.5, 0.3 m travelled.
  const double raw[5] = {0.0, 0.0, M_PI / 2, 0.0, 0.3};
  double f[7];
  TrajectoryFeatures::embedRow(raw, 3, f, FeatureKind::Chord, 0.5);
  const double expected[7] = {0.5, 0.5, 0.0, -0.5, 0.5, 0.0, 0.3 - 0.5 * std::sqrt(0.5)};
  for (int j = 0; j < 7; ++j) EXPECT_NEAR(f[j], expected[j], 1e-15) << j;
  const double raw2[3] = {0.0, M_PI, 1.5};  // 2D diameter, r = 1: 0.5 m past the centre
  double g[5];
  TrajectoryFeatures::embedRow(raw2, 2, g, FeatureKind::Chord, 1.0);
  const double expected2[5] = {0.0, 0.0, -1.0, 0.0, 0.5};
  for (int j = 0; j < 5; ++j) EXPECT_NEAR(g[j], expected2[j], 1e-15) << j;
}

TEST(TrajectoryFeatures, ChordLocatesTheRobotOnItsLine) {
  // The robot after l metres, computed from the line (r u_s + l (u_e - u_s) / |u_e - u_s|),
  // equals r m + s h / |h|, and m is the line's closest point to the centre (m . h = 0).
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> th(0, 2 * M_PI), z(-1, 1), u(0, 1);
  const double r = 0.7;
  for (int i = 0; i < 200; ++i) {
    const double ts = th(rng), ps = std::asin(z(rng)), te = th(rng), pe = std::asin(z(rng));
    const Eigen::Vector3d s = onSphere(ts, ps), e = onSphere(te, pe);
    const double chord = r * (e - s).norm(), l = u(rng) * chord;
    const double raw[5] = {ts, ps, te, pe, l};
    double f[7];
    TrajectoryFeatures::embedRow(raw, 3, f, FeatureKind::Chord, r);
    const Eigen::Vector3d m(f[0], f[1], f[2]), h(f[3], f[4], f[5]);
    const Eigen::Vector3d robot = r * s + l * (e - s).normalized();
    EXPECT_LT((r * m + f[6] * h.normalized() - robot).norm(), 1e-12) << i;
    EXPECT_NEAR(m.dot(h), 0.0, 1e-14) << i;
    EXPECT_NEAR(r * h.norm(), 0.5 * chord, 1e-14) << i;
  }
}

TEST(TrajectoryFeatures, ChordIsALinearMapOfTheEndpoints) {
  // (m, h) = A (u_s, u_e), so kernels stay positive definite; the last feature is l - r |h|.
  for (int dim : {2, 3}) {
    const auto ds = test::syntheticDataSet(50, dim, 11);
    const double r = 0.8;
    const Eigen::MatrixXd ep = TrajectoryFeatures::embed(ds.inputs, dim);
    const Eigen::MatrixXd ch = TrajectoryFeatures::embed(ds.inputs, dim, FeatureKind::Chord, r);
    const int d = dim == 2 ? 2 : 3;
    for (int i = 0; i < ds.size(); ++i) {
      for (int k = 0; k < d; ++k) {
        EXPECT_NEAR(ch(i, k), 0.5 * (ep(i, k) + ep(i, d + k)), 1e-15);
        EXPECT_NEAR(ch(i, d + k), 0.5 * (ep(i, d + k) - ep(i, k)), 1e-15);
      }
      EXPECT_NEAR(ch(i, 2 * d), ep(i, 2 * d) - r * ch.row(i).segment(d, d).norm(), 1e-14);
    }
  }
}

TEST(TrajectoryFeatures, NamesAndErrors) {
  EXPECT_EQ(TrajectoryFeatures::kindFromString("chord"), FeatureKind::Chord);
  EXPECT_EQ(TrajectoryFeatures::toString(FeatureKind::Endpoints), "endpoints");
  EXPECT_THROW(
      {
        try {
          TrajectoryFeatures::kindFromString("midpoint");
        } catch (const GpError& e) {
          EXPECT_NE(std::string(e.what()).find("option 'features'"), std::string::npos);
          throw;
        }
      },
      GpError);
  const auto ds = test::syntheticDataSet(5, 3, 1);
  EXPECT_THROW(TrajectoryFeatures::embed(ds.inputs, 3, FeatureKind::Chord, 0.0), GpError);
}

TEST(TrajectoryFeatures, CostModelDefaultsAndRefusals) {
  const auto d3 = test::syntheticDataSet(120, 3, 2), d2 = test::syntheticDataSet(120, 2, 2);
  CostModelOptions o;
  o.maxTrainSamples = 100;
  o.train.restarts = 1;
  EXPECT_EQ(CostModel::fit(d3, o)->features(), FeatureKind::Chord);  // auto, 3D
  EXPECT_EQ(CostModel::fit(d2, o)->features(), FeatureKind::Endpoints);
  CostModelOptions idw = o;
  idw.strategy = Strategy::InverseDistance;
  EXPECT_EQ(CostModel::fit(d3, idw)->features(), FeatureKind::Endpoints);
  idw.features = "chord";
  EXPECT_THROW(CostModel::fit(d3, idw), GpError);
  CostModelOptions geo = o;
  geo.kernel = "se_geodesic";
  EXPECT_EQ(CostModel::fit(d3, geo)->features(), FeatureKind::Endpoints);
  geo.features = "chord";
  EXPECT_THROW(CostModel::fit(d3, geo), GpError);
  CostModelOptions bad = o;
  bad.features = "sphere";
  EXPECT_THROW(CostModel::fit(d3, bad), GpError);
  CostModelOptions chord2 = o;
  chord2.features = "chord";
  EXPECT_EQ(CostModel::fit(d2, chord2)->features(), FeatureKind::Chord);
}

TEST(TrajectoryFeatures, GpdWithAllNeighborsEqualsGpfOnChordFeatures) {
  const auto train = test::syntheticDataSet(120, 3, 3), q = test::syntheticDataSet(15, 3, 4);
  CostModelOptions o;
  o.features = "chord";
  o.maxTrainSamples = 120;
  o.train.restarts = 1;
  o.strategy = Strategy::Full;
  const auto full = CostModel::fit(train, o);
  o.strategy = Strategy::Decomposition;
  o.neighbors = train.size();
  o.presetKernel = full->kernel().clone();
  o.presetLogNoise = full->logNoise();
  const auto local = CostModel::fit(train, o);
  for (int t = 0; t < q.size(); ++t) {
    const Eigen::VectorXd x = q.inputs.row(t).transpose();
    const Prediction a = full->predict(x), b = local->predict(x);
    EXPECT_NEAR(a.mean, b.mean, 1e-8 * (1 + std::abs(a.mean))) << t;
    EXPECT_NEAR(a.variance, b.variance, 1e-8 * (1 + a.variance)) << t;
  }
}

TEST(TrajectoryFeatures, ModelFilesRecordTheFeatures) {
  const auto train = test::syntheticDataSet(150, 3, 5), q = test::syntheticDataSet(20, 3, 6);
  const std::string path = ::testing::TempDir() + "/model_features.gpm";
  CostModelOptions o;
  o.maxTrainSamples = 150;
  o.train.restarts = 1;
  const auto m = CostModel::fit(train, o);
  ASSERT_EQ(m->features(), FeatureKind::Chord);
  m->write(path);
  const std::string v3 = asVersion3(readAll(path));  // field edits need no header checksum
  const auto r = CostModel::read(path);
  EXPECT_EQ(r->features(), FeatureKind::Chord);
  for (int t = 0; t < q.size(); ++t) {
    const Eigen::VectorXd x = q.inputs.row(t).transpose();
    EXPECT_EQ(m->predict(x).mean, r->predict(x).mean) << t;
    EXPECT_EQ(m->predict(x).variance, r->predict(x).variance) << t;
  }
  // A version 2 file has no features: it is read as endpoints, which changes predictions.
  writeAll(path, replaced(replaced(v3, "ompl_deform_gp_model 3\n", "ompl_deform_gp_model 2\n"),
                          "\"features\":\"chord\",", ""));
  const auto old = CostModel::read(path);
  EXPECT_EQ(old->features(), FeatureKind::Endpoints);
  EXPECT_NE(old->predict(Eigen::VectorXd(q.inputs.row(0).transpose())).mean,
            m->predict(Eigen::VectorXd(q.inputs.row(0).transpose())).mean);
  writeAll(path, replaced(v3, "\"features\":\"chord\",", ""));
  expectLoadError(path, "header field 'features' is missing");
  writeAll(path, replaced(v3, "\"features\":\"chord\"", "\"features\":\"polar\""));
  expectLoadError(path, "header field 'features': option 'features': unknown embedding 'polar'");
  writeAll(path, replaced(v3, "\"radius\":1.0", "\"radius\":-1.0"));
  expectLoadError(path, "header field 'radius' must be a finite number > 0");
  writeAll(path, replaced(v3, "\"kernel_option\":\"nn\"", "\"kernel_option\":\"se_geodesic\""));
  expectLoadError(path, "must be 'endpoints' for an idw or se_geodesic model");
  std::remove(path.c_str());
}

}  // namespace
