// `ompl-deform evaluate`: cross-validated accuracy of the GP strategies (thesis 5.5): MAE, sMSE
// and MSLL with 95 % intervals per kernel and strategy (Figure 5.11), timings, the curves of
// Figures 5.7 (error vs training size) and 5.8 (error vs M) as CSV, and for 2D data an SVG
// heat map of the predicted cost over (theta_s, theta_e) like Figure 5.5.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <random>
#include <sstream>

#include "ompl_deform/cli/Commands.h"
#include "ompl_deform/dataset/DataSet.h"
#include "ompl_deform/gp/CostModel.h"
#include "ompl_deform/gp/CrossValidation.h"
#include "ompl_deform/gp/TrajectoryFeatures.h"
#include "ompl_deform/util/AtomicFileWriter.h"
#include "ompl_deform/util/OutputFile.h"

namespace ompl_deform::cli {
namespace {

using gp::CrossValidation;
using gp::Strategy;
using Run = gp::ValidationRun;

/* Options of the cross-validation (gp::CrossValidationOptions; training defaults shared with
   `train` through gp::CostModelOptions) and of the command. */
struct EvalArgs {
  gp::CrossValidationOptions cv;
  std::string data, curveSize, curveNeighbors, svg, predictions, svgKernel = "nn",
                                                                 split = "trajectory";
  int neighbors = 0;
  bool noCv = false;
};

/* Where the squared error comes from: heavy-tailed costs put most of it on a few rows. */
void printErrorBudget(const gp::CrossValidationResult& res) {
  std::cout << "error budget, test rows pooled over folds: share of the squared error from the "
               "rows with the top 1 % / 10 % of costs, and their mean signed relative error\n";
  for (const auto& sv : res.strategies) {
    if (sv.errorBudget.empty()) continue;
    std::cout << "  " << std::left << std::setw(8) << sv.label;
    for (const gp::ErrorBudgetTier& t : sv.errorBudget)
      std::cout << "  top " << std::setw(3)
                << std::to_string(static_cast<int>(100.5 - 100 * t.quantile)) + "%"
                << " (> " << std::setprecision(4) << std::defaultfloat << t.cut
                << " J): " << std::setprecision(3) << t.errorShare << " of the error, "
                << std::showpos << t.meanRelativeError << std::noshowpos << " relative";
    std::cout << "\n";
  }
}

/* One CSV row per test row and strategy: strategy, fold, trajectory, inputs, cost, mean, sd. */
void writePredictions(const dataset::DataSet& d, const std::string& path,
                      const gp::CrossValidationResult& res) {
  util::AtomicFileWriter::write(path, [&](std::ostream& out) {
    out << "strategy,fold,trajectory";
    out << (d.info.dim == 2 ? ",theta_s,theta_e,l" : ",theta_s,phi_s,theta_e,phi_e,l");
    out << ",cost,mean,sd\n";
    out.precision(10);
    for (const auto& sv : res.strategies)
      for (size_t f = 0; f < sv.runs.size(); ++f) {
        const Run& r = sv.runs[f];
        for (size_t i = 0; i < r.rows.size(); ++i) {
          const int row = r.rows[i];
          out << sv.label << "," << f << "," << d.trajectoryIds[row];
          for (int j = 0; j < d.inputDim(); ++j) out << "," << d.inputs(row, j);
          out << "," << d.costs[row] << "," << r.mean[static_cast<Eigen::Index>(i)] << ","
              << std::sqrt(r.variance[static_cast<Eigen::Index>(i)]) << "\n";
        }
      }
  });
  std::cout << "wrote " << path << " (per-row predictions)\n";
}

void crossValidate(const dataset::DataSet& d, const EvalArgs& a) {
  const gp::CrossValidationOptions& o = a.cv;
  const gp::CrossValidationResult res =
      CrossValidation::run(d, o, [](const gp::CrossValidationProgress& p) {
        using Kind = gp::CrossValidationProgress::Kind;
        if (p.kind == Kind::Fold)
          std::cerr << "evaluate: fold " << p.fold + 1 << "/" << p.folds << ": " << p.trainRows
                    << " training rows, " << p.testRows << " test rows\n";
        else if (p.kind == Kind::Trained)
          std::cerr << "  " << p.name << " hyperparameters trained in " << std::fixed
                    << std::setprecision(2) << p.value << " s\n";
        else
          std::cerr << "  " << p.name << ": sMSE " << std::setprecision(3) << p.value << "\n";
      });
  std::cout << "data set " << a.data << " (object '" << d.info.object << "', dim " << d.info.dim
            << "): " << o.folds << "-fold cross-validation by " << a.split
            << ", M = " << o.neighbors << " (IDW " << o.idwNeighbors << "), GP target " << o.target
            << (o.target == "log" ? " (" + o.backTransform + ")" : std::string()) << ", features "
            << o.features << ", mean +- 95 % interval over folds\n";
  std::cout << "scored rows: the " << res.scoredRows << " of " << res.totalRows
            << " rows with non-zero cost (" << res.totalRows - res.scoredRows
            << " zero-cost rows are never test or training rows), at most " << o.maxTest
            << " test rows per fold (GPO " << o.gpoMaxTest << ")\n";
  std::cout << std::left << std::setw(10) << "strategy" << std::setw(26) << "MAE" << std::setw(26)
            << "sMSE" << std::setw(26) << "MSLL" << std::setw(12) << "train s"
            << "predict us\n";
  auto ci = [](const gp::Interval& i) {
    std::ostringstream os;
    os << std::setprecision(4) << std::defaultfloat << i.mean << " +- " << i.halfWidth;
    return os.str();
  };
  for (const auto& sv : res.strategies)
    std::cout << std::setw(10) << sv.label << std::setw(26) << ci(sv.mae) << std::setw(26)
              << ci(sv.smse) << std::setw(26) << ci(sv.msll) << std::setw(12)
              << std::to_string(sv.trainSeconds.mean).substr(0, 8) << ci(sv.predictMicroseconds)
              << "\n";
  printErrorBudget(res);
  if (!a.predictions.empty()) writePredictions(d, a.predictions, res);
}

/* Figures 5.7 and 5.8 on one 80/20 split by trajectory. */
void curves(const dataset::DataSet& d, const EvalArgs& args) {
  const gp::CrossValidationOptions& a = args.cv;
  const auto folds = CrossValidation::makeFolds(d, 5, a.seed + 3);
  std::vector<int> trainAll;
  for (int g = 1; g < 5; ++g) trainAll.insert(trainAll.end(), folds[g].begin(), folds[g].end());
  std::mt19937_64 rng(a.seed + 4);
  const dataset::DataSet test = d.subset(CrossValidation::sample(folds[0], a.maxTest, rng));
  const dataset::DataSet testGpo = d.subset(CrossValidation::sample(folds[0], a.gpoMaxTest, rng));
  auto write = [&](std::ostream& out, const std::string& x, const std::string& l, const Run& r) {
    out << x << "," << l << "," << r.scores.mae << "," << r.scores.smse << "," << r.scores.msll
        << "," << r.trainSeconds << "," << r.predictMicroseconds << "\n";
  };
  if (!args.curveSize.empty()) {
    std::ostringstream out;
    out << "training_samples,strategy,mae,smse,msll,train_seconds,predict_us\n";
    std::vector<int> sizes;
    for (int n : {100, 250, 500, 1000, 2000, 5000, 10000, 20000})
      if (n <= static_cast<int>(trainAll.size())) sizes.push_back(n);
    sizes.push_back(static_cast<int>(trainAll.size()));
    sizes.erase(std::unique(sizes.begin(), sizes.end()), sizes.end());
    for (int n : sizes) {
      std::cerr << "curve (Figure 5.7): " << n << " training rows\n";
      const dataset::DataSet train = d.subset(CrossValidation::sample(trainAll, n, rng));
      write(out, std::to_string(n), "IDW",
            CrossValidation::runOne(train, test, "se", Strategy::InverseDistance, a.idwNeighbors,
                                    nullptr, a));
      for (const auto& k : a.kernels) {
        const CrossValidation::Trained h = CrossValidation::trainKernel(train, k, a);
        for (Strategy s : {Strategy::Decomposition, Strategy::LocalOptimisation, Strategy::Full}) {
          if (s == Strategy::Full && n > 2 * a.maxFull) continue;
          write(out, std::to_string(n), CrossValidation::label(s, k),
                CrossValidation::runOne(train, s == Strategy::LocalOptimisation ? testGpo : test, k,
                                        s, 10, &h, a));
        }
      }
    }
    util::AtomicFileWriter::write(args.curveSize, [&](std::ostream& f) { f << out.str(); });
    std::cout << "wrote " << args.curveSize << "\n";
  }
  if (!args.curveNeighbors.empty()) {
    std::ostringstream out;
    out << "neighbors,strategy,mae,smse,msll,train_seconds,predict_us\n";
    const int n = d.info.dim == 2 ? 1000 : 2000;  // thesis 5.5.3
    const dataset::DataSet train = d.subset(CrossValidation::sample(trainAll, n, rng));
    for (const auto& k : a.kernels) {
      const CrossValidation::Trained h = CrossValidation::trainKernel(train, k, a);
      write(out, std::to_string(train.size()), CrossValidation::label(Strategy::Full, k),
            CrossValidation::runOne(train, test, k, Strategy::Full, 1, &h, a));
      for (int m : {5, 10, 25, 50, 75, 100}) {
        std::cerr << "curve (Figure 5.8): kernel " << k << ", M = " << m << "\n";
        for (Strategy s : {Strategy::Decomposition, Strategy::LocalOptimisation})
          write(out, std::to_string(m), CrossValidation::label(s, k),
                CrossValidation::runOne(train, s == Strategy::LocalOptimisation ? testGpo : test, k,
                                        s, m, &h, a));
      }
    }
    util::AtomicFileWriter::write(args.curveNeighbors, [&](std::ostream& f) { f << out.str(); });
    std::cout << "wrote " << args.curveNeighbors << "\n";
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
  const gp::CrossValidationOptions& cv = a.cv;
  if (d.info.dim != 2) throw std::runtime_error("--svg needs a 2D data set (dim 2)");
  gp::CostModelOptions o;
  o.kernel = a.svgKernel;
  o.strategy = Strategy::Decomposition;
  o.neighbors = m;
  o.maxTrainSamples = cv.maxTrain;
  o.train.restarts = cv.restarts;
  o.train.minNoiseRatio = cv.minNoise;
  o.target = cv.target;
  o.backTransform = cv.backTransform;
  o.features = cv.features;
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

void runEvaluate(const EvalArgs& args) {
  util::OutputFile::checkAll({{"--predictions", args.predictions},
                              {"--curve-size", args.curveSize},
                              {"--curve-neighbors", args.curveNeighbors},
                              {"--svg", args.svg}},
                             {{"--data", args.data}});
  if (!args.noCv && args.cv.folds < 2)
    throw std::runtime_error("--folds: " + std::to_string(args.cv.folds) +
                             " folds: cross-validation needs at least 2 (--no-cv skips it)");
  const dataset::DataSet d = dataset::DataSet::read(args.data);
  EvalArgs a = args;
  a.cv.neighbors = a.neighbors > 0 ? a.neighbors : (d.info.dim == 2 ? 25 : 50);
  a.cv.byRow = a.split == "row";
  if (!a.noCv) {
    const int units = CrossValidation::foldUnits(d, a.cv.byRow);
    if (a.cv.folds > units)
      throw std::runtime_error("--folds: " + std::to_string(a.cv.folds) + " folds but " + a.data +
                               " has only " + std::to_string(units) +
                               (a.cv.byRow ? " non-zero rows" : " trajectories") + " to split");
    crossValidate(d, a);
  }
  if (!a.curveSize.empty() || !a.curveNeighbors.empty()) curves(d, a);
  if (!a.svg.empty()) heatMap(d, a, a.cv.neighbors);
}

}  // namespace

void addEvaluateCommand(CLI::App& app) {
  auto a = std::make_shared<EvalArgs>();
  gp::CrossValidationOptions& cv = a->cv;
  CLI::App* c = app.add_subcommand(
      "evaluate",
      "Cross-validate GP cost models on a data set (MAE, sMSE, MSLL). Only rows with non-zero "
      "cost are scored (and trained on); training defaults are those of `train`");
  c->add_option("--data", a->data, "Data set file")->required()->check(CLI::ExistingFile);
  c->add_option("--folds", cv.folds,
                "Cross-validation folds, 2 to the number of trajectories (--split trajectory) "
                "or non-zero rows (--split row)")
      ->capture_default_str();
  c->add_flag("--no-cv", a->noCv,
              "Skip the cross-validation (only --curve-size, --curve-neighbors, --svg); default "
              "off");
  c->add_option(
       "--split", a->split,
       "Fold rows by trajectory (all rows of a trajectory in one fold, thesis 5.5.5) or by "
       "row (random non-zero rows; neighboring rows of a test trajectory stay in "
       "training)")
      ->check(CLI::IsMember({"trajectory", "row"}))
      ->capture_default_str();
  c->add_option("--kernels", cv.kernels, "Kernels to compare")
      ->delimiter(',')
      ->capture_default_str();
  c->add_option("--strategies", cv.strategies, "Strategies to compare")
      ->delimiter(',')
      ->capture_default_str();
  c->add_option("--neighbors", a->neighbors, "M for GPD/GPO (default 0: 25 in 2D, 50 in 3D)")
      ->check(CLI::Range(0, gp::CostModel::kMaxNeighbors));
  c->add_option("--idw-neighbors", cv.idwNeighbors, "M for IDW")->capture_default_str();
  c->add_option("--max-train", cv.maxTrain, "Rows for hyperparameter training (as in train)")
      ->capture_default_str();
  c->add_option("--max-full", cv.maxFull, "Rows a full GP conditions on (as in train)")
      ->capture_default_str();
  c->add_option("--max-test", cv.maxTest, "Test rows per fold")->capture_default_str();
  c->add_option("--gpo-max-test", cv.gpoMaxTest, "Test rows per fold for GPO (slow)")
      ->capture_default_str();
  c->add_option("--restarts", cv.restarts, "Optimiser restarts (as in train)")
      ->capture_default_str();
  c->add_option("--min-noise", cv.minNoise,
                "Lower bound of the noise sd sigma_n relative to the RMS of the training targets")
      ->check(CLI::Range(1e-6, 0.99))
      ->capture_default_str();
  c->add_option("--target", cv.target,
                "Output warp of the GP strategies: none or log (z = log(1 + y / c), c = median "
                "non-zero training cost); IDW always uses the costs")
      ->check(CLI::IsMember({"none", "log"}))
      ->capture_default_str();
  c->add_option("--back-transform", cv.backTransform,
                "Cost of a log-target prediction: median c (e^m - 1) or mean c (e^(m + s^2/2) - 1)")
      ->check(CLI::IsMember({"median", "mean"}))
      ->capture_default_str();
  c->add_option("--features", cv.features,
                "Kernel features of the GP strategies: endpoints, chord or auto (chord in 3D, "
                "endpoints in 2D and for se_geodesic); IDW always uses the end points")
      ->check(CLI::IsMember({"auto", "endpoints", "chord"}))
      ->capture_default_str();
  c->add_option("--threads", cv.threads, "Prediction threads (timings are per query)")
      ->capture_default_str();
  c->add_option("--seed", cv.seed, "Seed of folds, subsets and restarts")->capture_default_str();
  c->add_option("--predictions", a->predictions,
                "Write every cross-validation test row's prediction as CSV (strategy, fold, "
                "trajectory, inputs, cost, mean, sd); default: not written");
  c->add_option("--curve-size", a->curveSize,
                "Write Figure 5.7 (error vs training size) CSV; default: not written");
  c->add_option("--curve-neighbors", a->curveNeighbors,
                "Write Figure 5.8 (error vs M) CSV; default: not written");
  c->add_option("--svg", a->svg,
                "Write Figure 5.5 heat map (2D data sets) as SVG; default: not written");
  c->add_option("--svg-kernel", a->svgKernel, "Kernel of the heat map")->capture_default_str();
  c->callback([a] { runEvaluate(*a); });
}

}  // namespace ompl_deform::cli
