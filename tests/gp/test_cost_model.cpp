#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>

#include "ModelFileTestUtil.h"
#include "Synthetic.h"
#include "ompl_deform/gp/CostModel.h"
#include "ompl_deform/gp/GpError.h"
#include "ompl_deform/gp/Metrics.h"

using namespace ompl_deform;
using namespace ompl_deform::gp;

namespace {

using ompl_deform::gp::test::readAll;
using ompl_deform::gp::test::writeAll;

CostModelOptions options(const std::string& kernel, Strategy s, int m) {
  CostModelOptions o;
  o.kernel = kernel;
  o.strategy = s;
  o.neighbors = m;
  o.train.restarts = 2;
  return o;
}

Scores evaluate(const CostModel& model, const dataset::DataSet& test) {
  Eigen::VectorXd mean, var;
  model.predictBatch(test.inputs, mean, var);
  return Metrics::score(test.costs, mean, var, model.trainingMean(), model.trainingVariance());
}

using ompl_deform::gp::test::expectLoadError;

}  // namespace

TEST(CostModel, GpdWithAllNeighborsEqualsGpf) {
  // Noisy targets keep K well conditioned, so both orderings agree to rounding.
  const auto train = test::syntheticDataSet(200, 2, 1, 0, 0.05);
  const auto q = test::syntheticDataSet(30, 2, 2);
  for (const auto& kernel : {"se", "nn"}) {
    const auto full = CostModel::fit(train, options(kernel, Strategy::Full, 1));
    const auto local = CostModel::fit(train, options(kernel, Strategy::Decomposition, 200));
    ASSERT_TRUE(full->kernel().logParams().isApprox(local->kernel().logParams()));
    for (int t = 0; t < q.size(); ++t) {
      const Prediction a = full->predict(q.inputs.row(t).transpose().eval());
      const Prediction b = local->predict(q.inputs.row(t).transpose().eval());
      EXPECT_NEAR(a.mean, b.mean, 1e-6 * (1 + a.mean)) << kernel;
      EXPECT_NEAR(a.variance, b.variance, 1e-6 * (1 + a.variance)) << kernel;
    }
  }
}

TEST(CostModel, ZeroCostsExcludedAndPredictionsNonNegative) {
  const auto train = test::syntheticDataSet(300, 2, 3, 3);
  const auto m = CostModel::fit(train, options("se", Strategy::Decomposition, 25));
  EXPECT_EQ(m->size(), 200);
  const auto q = test::syntheticDataSet(200, 2, 4);
  Eigen::VectorXd mean, var;
  m->predictBatch(q.inputs, mean, var, 2);
  EXPECT_GE(mean.minCoeff(), 0.0);
  EXPECT_GT(var.minCoeff(), 0.0);
  EXPECT_TRUE(mean.allFinite() && var.allFinite());
  for (int t = 0; t < q.size(); ++t) {
    const Prediction p = m->predict(q.inputs.row(t).transpose().eval());
    EXPECT_DOUBLE_EQ(p.mean, mean[t]);
    EXPECT_DOUBLE_EQ(p.variance, var[t]);
  }
}

TEST(CostModel, GpdNnBeatsIdwOnSmoothCost) {
  // Real curtain/foam data sets come with `ompl-deform generate`; this is the synthetic stand-in.
  const auto train = test::syntheticDataSet(1500, 2, 11);
  const auto testSet = test::syntheticDataSet(300, 2, 12);
  const auto nn = CostModel::fit(train, options("nn", Strategy::Decomposition, 50));
  const auto idw = CostModel::fit(train, options("nn", Strategy::InverseDistance, 10));
  const Scores a = evaluate(*nn, testSet), b = evaluate(*idw, testSet);
  EXPECT_LT(a.smse, 0.2);
  EXPECT_LT(a.smse, b.smse);
  EXPECT_LT(a.msll, 0.0);
}

TEST(CostModel, ModelFileRoundTrip) {
  const auto train = test::syntheticDataSet(150, 3, 5);
  const auto q = test::syntheticDataSet(20, 3, 6);
  const std::string path = ::testing::TempDir() + "/model_rt.gpm";
  for (Strategy s : {Strategy::Full, Strategy::Decomposition, Strategy::LocalOptimisation,
                     Strategy::InverseDistance}) {
    const auto m = CostModel::fit(train, options("nn", s, 20));
    m->write(path);
    const auto r = CostModel::read(path, "synthetic");
    EXPECT_EQ(r->strategy(), s);
    EXPECT_EQ(r->dataChecksum(), train.checksum());
    for (int t = 0; t < q.size(); ++t) {
      const Prediction a = m->predict(q.inputs.row(t).transpose().eval());
      const Prediction b = r->predict(q.inputs.row(t).transpose().eval());
      EXPECT_NEAR(a.mean, b.mean, 1e-9 * (1 + a.mean)) << toString(s);
      EXPECT_NEAR(a.variance, b.variance, 1e-9 * (1 + a.variance)) << toString(s);
    }
  }
  std::remove(path.c_str());
}

TEST(CostModel, ModelFileRejections) {
  const auto train = test::syntheticDataSet(100, 2, 7);
  const std::string path = ::testing::TempDir() + "/model_bad.gpm";
  CostModel::fit(train, options("se", Strategy::Full, 10))->write(path);
  const std::string good = readAll(path);
  expectLoadError(path, "trained on object 'synthetic', expected 'curtain'", "curtain");
  writeAll(path, good.substr(0, good.size() / 2));
  expectLoadError(path, "truncated");
  writeAll(path, good.substr(0, good.size() - 2));
  expectLoadError(path, "truncated");
  writeAll(path, good.substr(0, 30));
  expectLoadError(path, "truncated");
  std::string v7 = good;
  v7.replace(v7.find("\n") - 2, 3, " 7\n");
  writeAll(path, v7);
  expectLoadError(path, "version 7, this build reads 1 to 4");
  writeAll(path, "ompl_deform_dataset 1\n{}\n");
  expectLoadError(path, "not an ompl_deform GP model");
  std::string flipped = good;
  flipped[flipped.size() - 40] ^= 0x55;
  writeAll(path, flipped);
  expectLoadError(path, "checksum");
  std::remove(path.c_str());
}

TEST(Metrics, TrivialModelScoresZeroMsllAndUnitSmse) {
  Eigen::VectorXd y(4), m(4), v(4);
  y << 1, 2, 3, 4;
  m.setConstant(2.5);
  v.setConstant(1.25);
  const Scores s = Metrics::score(y, m, v, 2.5, 1.25);
  EXPECT_NEAR(s.smse, 1.0, 1e-12);
  EXPECT_NEAR(s.msll, 0.0, 1e-12);
  EXPECT_NEAR(s.mae, 1.0, 1e-12);
  const Interval ci = Metrics::interval({1, 2, 3});
  EXPECT_NEAR(ci.mean, 2.0, 1e-12);
  EXPECT_NEAR(ci.halfWidth, 4.303 * 1.0 / std::sqrt(3.0), 1e-9);
}
