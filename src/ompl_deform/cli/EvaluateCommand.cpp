// `ompl-deform evaluate`: cross-validated accuracy of the GP strategies (thesis 5.5): MAE, sMSE
// and MSLL with 95 % intervals per kernel and strategy (Figure 5.11), timings, the curves of
// Figures 5.7 (error vs training size) and 5.8 (error vs M) as CSV, and for 2D data an SVG
// heat map of the predicted cost over (theta_s, theta_e) like Figure 5.5.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <random>
#include <sstream>

#include "ompl_deform/cli/Commands.h"
#include "ompl_deform/dataset/DataSet.h"
#include "ompl_deform/gp/CostModel.h"
#include "ompl_deform/gp/HyperparameterTrainer.h"
#include "ompl_deform/gp/Metrics.h"
#include "ompl_deform/gp/TrajectoryFeatures.h"
#include "ompl_deform/util/AtomicFileWriter.h"
#include "ompl_deform/util/OutputFile.h"

namespace ompl_deform::cli {
namespace {

using Clock = std::chrono::steady_clock;
using gp::Strategy;

struct EvalArgs {
  std::string data, curveSize, curveNeighbors, svg, predictions,
      svgKernel = "nn", target = "log", backTransform = "median", split = "trajectory",
      features = "auto";
  std::vector<std::string> kernels{"se", "nn"}, strategies{"gpd", "gpo", "gpf", "idw"};
  int folds = 10, neighbors = 0, idwNeighbors = 10, maxTrain = 1000, maxFull = 1000;
  int maxTest = 300, gpoMaxTest = 50, restarts = 2, threads = 1;
  double minNoise = 0.1;
  std::uint64_t seed = 1;
};

double seconds(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

/* Non-zero rows split into folds by trajectory id (all rows of one trajectory together, the
   thesis's protocol) or, with byRow, row by row (rows of one trajectory may fall into training
   and test folds alike, which flatters every strategy). */
std::vector<std::vector<int>> makeFolds(const dataset::DataSet& d, int folds, std::uint64_t seed,
                                        bool byRow = false) {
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

std::vector<int> sample(std::vector<int> rows, int n, std::mt19937_64& rng) {
  std::shuffle(rows.begin(), rows.end(), rng);
  if (static_cast<int>(rows.size()) > n) rows.resize(n);
  return rows;
}

struct Run {
  gp::Scores scores;
  double trainS = 0, predictUs = 0;
  Eigen::VectorXd mean, var;  // per test row
  std::vector<int> rows;      // test rows (indices into the data set)
};

/* Hyperparameters trained once per kernel and training set, shared by GPD, GPO and GPF. */
struct Trained {
  gp::KernelPtr kernel;
  double logNoise = 0, seconds = 0;
};

Trained trainKernel(const dataset::DataSet& train, const std::string& kernel, const EvalArgs& a) {
  gp::CostModelOptions o;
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
  const auto m = gp::CostModel::fit(train, o);
  return {m->kernel().clone(), m->logNoise(), seconds(t)};
}

Run runOne(const dataset::DataSet& train, const dataset::DataSet& test, const std::string& kernel,
           Strategy s, int m, const Trained* hyper, const EvalArgs& a) {
  gp::CostModelOptions o;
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
  Run r;
  auto t = Clock::now();
  const auto model = gp::CostModel::fit(train, o);
  r.trainS = seconds(t) + (hyper ? hyper->seconds : 0.0);
  Eigen::VectorXd mean, var;
  t = Clock::now();
  model->predictBatch(test.inputs, mean, var, a.threads);
  r.predictUs = 1e6 * seconds(t) / std::max(1, test.size());
  r.scores =
      gp::Metrics::score(test.costs, mean, var, model->trainingMean(), model->trainingVariance());
  r.mean = std::move(mean);
  r.var = std::move(var);
  return r;
}

std::string label(Strategy s, const std::string& kernel) {
  std::string l = gp::toString(s);
  std::transform(l.begin(), l.end(), l.begin(), ::toupper);
  return s == Strategy::InverseDistance ? l
                                        : l + "-" +
                                              (kernel == "nn"   ? "NN"
                                               : kernel == "se" ? "SE"
                                                                : kernel);
}

using Runs = std::map<std::string, std::vector<Run>>;

/* Where the squared error comes from: heavy-tailed costs put most of it on a few rows. */
void errorBudget(const dataset::DataSet& d, const Runs& runs,
                 const std::vector<std::string>& order) {
  std::cout << "error budget, test rows pooled over folds: share of the squared error from the "
               "rows with the top 1 % / 10 % of costs, and their mean signed relative error\n";
  for (const auto& l : order) {
    std::vector<double> y, e;
    for (const Run& r : runs.at(l))
      for (size_t i = 0; i < r.rows.size(); ++i) {
        y.push_back(d.costs[r.rows[i]]);
        e.push_back(r.mean[static_cast<Eigen::Index>(i)] - y.back());
      }
    if (y.empty()) continue;
    std::vector<double> sorted = y;
    std::sort(sorted.begin(), sorted.end());
    double total = 0;
    for (double v : e) total += v * v;
    std::cout << "  " << std::left << std::setw(8) << l;
    for (double q : {0.99, 0.9}) {
      const double cut = sorted[static_cast<size_t>(q * (sorted.size() - 1))];
      double se = 0, rel = 0;
      int n = 0;
      for (size_t i = 0; i < y.size(); ++i)
        if (y[i] > cut) {
          se += e[i] * e[i];
          rel += e[i] / y[i];
          ++n;
        }
      std::cout << "  top " << std::setw(3)
                << std::to_string(static_cast<int>(100.5 - 100 * q)) + "%"
                << " (> " << std::setprecision(4) << std::defaultfloat << cut
                << " J): " << std::setprecision(3) << (total > 0 ? se / total : 0.0)
                << " of the error, " << std::showpos << (n ? rel / n : 0.0) << std::noshowpos
                << " relative";
    }
    std::cout << "\n";
  }
}

/* One CSV row per test row and strategy: strategy, fold, trajectory, inputs, cost, mean, sd. */
void writePredictions(const dataset::DataSet& d, const std::string& path, const Runs& runs,
                      const std::vector<std::string>& order) {
  util::AtomicFileWriter::write(path, [&](std::ostream& out) {
    out << "strategy,fold,trajectory";
    out << (d.info.dim == 2 ? ",theta_s,theta_e,l" : ",theta_s,phi_s,theta_e,phi_e,l");
    out << ",cost,mean,sd\n";
    out.precision(10);
    for (const auto& l : order)
      for (size_t f = 0; f < runs.at(l).size(); ++f) {
        const Run& r = runs.at(l)[f];
        for (size_t i = 0; i < r.rows.size(); ++i) {
          const int row = r.rows[i];
          out << l << "," << f << "," << d.trajectoryIds[row];
          for (int j = 0; j < d.inputDim(); ++j) out << "," << d.inputs(row, j);
          out << "," << d.costs[row] << "," << r.mean[static_cast<Eigen::Index>(i)] << ","
              << std::sqrt(r.var[static_cast<Eigen::Index>(i)]) << "\n";
        }
      }
  });
  std::cout << "wrote " << path << " (per-row predictions)\n";
}

void crossValidate(const dataset::DataSet& d, const EvalArgs& a, int m) {
  const auto folds = makeFolds(d, a.folds, a.seed, a.split == "row");
  Runs runs;
  std::vector<std::string> order;
  std::mt19937_64 rng(a.seed + 1);
  for (int f = 0; f < a.folds; ++f) {
    std::vector<int> trainRows, testRows = sample(folds[f], a.maxTest, rng);
    for (int g = 0; g < a.folds; ++g)
      if (g != f) trainRows.insert(trainRows.end(), folds[g].begin(), folds[g].end());
    const std::vector<int> gpoRows = sample(testRows, a.gpoMaxTest, rng);
    const dataset::DataSet train = d.subset(trainRows), test = d.subset(testRows);
    const dataset::DataSet testGpo = d.subset(gpoRows);
    std::cerr << "evaluate: fold " << f + 1 << "/" << a.folds << ": " << train.size()
              << " training rows, " << test.size() << " test rows\n";
    for (const auto& sname : a.strategies) {
      const Strategy s = gp::strategyFromString(sname);
      if (s == Strategy::InverseDistance) {
        const std::string l = label(s, "");
        if (!runs.count(l)) order.push_back(l);
        runs[l].push_back(runOne(train, test, "se", s, a.idwNeighbors, nullptr, a));
        runs[l].back().rows = testRows;
      }
    }
    for (const auto& k : a.kernels) {
      const auto t = Clock::now();
      const Trained hyper = trainKernel(train, k, a);
      std::cerr << "  " << k << " hyperparameters trained in " << std::fixed << std::setprecision(2)
                << seconds(t) << " s\n";
      for (const auto& sname : a.strategies) {
        const Strategy s = gp::strategyFromString(sname);
        if (s == Strategy::InverseDistance) continue;
        const std::string l = label(s, k);
        if (!runs.count(l)) order.push_back(l);
        const bool gpo = s == Strategy::LocalOptimisation;
        runs[l].push_back(runOne(train, gpo ? testGpo : test, k, s, m, &hyper, a));
        runs[l].back().rows = gpo ? gpoRows : testRows;
        std::cerr << "  " << l << ": sMSE " << std::setprecision(3) << runs[l].back().scores.smse
                  << "\n";
      }
    }
  }
  std::cout << "data set " << a.data << " (object '" << d.info.object << "', dim " << d.info.dim
            << "): " << a.folds << "-fold cross-validation by " << a.split << ", M = " << m
            << " (IDW " << a.idwNeighbors << "), GP target " << a.target
            << (a.target == "log" ? " (" + a.backTransform + ")" : std::string()) << ", features "
            << a.features << ", mean +- 95 % interval over folds\n";
  std::cout << std::left << std::setw(10) << "strategy" << std::setw(26) << "MAE" << std::setw(26)
            << "sMSE" << std::setw(26) << "MSLL" << std::setw(12) << "train s"
            << "predict us\n";
  for (const auto& l : order) {
    auto ci = [&](auto get) {
      std::vector<double> v;
      for (const Run& r : runs[l]) v.push_back(get(r));
      const gp::Interval i = gp::Metrics::interval(v);
      std::ostringstream os;
      os << std::setprecision(4) << std::defaultfloat << i.mean << " +- " << i.halfWidth;
      return os.str();
    };
    std::cout << std::setw(10) << l << std::setw(26)
              << ci([](const Run& r) { return r.scores.mae; }) << std::setw(26)
              << ci([](const Run& r) { return r.scores.smse; }) << std::setw(26)
              << ci([](const Run& r) { return r.scores.msll; }) << std::setw(12)
              << std::to_string(gp::Metrics::interval([&] {
                                  std::vector<double> v;
                                  for (const Run& r : runs[l]) v.push_back(r.trainS);
                                  return v;
                                }())
                                    .mean)
                     .substr(0, 8)
              << ci([](const Run& r) { return r.predictUs; }) << "\n";
  }
  errorBudget(d, runs, order);
  if (!a.predictions.empty()) writePredictions(d, a.predictions, runs, order);
}

/* Figures 5.7 and 5.8 on one 80/20 split by trajectory. */
void curves(const dataset::DataSet& d, const EvalArgs& a) {
  const auto folds = makeFolds(d, 5, a.seed + 3);
  std::vector<int> trainAll;
  for (int g = 1; g < 5; ++g) trainAll.insert(trainAll.end(), folds[g].begin(), folds[g].end());
  std::mt19937_64 rng(a.seed + 4);
  const dataset::DataSet test = d.subset(sample(folds[0], a.maxTest, rng));
  const dataset::DataSet testGpo = d.subset(sample(folds[0], a.gpoMaxTest, rng));
  auto write = [&](std::ostream& out, const std::string& x, const std::string& l, const Run& r) {
    out << x << "," << l << "," << r.scores.mae << "," << r.scores.smse << "," << r.scores.msll
        << "," << r.trainS << "," << r.predictUs << "\n";
  };
  if (!a.curveSize.empty()) {
    std::ostringstream out;
    out << "training_samples,strategy,mae,smse,msll,train_seconds,predict_us\n";
    std::vector<int> sizes;
    for (int n : {100, 250, 500, 1000, 2000, 5000, 10000, 20000})
      if (n <= static_cast<int>(trainAll.size())) sizes.push_back(n);
    sizes.push_back(static_cast<int>(trainAll.size()));
    sizes.erase(std::unique(sizes.begin(), sizes.end()), sizes.end());
    for (int n : sizes) {
      std::cerr << "curve (Figure 5.7): " << n << " training rows\n";
      const dataset::DataSet train = d.subset(sample(trainAll, n, rng));
      write(out, std::to_string(n), "IDW",
            runOne(train, test, "se", Strategy::InverseDistance, a.idwNeighbors, nullptr, a));
      for (const auto& k : a.kernels) {
        const Trained h = trainKernel(train, k, a);
        for (Strategy s : {Strategy::Decomposition, Strategy::LocalOptimisation, Strategy::Full}) {
          if (s == Strategy::Full && n > 2 * a.maxFull) continue;
          write(out, std::to_string(n), label(s, k),
                runOne(train, s == Strategy::LocalOptimisation ? testGpo : test, k, s, 10, &h, a));
        }
      }
    }
    util::AtomicFileWriter::write(a.curveSize, [&](std::ostream& f) { f << out.str(); });
    std::cout << "wrote " << a.curveSize << "\n";
  }
  if (!a.curveNeighbors.empty()) {
    std::ostringstream out;
    out << "neighbors,strategy,mae,smse,msll,train_seconds,predict_us\n";
    const int n = d.info.dim == 2 ? 1000 : 2000;  // thesis 5.5.3
    const dataset::DataSet train = d.subset(sample(trainAll, n, rng));
    for (const auto& k : a.kernels) {
      const Trained h = trainKernel(train, k, a);
      write(out, std::to_string(train.size()), label(Strategy::Full, k),
            runOne(train, test, k, Strategy::Full, 1, &h, a));
      for (int m : {5, 10, 25, 50, 75, 100}) {
        std::cerr << "curve (Figure 5.8): kernel " << k << ", M = " << m << "\n";
        for (Strategy s : {Strategy::Decomposition, Strategy::LocalOptimisation})
          write(out, std::to_string(m), label(s, k),
                runOne(train, s == Strategy::LocalOptimisation ? testGpo : test, k, s, m, &h, a));
      }
    }
    util::AtomicFileWriter::write(a.curveNeighbors, [&](std::ostream& f) { f << out.str(); });
    std::cout << "wrote " << a.curveNeighbors << "\n";
  }
}

/* Viridis-like colour ramp from 5 anchor colours. */
std::string colour(double t) {
  static const double c[5][3] = {
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  t = std::clamp(t, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(t));
  const double f = t - i;
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x",
                static_cast<int>(c[i][0] + f * (c[i + 1][0] - c[i][0])),
                static_cast<int>(c[i][1] + f * (c[i + 1][1] - c[i][1])),
                static_cast<int>(c[i][2] + f * (c[i + 1][2] - c[i][2])));
  return buf;
}

/* Figure 5.5: predicted cost over (theta_s, theta_e) at full length, the chord from start to
   end, l = 2 r |sin((theta_e - theta_s) / 2)|. Written by hand: an SVG grid is a few lines. */
void heatMap(const dataset::DataSet& d, const EvalArgs& a, int m) {
  if (d.info.dim != 2) throw std::runtime_error("--svg needs a 2D data set (dim 2)");
  gp::CostModelOptions o;
  o.kernel = a.svgKernel;
  o.strategy = Strategy::Decomposition;
  o.neighbors = m;
  o.maxTrainSamples = a.maxTrain;
  o.train.restarts = a.restarts;
  o.train.minNoiseRatio = a.minNoise;
  o.target = a.target;
  o.backTransform = a.backTransform;
  o.features = a.features;
  std::cerr << "svg: training GPD-" << a.svgKernel << " on all rows\n";
  const auto model = gp::CostModel::fit(d, o);
  const int g = 120;
  const double r = d.info.radius > 0 ? d.info.radius : 1.0;
  Eigen::MatrixXd q(g * g, 3);
  for (int i = 0; i < g; ++i)
    for (int j = 0; j < g; ++j) {
      const double ts = 2 * M_PI * (i + 0.5) / g, te = 2 * M_PI * (j + 0.5) / g;
      q.row(i * g + j) << ts, te, 2 * r * std::abs(std::sin(0.5 * (te - ts)));
    }
  Eigen::VectorXd mean, var;
  model->predictBatch(q, mean, var, 0);
  const double mx = std::max(mean.maxCoeff(), 1e-300);
  std::ostringstream out;
  const int px = 4, off = 60, w = g * px;
  out << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w + off + 110 << "' height='"
      << w + off + 40 << "' font-family='sans-serif' font-size='12'>\n"
      << "<text x='" << off << "' y='20'>Predicted deformation cost (GPD-" << a.svgKernel
      << ", M = " << m << ") of '" << d.info.object
      << "', full length, colour ~ sqrt(cost)</text>\n";
  for (int i = 0; i < g; ++i)
    for (int j = 0; j < g; ++j)
      out << "<rect x='" << off + i * px << "' y='" << 30 + (g - 1 - j) * px << "' width='" << px
          << "' height='" << px << "' fill='" << colour(std::sqrt(mean[i * g + j] / mx)) << "'/>\n";
  out << "<text x='" << off + w / 2 - 40 << "' y='" << w + 60 << "'>theta_s [0, 2 pi)</text>\n"
      << "<text x='15' y='" << 30 + w / 2 << "' transform='rotate(-90 15 " << 30 + w / 2
      << ")'>theta_e [0, 2 pi)</text>\n";
  for (int k = 0; k <= 20; ++k)
    out << "<rect x='" << off + w + 20 << "' y='" << 30 + (20 - k) * w / 21
        << "' width='20' height='" << w / 21 + 1 << "' fill='" << colour(k / 20.0) << "'/>\n";
  out << "<text x='" << off + w + 45 << "' y='40'>" << mx << " J</text>\n"
      << "<text x='" << off + w + 45 << "' y='" << 30 + w / 2 << "'>" << mx / 4 << " J</text>\n"
      << "<text x='" << off + w + 45 << "' y='" << 30 + w << "'>0 J</text>\n</svg>\n";
  util::AtomicFileWriter::write(a.svg, [&](std::ostream& f) { f << out.str(); });
  std::cout << "wrote " << a.svg << "\n";
}

void runEvaluate(const EvalArgs& a) {
  util::OutputFile::checkAll({{"--predictions", a.predictions},
                              {"--curve-size", a.curveSize},
                              {"--curve-neighbors", a.curveNeighbors},
                              {"--svg", a.svg}},
                             {{"--data", a.data}});
  const dataset::DataSet d = dataset::DataSet::load(a.data);
  const int m = a.neighbors > 0 ? a.neighbors : (d.info.dim == 2 ? 25 : 50);
  if (a.folds >= 2) crossValidate(d, a, m);
  if (!a.curveSize.empty() || !a.curveNeighbors.empty()) curves(d, a);
  if (!a.svg.empty()) heatMap(d, a, m);
}

}  // namespace

void addEvaluateCommand(CLI::App& app) {
  auto a = std::make_shared<EvalArgs>();
  CLI::App* c = app.add_subcommand("evaluate",
                                   "Cross-validate GP cost models on a data set (MAE, sMSE, MSLL)");
  c->add_option("--data", a->data, "Data set file")->required()->check(CLI::ExistingFile);
  c->add_option("--folds", a->folds, "Cross-validation folds (0: skip)")->capture_default_str();
  c->add_option(
       "--split", a->split,
       "Fold rows by trajectory (all rows of a trajectory in one fold, thesis 5.5.5) or by "
       "row (random non-zero rows; neighbouring rows of a test trajectory stay in "
       "training)")
      ->check(CLI::IsMember({"trajectory", "row"}))
      ->capture_default_str();
  c->add_option("--kernels", a->kernels, "Kernels to compare")
      ->delimiter(',')
      ->capture_default_str();
  c->add_option("--strategies", a->strategies, "Strategies to compare")
      ->delimiter(',')
      ->capture_default_str();
  c->add_option("--neighbors", a->neighbors, "M for GPD/GPO (default 25 in 2D, 50 in 3D)")
      ->check(CLI::Range(0, gp::CostModel::kMaxNeighbors));
  c->add_option("--idw-neighbors", a->idwNeighbors, "M for IDW")->capture_default_str();
  c->add_option("--max-train", a->maxTrain, "Rows for hyperparameter training")
      ->capture_default_str();
  c->add_option("--max-full", a->maxFull, "Rows a full GP conditions on")->capture_default_str();
  c->add_option("--max-test", a->maxTest, "Test rows per fold")->capture_default_str();
  c->add_option("--gpo-max-test", a->gpoMaxTest, "Test rows per fold for GPO (slow)")
      ->capture_default_str();
  c->add_option("--restarts", a->restarts, "Optimiser restarts")->capture_default_str();
  c->add_option("--min-noise", a->minNoise,
                "Lower bound of the noise sd sigma_n relative to the RMS of the training targets")
      ->check(CLI::Range(1e-6, 0.99))
      ->capture_default_str();
  c->add_option("--target", a->target,
                "Output warp of the GP strategies: none or log (z = log(1 + y / c), c = median "
                "non-zero training cost); IDW always uses the costs")
      ->check(CLI::IsMember({"none", "log"}))
      ->capture_default_str();
  c->add_option("--back-transform", a->backTransform,
                "Cost of a log-target prediction: median c (e^m - 1) or mean c (e^(m + s^2/2) - 1)")
      ->check(CLI::IsMember({"median", "mean"}))
      ->capture_default_str();
  c->add_option("--features", a->features,
                "Kernel features of the GP strategies: endpoints, chord or auto (chord in 3D, "
                "endpoints in 2D and for se_geodesic); IDW always uses the end points")
      ->check(CLI::IsMember({"auto", "endpoints", "chord"}))
      ->capture_default_str();
  c->add_option("--threads", a->threads, "Prediction threads (timings are per query)")
      ->capture_default_str();
  c->add_option("--seed", a->seed, "Seed of folds and subsets")->capture_default_str();
  c->add_option("--predictions", a->predictions,
                "Write every cross-validation test row's prediction as CSV (strategy, fold, "
                "trajectory, inputs, cost, mean, sd)");
  c->add_option("--curve-size", a->curveSize, "Write Figure 5.7 (error vs training size) CSV");
  c->add_option("--curve-neighbors", a->curveNeighbors, "Write Figure 5.8 (error vs M) CSV");
  c->add_option("--svg", a->svg, "Write Figure 5.5 heat map (2D data sets) as SVG");
  c->add_option("--svg-kernel", a->svgKernel, "Kernel of the heat map")->capture_default_str();
  c->callback([a] { runEvaluate(*a); });
}

}  // namespace ompl_deform::cli
