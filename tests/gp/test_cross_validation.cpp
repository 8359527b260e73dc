// gp::CrossValidation: folds, the error budget and a cross-validation run checked against
// values worked out by hand from the data and the predictions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "Synthetic.h"
#include "ompl_deform/gp/CrossValidation.h"
#include "ompl_deform/gp/GpError.h"

namespace ompl_deform::gp {
namespace {

/** 12 rows, 3 per trajectory (ids 0..3); rows 0 and 7 have zero cost. */
dataset::DataSet twelveRows() {
  dataset::DataSet d = test::syntheticDataSet(12, 2, 5);
  for (int i = 0; i < 12; ++i) d.trajectoryIds[i] = i / 3;
  d.costs[0] = 0;
  d.costs[7] = 0;
  return d;
}

std::set<int> nonZeroRows(const dataset::DataSet& d) {
  std::set<int> s;
  for (int i = 0; i < d.size(); ++i)
    if (d.costs[i] > 0) s.insert(i);
  return s;
}

TEST(CrossValidation, FoldsByTrajectoryKeepTrajectoriesTogetherAndSkipZeroCosts) {
  const dataset::DataSet d = twelveRows();
  const auto folds = CrossValidation::makeFolds(d, 2, 3);
  ASSERT_EQ(folds.size(), 2u);
  std::set<int> all;
  for (const auto& f : folds) {
    EXPECT_TRUE(std::is_sorted(f.begin(), f.end()));
    for (int r : f) EXPECT_TRUE(all.insert(r).second) << "row " << r << " in two folds";
  }
  EXPECT_EQ(all, nonZeroRows(d));  // rows 0 and 7 are never scored
  // 4 trajectories over 2 folds: 2 each, so a fold holds 6 rows less its zero-cost rows.
  for (const auto& f : folds) {
    std::set<std::int64_t> ids;
    for (int r : f) ids.insert(d.trajectoryIds[r]);
    EXPECT_EQ(ids.size(), 2u);
    for (std::int64_t id : ids)  // every non-zero row of the trajectory is in this fold
      for (int r = 3 * static_cast<int>(id); r < 3 * id + 3; ++r)
        if (d.costs[r] > 0) {
          EXPECT_TRUE(std::count(f.begin(), f.end(), r));
        }
  }
  EXPECT_EQ(CrossValidation::makeFolds(d, 2, 3), folds);  // same seed, same folds
  EXPECT_EQ(CrossValidation::foldUnits(d, false), 4);
  EXPECT_EQ(CrossValidation::foldUnits(d, true), 10);
  EXPECT_THROW(CrossValidation::makeFolds(d, 0, 1), GpError);
}

TEST(CrossValidation, FoldsByRowDealTheNonZeroRowsEvenly) {
  const dataset::DataSet d = twelveRows();
  const auto folds = CrossValidation::makeFolds(d, 3, 9, true);
  std::set<int> all;
  for (const auto& f : folds) {
    EXPECT_GE(f.size(), 3u);  // 10 rows over 3 folds: 4, 3, 3
    EXPECT_LE(f.size(), 4u);
    all.insert(f.begin(), f.end());
  }
  EXPECT_EQ(all, nonZeroRows(d));
}

TEST(CrossValidation, ErrorBudgetByHand) {
  dataset::DataSet d;
  d.info.dim = 2;
  d.costs.resize(10);
  for (int i = 0; i < 10; ++i) d.costs[i] = i + 1;  // costs 1..10
  ValidationRun a, b;  // rows 0..4 and 5..9, error +1 everywhere but -3 on cost 10
  for (int i = 0; i < 5; ++i) a.rows.push_back(i);
  for (int i = 5; i < 10; ++i) b.rows.push_back(i);
  a.mean = Eigen::VectorXd::LinSpaced(5, 2, 6);
  b.mean.resize(5);
  b.mean << 7, 8, 9, 10, 7;
  const auto tiers = CrossValidation::errorBudget(d, {a, b}, {0.99, 0.5});
  ASSERT_EQ(tiers.size(), 2u);
  // q = 0.99: cut = sorted[int(0.99 * 9)] = sorted[8] = 9; only cost 10 is above it.
  EXPECT_EQ(tiers[0].cut, 9);
  EXPECT_EQ(tiers[0].rows, 1);
  EXPECT_DOUBLE_EQ(tiers[0].errorShare, 9.0 / 18.0);  // 9 of 9 * 1 + 9
  EXPECT_DOUBLE_EQ(tiers[0].meanRelativeError, -0.3);
  // q = 0.5: cut = sorted[4] = 5; costs 6..10: squared error 4 + 9 of 18, relative
  // (1/6 + 1/7 + 1/8 + 1/9 - 3/10) / 5.
  EXPECT_EQ(tiers[1].cut, 5);
  EXPECT_EQ(tiers[1].rows, 5);
  EXPECT_DOUBLE_EQ(tiers[1].errorShare, 13.0 / 18.0);
  EXPECT_NEAR(tiers[1].meanRelativeError, (1.0 / 6 + 1.0 / 7 + 1.0 / 8 + 1.0 / 9 - 0.3) / 5, 1e-15);
  EXPECT_TRUE(CrossValidation::errorBudget(d, {}).empty());
}

TEST(CrossValidation, LabelsNameStrategyAndKernel) {
  EXPECT_EQ(CrossValidation::label(Strategy::Decomposition, "nn"), "GPD-NN");
  EXPECT_EQ(CrossValidation::label(Strategy::Full, "se"), "GPF-SE");
  EXPECT_EQ(CrossValidation::label(Strategy::LocalOptimisation, "se_ard"), "GPO-se_ard");
  EXPECT_EQ(CrossValidation::label(Strategy::InverseDistance, "nn"), "IDW");
}

TEST(CrossValidation, RunScoresEveryNonZeroRowOnceWithHandComputedMetrics) {
  const dataset::DataSet d = test::syntheticDataSet(48, 2, 2, 5);  // ids i / 4, every 5th row 0
  CrossValidationOptions o;
  o.folds = 3;
  o.kernels = {"se"};
  o.strategies = {"gpd", "idw"};
  o.neighbors = 8;
  o.idwNeighbors = 4;
  o.maxTrain = 40;
  o.restarts = 1;
  o.maxTest = 1000;  // every fold row is a test row
  int foldEvents = 0, trained = 0, scored = 0;
  const CrossValidationResult res =
      CrossValidation::run(d, o, [&](const CrossValidationProgress& p) {
        foldEvents += p.kind == CrossValidationProgress::Kind::Fold;
        trained += p.kind == CrossValidationProgress::Kind::Trained;
        scored += p.kind == CrossValidationProgress::Kind::Scored;
      });
  EXPECT_EQ(foldEvents, 3);
  EXPECT_EQ(trained, 3);
  EXPECT_EQ(scored, 3);
  EXPECT_EQ(res.totalRows, 48);
  EXPECT_EQ(res.scoredRows, 48 - 10);
  ASSERT_EQ(res.strategies.size(), 2u);
  EXPECT_EQ(res.strategies[0].label, "IDW");  // IDW runs first in each fold
  EXPECT_EQ(res.strategies[1].label, "GPD-SE");
  for (const StrategyValidation& sv : res.strategies) {
    ASSERT_EQ(sv.runs.size(), 3u);
    std::multiset<int> tested;
    std::vector<double> smse;
    for (const ValidationRun& r : sv.runs) {
      tested.insert(r.rows.begin(), r.rows.end());
      // MAE and sMSE of the run from its own predictions, by hand.
      const int n = static_cast<int>(r.rows.size());
      ASSERT_EQ(r.mean.size(), n);
      double mae = 0, mse = 0, ym = 0, yv = 0;
      for (int i = 0; i < n; ++i) ym += d.costs[r.rows[i]] / n;
      for (int i = 0; i < n; ++i) {
        const double y = d.costs[r.rows[i]], e = r.mean[i] - y;
        mae += std::abs(e) / n;
        mse += e * e / n;
        yv += (y - ym) * (y - ym) / n;
      }
      EXPECT_NEAR(r.scores.mae, mae, 1e-12 * (1 + mae));
      EXPECT_NEAR(r.scores.smse, mse / yv, 1e-9 * (1 + mse / yv));
      EXPECT_TRUE((r.variance.array() > 0).all());
      smse.push_back(r.scores.smse);
    }
    // Each non-zero row is tested exactly once over the folds.
    const std::set<int> expected = nonZeroRows(d);
    EXPECT_EQ(tested.size(), expected.size());
    EXPECT_EQ(std::set<int>(tested.begin(), tested.end()), expected);
    EXPECT_DOUBLE_EQ(sv.smse.mean, (smse[0] + smse[1] + smse[2]) / 3);
    EXPECT_EQ(sv.errorBudget.size(), 2u);
  }
  // Too few or too many folds.
  o.folds = 1;
  EXPECT_THROW(CrossValidation::run(d, o), GpError);
  o.folds = 13;  // 12 trajectories
  EXPECT_THROW(CrossValidation::run(d, o), GpError);
}

}  // namespace
}  // namespace ompl_deform::gp
