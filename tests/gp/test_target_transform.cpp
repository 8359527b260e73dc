// Log target transform of CostModel: back-transform against quadrature and Monte Carlo, model
// files with a transform (bitwise round trip, version 1 files, bad headers), and a heavy-tailed
// cost on which the log target must beat raw costs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <numeric>
#include <random>

#include "ModelFileTestUtil.h"
#include "Synthetic.h"
#include "ompl_deform/gp/CostModel.h"
#include "ompl_deform/gp/GpError.h"
#include "ompl_deform/gp/Metrics.h"
#include "ompl_deform/gp/TargetTransform.h"

using namespace ompl_deform;
using namespace ompl_deform::gp;

namespace {

using ompl_deform::gp::test::readAll;
using ompl_deform::gp::test::writeAll;

using ompl_deform::gp::test::asVersion3;
using ompl_deform::gp::test::expectLoadError;
using ompl_deform::gp::test::replaced;

/* E[f(z)] for z ~ N(m, s2) by composite Simpson on m +- 14 s (2,000 intervals). */
template <class F>
double gaussianExpectation(double m, double s2, F f) {
  const double s = std::sqrt(s2), a = m - 14 * s, b = m + 14 * s;
  const int n = 2000;
  const double h = (b - a) / n;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double z = a + i * h, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    sum += w * f(z) * std::exp(-0.5 * (z - m) * (z - m) / s2) / std::sqrt(2 * M_PI * s2);
  }
  return sum * h / 3;
}

/* Heavy-tailed cost y = exp(3 sin(theta_s)) (1 + 0.2 l) with 5 % multiplicative noise over 2D
   trajectory inputs [theta_s, theta_e, l], four rows per trajectory id. */
dataset::DataSet heavyTailed(int n, unsigned seed) {
  dataset::DataSet ds = test::syntheticDataSet(n, 2, seed);
  std::mt19937 rng(seed + 100);
  std::normal_distribution<double> nd;
  for (int i = 0; i < n; ++i)
    ds.costs[i] =
        std::exp(3 * std::sin(ds.inputs(i, 0)) + 0.05 * nd(rng)) * (1 + 0.2 * ds.inputs(i, 2));
  return ds;
}

CostModelOptions options(const std::string& target, Strategy s = Strategy::Decomposition) {
  CostModelOptions o;
  o.kernel = "nn";
  o.strategy = s;
  o.neighbors = 20;
  o.target = target;
  o.train.restarts = 1;
  o.maxTrainSamples = 300;
  return o;
}

}  // namespace

TEST(TargetTransform, BackTransformMatchesQuadrature) {
  const double c = 2.5;
  const TargetTransform mean(TargetTransform::Kind::Log, c, TargetTransform::BackTransform::Mean);
  const TargetTransform median(TargetTransform::Kind::Log, c);
  for (double m : {-1.0, 0.0, 0.7, 2.0})
    for (double s2 : {1e-4, 0.05, 0.5, 2.0}) {
      auto cost = [&](double z) { return c * std::expm1(z); };
      const double e1 = gaussianExpectation(m, s2, cost);
      const double e2 = gaussianExpectation(m, s2, [&](double z) { return cost(z) * cost(z); });
      const Prediction p = mean.backward(m, s2), q = median.backward(m, s2);
      EXPECT_NEAR(p.mean, e1, 1e-9 * (1 + std::abs(e1))) << m << " " << s2;
      EXPECT_NEAR(p.variance, e2 - e1 * e1, 1e-7 * (1 + e2)) << m << " " << s2;
      EXPECT_DOUBLE_EQ(q.variance, p.variance);
      // The median back-transform is the point with half of the mass of z below it.
      const double below =
          gaussianExpectation(m, s2, [&](double z) { return cost(z) <= q.mean ? 1.0 : 0.0; });
      EXPECT_NEAR(below, 0.5, 2e-3) << m << " " << s2;
    }
  const TargetTransform none;
  EXPECT_EQ(none.backward(-0.3, 0.2).mean, -0.3);
  EXPECT_EQ(none.backward(-0.3, 0.2).variance, 0.2);
  EXPECT_EQ(none.forward(4.0), 4.0);
  EXPECT_DOUBLE_EQ(median.forward(5.0), std::log(3.0));
}

TEST(TargetTransform, BackTransformMatchesMonteCarlo) {
  const double c = 0.8, m = 0.4, s2 = 0.3;
  std::mt19937_64 rng(42);
  std::normal_distribution<double> nd(m, std::sqrt(s2));
  const int n = 400000;
  std::vector<double> y(n);
  double sum = 0, sum2 = 0;
  for (double& v : y) {
    v = c * std::expm1(nd(rng));
    sum += v;
    sum2 += v * v;
  }
  const double mc = sum / n, var = sum2 / n - mc * mc;
  std::nth_element(y.begin(), y.begin() + n / 2, y.end());
  const Prediction p =
      TargetTransform(TargetTransform::Kind::Log, c, TargetTransform::BackTransform::Mean)
          .backward(m, s2);
  const Prediction q = TargetTransform(TargetTransform::Kind::Log, c).backward(m, s2);
  EXPECT_NEAR(p.mean, mc, 0.01 * p.mean);
  EXPECT_NEAR(p.variance, var, 0.03 * p.variance);
  EXPECT_NEAR(q.mean, y[n / 2], 0.01 * q.mean);
}

TEST(TargetTransform, ScaleIsMedianOfNonZeroCostsAndOptionsAreChecked) {
  Eigen::VectorXd y(6);
  y << 0, 4, 1, 0, 3, 2;
  EXPECT_DOUBLE_EQ(TargetTransform::fit("log", "median", y).scale(), 2.5);
  EXPECT_DOUBLE_EQ(TargetTransform::fit("log", "mean", y, 7.0).scale(), 7.0);
  EXPECT_EQ(TargetTransform::fit("none", "median", y).kind(), TargetTransform::Kind::None);
  auto expectError = [](auto f, const std::string& fragment) {
    try {
      f();
      FAIL() << "expected an error containing '" << fragment << "'";
    } catch (const GpError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expectError([&] { TargetTransform::fit("sqrt", "median", y); }, "option 'target'");
  expectError([&] { TargetTransform::fit("log", "mode", y); }, "option 'back_transform'");
  expectError([&] { TargetTransform::fit("log", "median", Eigen::VectorXd::Zero(3)); },
              "no training cost is positive");
  const auto data = test::syntheticDataSet(100, 2, 1);
  expectError([&] { CostModel::fit(data, options("log", Strategy::InverseDistance)); },
              "option 'target' = 'log' applies to the GP strategies");
}

TEST(TargetTransform, ZeroCostsExcludedAndPredictionsNonNegative) {
  const auto train = test::syntheticDataSet(300, 2, 3, 3);
  const auto m = CostModel::fit(train, options("log"));
  EXPECT_EQ(m->size(), 200);
  std::vector<double> pos;
  for (int i = 0; i < train.size(); ++i)
    if (train.costs[i] > 0) pos.push_back(train.costs[i]);
  std::sort(pos.begin(), pos.end());
  EXPECT_DOUBLE_EQ(m->target().scale(), 0.5 * (pos[99] + pos[100]));
  // Training statistics stay in cost units (the trivial model of the metrics).
  EXPECT_NEAR(m->trainingMean(), std::accumulate(pos.begin(), pos.end(), 0.0) / 200, 1e-12);
  const auto q = test::syntheticDataSet(200, 2, 4);
  Eigen::VectorXd mean, var;
  m->predictBatch(q.inputs, mean, var, 2);
  EXPECT_GE(mean.minCoeff(), 0.0);
  EXPECT_GT(var.minCoeff(), 0.0);
  EXPECT_TRUE(mean.allFinite() && var.allFinite());
  // Kept zero rows are trained on (z = 0) but do not move c.
  CostModelOptions o = options("log");
  o.excludeZeroCosts = false;
  const auto all = CostModel::fit(train, o);
  EXPECT_EQ(all->size(), 300);
  EXPECT_DOUBLE_EQ(all->target().scale(), m->target().scale());
}

TEST(TargetTransform, LogTargetBeatsRawCostsOnHeavyTailedCost) {
  const auto train = heavyTailed(400, 21), test = heavyTailed(300, 22);
  auto smse = [&](const std::string& target, const std::string& back) {
    CostModelOptions o = options(target);
    o.backTransform = back;
    // The synthetic cost is noiseless: let sigma_n go below the default floor, which is set
    // for simulated costs (TrainOptions::minNoiseRatio) and caps both models near sMSE 0.002.
    o.train.minNoiseRatio = 1e-3;
    const auto m = CostModel::fit(train, o);
    Eigen::VectorXd mean, var;
    m->predictBatch(test.inputs, mean, var, 2);
    return Metrics::score(test.costs, mean, var, m->trainingMean(), m->trainingVariance()).smse;
  };
  const double none = smse("none", "median"), logMedian = smse("log", "median"),
               logMean = smse("log", "mean");
  RecordProperty("smse_none", std::to_string(none));
  RecordProperty("smse_log_median", std::to_string(logMedian));
  RecordProperty("smse_log_mean", std::to_string(logMean));
  EXPECT_LT(logMedian, 0.7 * none) << "none " << none << ", log " << logMedian;
  EXPECT_LT(logMean, 0.7 * none) << "none " << none << ", log (mean) " << logMean;
}

TEST(TargetTransform, ModelFileRoundTripIsBitwise) {
  const auto train = test::syntheticDataSet(150, 3, 5);
  const auto q = test::syntheticDataSet(20, 3, 6);
  const std::string path = ::testing::TempDir() + "/model_target.gpm";
  for (Strategy s : {Strategy::Full, Strategy::Decomposition, Strategy::LocalOptimisation}) {
    CostModelOptions o = options("log", s);
    o.backTransform = s == Strategy::Full ? "mean" : "median";
    const auto m = CostModel::fit(train, o);
    m->write(path);
    const std::string text = readAll(path);
    EXPECT_EQ(text.rfind("ompl_deform_gp_model 4\n", 0), 0u);
    EXPECT_NE(text.find("\"target\":{\"back_transform\":\"" + o.backTransform + "\",\"scale\":"),
              std::string::npos);
    const auto r = CostModel::read(path, "synthetic");
    EXPECT_EQ(r->target().kind(), TargetTransform::Kind::Log);
    EXPECT_EQ(r->target().backTransform(), m->target().backTransform());
    EXPECT_EQ(r->target().scale(), m->target().scale());
    EXPECT_EQ(r->trainingMean(), m->trainingMean());
    for (int t = 0; t < q.size(); ++t) {
      const Prediction a = m->predict(q.inputs.row(t).transpose().eval()),
                       b = r->predict(q.inputs.row(t).transpose().eval());
      EXPECT_EQ(a.mean, b.mean) << toString(s) << " row " << t;
      EXPECT_EQ(a.variance, b.variance) << toString(s) << " row " << t;
    }
  }
  std::remove(path.c_str());
}

TEST(TargetTransform, VersionOneFilesLoadAsTargetNone) {
  // The first release's curtain demo model, a version 1 file kept as a fixture.
  const auto demo =
      CostModel::read(std::string(OMPL_DEFORM_SOURCE_DIR) + "/tests/gp/data/curtain_2d_v1.gpm");
  EXPECT_EQ(demo->target().kind(), TargetTransform::Kind::None);
  EXPECT_GT(demo->predict(Eigen::Vector3d(0.5, 3.5, 1.0)).variance, 0.0);
  // A version 1 file written from a model with target none: same predictions.
  const auto train = test::syntheticDataSet(150, 2, 8);
  const auto q = test::syntheticDataSet(20, 2, 9);
  const std::string path = ::testing::TempDir() + "/model_v1.gpm";
  for (Strategy s : {Strategy::Full, Strategy::Decomposition}) {
    const auto m = CostModel::fit(train, options("none", s));
    m->write(path);
    const std::string v3 = asVersion3(readAll(path));
    // 2D models use the endpoint features, which versions 1 and 2 implied.
    const std::string v2 =
        replaced(replaced(v3, "ompl_deform_gp_model 3\n", "ompl_deform_gp_model 2\n"),
                 "\"features\":\"endpoints\",", "");
    ASSERT_EQ(v2.find("\"features\""), std::string::npos);
    const std::string v1 = replaced(
        replaced(v2, "ompl_deform_gp_model 2\n", "ompl_deform_gp_model 1\n"),
        "\"target\":{\"back_transform\":\"median\",\"scale\":1.0,\"transform\":\"none\"},", "");
    ASSERT_EQ(v1.find("\"target\""), std::string::npos);
    writeAll(path, v1);
    const auto r = CostModel::read(path);
    EXPECT_EQ(r->target().kind(), TargetTransform::Kind::None);
    for (int t = 0; t < q.size(); ++t) {
      EXPECT_EQ(m->predict(q.inputs.row(t).transpose().eval()).mean,
                r->predict(q.inputs.row(t).transpose().eval()).mean);
      EXPECT_EQ(m->predict(q.inputs.row(t).transpose().eval()).variance,
                r->predict(q.inputs.row(t).transpose().eval()).variance);
    }
    // Version 2 without the field, future versions and bad target fields are rejected.
    writeAll(path, replaced(v1, "ompl_deform_gp_model 1\n", "ompl_deform_gp_model 2\n"));
    expectLoadError(path, "header field 'target' is missing");
    writeAll(path, replaced(v3, "ompl_deform_gp_model 3\n", "ompl_deform_gp_model 5\n"));
    expectLoadError(path, "model format version 5, this build reads 1 to 4");
    writeAll(path, replaced(v2, "\"transform\":\"none\"", "\"transform\":\"sqrt\""));
    expectLoadError(path, "header field 'target': option 'target' must be 'none' or 'log'");
    writeAll(path, replaced(v2, "\"scale\":1.0,", ""));
    expectLoadError(path, "header field 'target.scale' is missing");
  }
  std::remove(path.c_str());
}
