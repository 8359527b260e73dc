#include "ompl_deform/gp/CrossValidation.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <map>

#include "ompl_deform/gp/GpError.h"

namespace ompl_deform::gp {
namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

template <class Get>
Interval intervalOf(const std::vector<ValidationRun>& runs, Get get) {
  std::vector<double> v;
  for (const ValidationRun& r : runs) v.push_back(get(r));
  return Metrics::interval(v);
}

}  // namespace

std::vector<std::vector<int>> CrossValidation::makeFolds(const dataset::DataSet& d, int folds,
                                                         std::uint64_t seed, bool byRow) {
  if (folds < 1) throw GpError("cross-validation: folds = " + std::to_string(folds) + " < 1");
  std::mt19937_64 rng(seed);
  std::vector<std::vector<int>> out(folds);
  if (byRow) {
    std::vector<int> rows;
    for (int i = 0; i < d.size(); ++i)
      if (d.costs[i] > 0) rows.push_back(i);
    std::shuffle(rows.begin(), rows.end(), rng);
    for (size_t i = 0; i < rows.size(); ++i) out[i % folds].push_back(rows[i]);
    for (auto& f : out) std::sort(f.begin(), f.end());
    return out;
  }
  std::map<std::int64_t, int> foldOf;
  std::vector<std::int64_t> ids(d.trajectoryIds.begin(), d.trajectoryIds.end());
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  std::shuffle(ids.begin(), ids.end(), rng);
  for (size_t i = 0; i < ids.size(); ++i) foldOf[ids[i]] = static_cast<int>(i % folds);
  for (int i = 0; i < d.size(); ++i)
    if (d.costs[i] > 0) out[foldOf[d.trajectoryIds[i]]].push_back(i);
  return out;
}

int CrossValidation::foldUnits(const dataset::DataSet& d, bool byRow) {
  if (byRow) return static_cast<int>((d.costs.array() > 0).count());
  std::vector<std::int64_t> ids(d.trajectoryIds.begin(), d.trajectoryIds.end());
  std::sort(ids.begin(), ids.end());
  return static_cast<int>(std::unique(ids.begin(), ids.end()) - ids.begin());
}

std::vector<int> CrossValidation::sample(std::vector<int> rows, int n, std::mt19937_64& rng) {
  std::shuffle(rows.begin(), rows.end(), rng);
  if (static_cast<int>(rows.size()) > n) rows.resize(n);
  return rows;
}

std::string CrossValidation::label(Strategy s, const std::string& kernel) {
  std::string l = toString(s);
  std::transform(l.begin(), l.end(), l.begin(), ::toupper);
  if (s == Strategy::InverseDistance) return l;
  return l + "-" + (kernel == "nn" ? "NN" : kernel == "se" ? "SE" : kernel);
}

CrossValidation::Trained CrossValidation::trainKernel(const dataset::DataSet& train,
                                                      const std::string& kernel,
                                                      const CrossValidationOptions& a) {
  CostModelOptions o;
  o.kernel = kernel;
  o.strategy = Strategy::Decomposition;
  o.neighbors = 1;
  o.target = a.target;
  o.features = a.features;
  o.maxTrainSamples = a.maxTrain;
  o.train.restarts = a.restarts;
  o.train.minNoiseRatio = a.minNoise;
  o.train.seed = a.seed;
  const auto t = Clock::now();
  const auto m = CostModel::fit(train, o);
  return {m->kernel().clone(), m->logNoise(), seconds(t)};
}

ValidationRun CrossValidation::runOne(const dataset::DataSet& train, const dataset::DataSet& test,
                                      const std::string& kernel, Strategy s, int m,
                                      const Trained* hyper, const CrossValidationOptions& a) {
  CostModelOptions o;
  o.kernel = kernel;
  o.strategy = s;
  o.neighbors = m;
  o.maxFullSamples = a.maxFull;
  o.maxTrainSamples = a.maxTrain;
  if (s != Strategy::InverseDistance) {  // IDW interpolates the costs
    o.target = a.target;
    o.backTransform = a.backTransform;
    o.features = a.features;
  }
  if (hyper) {
    o.presetKernel = hyper->kernel;
    o.presetLogNoise = hyper->logNoise;
  }
  ValidationRun r;
  auto t = Clock::now();
  const auto model = CostModel::fit(train, o);
  r.trainSeconds = seconds(t) + (hyper ? hyper->seconds : 0.0);
  Eigen::VectorXd mean, var;
  t = Clock::now();
  model->predictBatch(test.inputs, mean, var, a.threads);
  r.predictMicroseconds = 1e6 * seconds(t) / std::max(1, test.size());
  r.scores =
      Metrics::score(test.costs, mean, var, model->trainingMean(), model->trainingVariance());
  r.mean = std::move(mean);
  r.variance = std::move(var);
  return r;
}

std::vector<ErrorBudgetTier> CrossValidation::errorBudget(const dataset::DataSet& d,
                                                          const std::vector<ValidationRun>& runs,
                                                          const std::vector<double>& quantiles) {
  std::vector<double> y, e;
  for (const ValidationRun& r : runs)
    for (size_t i = 0; i < r.rows.size(); ++i) {
      y.push_back(d.costs[r.rows[i]]);
      e.push_back(r.mean[static_cast<Eigen::Index>(i)] - y.back());
    }
  std::vector<ErrorBudgetTier> out;
  if (y.empty()) return out;
  std::vector<double> sorted = y;
  std::sort(sorted.begin(), sorted.end());
  double total = 0;
  for (double v : e) total += v * v;
  for (double q : quantiles) {
    ErrorBudgetTier t;
    t.quantile = q;
    t.cut = sorted[static_cast<size_t>(q * (sorted.size() - 1))];
    double se = 0, rel = 0;
    for (size_t i = 0; i < y.size(); ++i)
      if (y[i] > t.cut) {
        se += e[i] * e[i];
        rel += e[i] / y[i];
        ++t.rows;
      }
    t.errorShare = total > 0 ? se / total : 0.0;
    t.meanRelativeError = t.rows ? rel / t.rows : 0.0;
    out.push_back(t);
  }
  return out;
}

CrossValidationResult CrossValidation::run(const dataset::DataSet& d,
                                           const CrossValidationOptions& a,
                                           const Progress& progress) {
  const int units = foldUnits(d, a.byRow);
  if (a.folds < 2 || a.folds > units)
    throw GpError("cross-validation: folds = " + std::to_string(a.folds) + " must be in [2, " +
                  std::to_string(units) + "] (the " + (a.byRow ? "non-zero rows" : "trajectories") +
                  " of the data set)");
  auto report = [&](CrossValidationProgress p) {
    if (progress) progress(p);
  };
  CrossValidationResult res;
  res.totalRows = d.size();
  res.scoredRows = static_cast<int>((d.costs.array() > 0).count());
  res.folds = makeFolds(d, a.folds, a.seed, a.byRow);
  std::map<std::string, size_t> index;  // label -> position in res.strategies
  auto entry = [&](const std::string& l) -> StrategyValidation& {
    if (!index.count(l)) {
      index[l] = res.strategies.size();
      res.strategies.push_back({});
      res.strategies.back().label = l;
    }
    return res.strategies[index[l]];
  };
  std::mt19937_64 rng(a.seed + 1);
  for (int f = 0; f < a.folds; ++f) {
    std::vector<int> trainRows, testRows = sample(res.folds[f], a.maxTest, rng);
    for (int g = 0; g < a.folds; ++g)
      if (g != f) trainRows.insert(trainRows.end(), res.folds[g].begin(), res.folds[g].end());
    const std::vector<int> gpoRows = sample(testRows, a.gpoMaxTest, rng);
    const dataset::DataSet train = d.subset(trainRows), test = d.subset(testRows);
    const dataset::DataSet testGpo = d.subset(gpoRows);
    report({CrossValidationProgress::Kind::Fold, f, a.folds, train.size(), test.size(), "", 0});
    for (const auto& sname : a.strategies) {
      const Strategy s = strategyFromString(sname);
      if (s == Strategy::InverseDistance) {
        auto& e = entry(label(s, ""));
        e.runs.push_back(runOne(train, test, "se", s, a.idwNeighbors, nullptr, a));
        e.runs.back().rows = testRows;
      }
    }
    for (const auto& k : a.kernels) {
      const auto t = Clock::now();
      const Trained hyper = trainKernel(train, k, a);
      report({CrossValidationProgress::Kind::Trained, f, a.folds, 0, 0, k, seconds(t)});
      for (const auto& sname : a.strategies) {
        const Strategy s = strategyFromString(sname);
        if (s == Strategy::InverseDistance) continue;
        auto& e = entry(label(s, k));
        const bool gpo = s == Strategy::LocalOptimisation;
        e.runs.push_back(runOne(train, gpo ? testGpo : test, k, s, a.neighbors, &hyper, a));
        e.runs.back().rows = gpo ? gpoRows : testRows;
        report({CrossValidationProgress::Kind::Scored, f, a.folds, 0, 0, e.label,
                e.runs.back().scores.smse});
      }
    }
  }
  for (auto& e : res.strategies) {
    e.mae = intervalOf(e.runs, [](const ValidationRun& r) { return r.scores.mae; });
    e.smse = intervalOf(e.runs, [](const ValidationRun& r) { return r.scores.smse; });
    e.msll = intervalOf(e.runs, [](const ValidationRun& r) { return r.scores.msll; });
    e.trainSeconds = intervalOf(e.runs, [](const ValidationRun& r) { return r.trainSeconds; });
    e.predictMicroseconds =
        intervalOf(e.runs, [](const ValidationRun& r) { return r.predictMicroseconds; });
    e.errorBudget = errorBudget(d, e.runs);
  }
  return res;
}

}  // namespace ompl_deform::gp
