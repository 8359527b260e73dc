// gp_benchmark: per-prediction latency and accuracy of GPF (n = 1000), GPD-SE, GPD-NN (M = 50),
// GPO, IDW and scikit-learn's full GP on the same data in one invocation; training time on
// 1,000 and 3,000 samples. Data: --data FILE (a project data set) or synthetic 2D and 3D sets.
//   gp_benchmark [--data FILE]... [--queries N] [--no-3000] [--train-only] [--no-sklearn]
//                [--features auto|endpoints|chord]
//   gp_benchmark --write-synthetic FILE --dim D --rows N
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "Synthetic.h"
#include "ompl_deform/gp/CostModel.h"
#include "ompl_deform/gp/HyperparameterTrainer.h"
#include "ompl_deform/gp/Metrics.h"
#include "ompl_deform/gp/TrajectoryFeatures.h"

using namespace ompl_deform;
using namespace ompl_deform::gp;
using Clock = std::chrono::steady_clock;

namespace {

struct Row {
  std::string name;
  int n = 0, m = 0;
  double medianUs = 0, batch1Us = 0, batch2Us = 0, trainS = 0;
  Scores s;
};

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

dataset::DataSet subset(const dataset::DataSet& d, int begin, int end) {
  dataset::DataSet s;
  s.info = d.info;
  s.inputs = d.inputs.middleRows(begin, end - begin);
  s.costs = d.costs.segment(begin, end - begin);
  s.trajectoryIds.assign(d.trajectoryIds.begin() + begin, d.trajectoryIds.begin() + end);
  return s;
}

dataset::DataSet nonZeroShuffled(const dataset::DataSet& d, unsigned seed) {
  std::vector<int> idx;
  for (int i = 0; i < d.size(); ++i)
    if (d.costs[i] > 0) idx.push_back(i);
  std::mt19937 rng(seed);
  std::shuffle(idx.begin(), idx.end(), rng);
  dataset::DataSet s;
  s.info = d.info;
  s.inputs.resize(idx.size(), d.inputDim());
  s.costs.resize(idx.size());
  for (size_t i = 0; i < idx.size(); ++i) {
    s.inputs.row(i) = d.inputs.row(idx[i]);
    s.costs[i] = d.costs[idx[i]];
    s.trajectoryIds.push_back(d.trajectoryIds[idx[i]]);
  }
  return s;
}

Row measure(const std::string& name, const CostModel& model, const dataset::DataSet& test,
            int maxQueries, double trainS) {
  Row r;
  r.name = name;
  r.n = model.size();
  r.m = model.strategy() == Strategy::Full ? model.size() : model.neighbors();
  r.trainS = trainS;
  const int q = std::min(maxQueries, test.size());
  std::vector<double> us(q);
  Eigen::VectorXd mean(q), var(q);
  for (int i = 0; i < q; ++i) {
    const Eigen::VectorXd x = test.inputs.row(i).transpose();
    const auto t = Clock::now();
    const Prediction p = model.predict(x.data());
    us[i] = 1e6 * since(t);
    mean[i] = p.mean;
    var[i] = p.variance;
  }
  std::nth_element(us.begin(), us.begin() + q / 2, us.end());
  r.medianUs = us[q / 2];
  const Eigen::MatrixXd xq = test.inputs.topRows(q);
  Eigen::VectorXd m2, v2;
  auto t = Clock::now();
  model.predictBatch(xq, m2, v2, 1);
  r.batch1Us = 1e6 * since(t) / q;
  t = Clock::now();
  model.predictBatch(xq, m2, v2, 2);
  r.batch2Us = 1e6 * since(t) / q;
  r.s =
      Metrics::score(test.costs.head(q), mean, var, model.trainingMean(), model.trainingVariance());
  return r;
}

std::string findPython() {
  for (const char* py : {"python3", "/usr/bin/python3"})
    if (std::system((std::string(py) + " -c 'import sklearn' > /dev/null 2>&1").c_str()) == 0)
      return py;
  return "";
}

void writeCsv(const std::string& path, const Eigen::MatrixXd& x, const Eigen::VectorXd& y) {
  std::ofstream o(path);
  o.precision(17);
  for (int i = 0; i < x.rows(); ++i) {
    for (int j = 0; j < x.cols(); ++j) o << x(i, j) << ",";
    o << y[i] << "\n";
  }
}

bool sklearnRow(const dataset::DataSet& train, const dataset::DataSet& test, int queries,
                FeatureKind fk, Row& r) {
  const std::string py = findPython();
  if (py.empty()) return false;
  const int dim = train.info.dim;
  const std::string dir = "/tmp", tag = std::to_string(::getpid());
  const int q = std::min(queries, test.size());
  // The features our models use, so that both GPs see the same inputs.
  const double radius = train.info.radius > 0 ? train.info.radius : 1.0;
  writeCsv(dir + "/gpb_train" + tag + ".csv",
           TrajectoryFeatures::embed(train.inputs, dim, fk, radius), train.costs);
  writeCsv(dir + "/gpb_test" + tag + ".csv",
           TrajectoryFeatures::embed(test.inputs.topRows(q), dim, fk, radius), test.costs.head(q));
  const std::string cmd = py + " " + OMPL_DEFORM_SOURCE_DIR + "/tests/gp/sklearn_gp.py bench " +
                          dir + "/gpb_train" + tag + ".csv " + dir + "/gpb_test" + tag + ".csv " +
                          dir + "/gpb_out" + tag + ".json";
  if (std::system(cmd.c_str()) != 0) return false;
  const auto j = nlohmann::json::parse(std::ifstream(dir + "/gpb_out" + tag + ".json"));
  const auto m = j["mean"].get<std::vector<double>>(), s = j["std"].get<std::vector<double>>();
  Eigen::VectorXd mean(q), var(q);
  for (int i = 0; i < q; ++i) {
    mean[i] = std::max(0.0, m[i]);
    var[i] = s[i] * s[i];
  }
  r.name = "sklearn-GPF";
  r.n = train.size();
  r.m = train.size();
  r.trainS = j["train_seconds"].get<double>();
  r.medianUs = 1e6 * j["median_single_seconds"].get<double>();
  r.batch1Us = 1e6 * j["batch_seconds"].get<double>() / q;
  r.batch2Us = NAN;
  const double mu = train.costs.mean(), v = (train.costs.array() - mu).square().mean();
  r.s = Metrics::score(test.costs.head(q), mean, var, mu, v);
  for (const char* f : {"/gpb_train", "/gpb_test"}) std::remove((dir + f + tag + ".csv").c_str());
  std::remove((dir + "/gpb_out" + tag + ".json").c_str());
  return true;
}

struct BenchOptions {
  int queries = 1000;
  bool train3000 = true, trainOnly = false, sklearn = true;
  std::string features = "auto";  // CostModelOptions::features of every model
};

void benchmark(const dataset::DataSet& raw, const BenchOptions& opt) {
  const int queries = opt.queries;
  const bool train3000 = opt.train3000, trainOnly = opt.trainOnly;
  CostModelOptions fo;
  fo.features = opt.features;
  const FeatureKind fk = CostModel::resolveFeatures(fo, raw.info.dim);
  const dataset::DataSet all = nonZeroShuffled(raw, 7);
  const int nTest = std::min(1000, all.size() / 5);
  const dataset::DataSet test = subset(all, 0, nTest), train = subset(all, nTest, all.size());
  const dataset::DataSet train1000 = subset(train, 0, std::min(1000, train.size()));
  std::cout << "\n== data set '" << raw.info.object << "' (dim " << raw.info.dim
            << "): " << train.size() << " training rows (non-zero), " << nTest << " test rows, "
            << std::min(queries, nTest) << " timed queries ==\n";
  if (!trainOnly) {
    std::vector<Row> rows;
    auto fit = [&](const dataset::DataSet& d, const std::string& k, Strategy s, int m, double& sec,
                   const CostModel* hyper) {
      CostModelOptions o;
      o.kernel = k;
      o.strategy = s;
      o.neighbors = m;
      if (s != Strategy::InverseDistance) o.features = opt.features;
      if (hyper) {
        o.presetKernel = hyper->kernel().clone();
        o.presetLogNoise = hyper->logNoise();
      }
      const auto t = Clock::now();
      auto model = CostModel::fit(d, o);
      sec = since(t) + (hyper ? hyper->trainResult().seconds : 0.0);
      return model;
    };
    for (const std::string k : {"se", "nn"}) {
      const std::string K = k == "se" ? "SE" : "NN";
      double sec = 0;
      std::cerr << "training GPF-" << K << " on " << train1000.size() << " rows\n";
      const auto gpf = fit(train1000, k, Strategy::Full, 1, sec, nullptr);
      rows.push_back(measure("GPF-" + K, *gpf, test, queries, sec));
      // GPD: same hyperparameters (trained on <= 1000 rows), neighbors from all training rows.
      const auto gpd = fit(train, k, Strategy::Decomposition, 50, sec, gpf.get());
      rows.push_back(measure("GPD-" + K, *gpd, test, queries, sec));
      const auto gpo = fit(train, k, Strategy::LocalOptimisation, 50, sec, gpf.get());
      rows.push_back(measure("GPO-" + K, *gpo, test, std::min(queries, 100), sec));
    }
    double sec = 0;
    const auto idw = fit(train, "se", Strategy::InverseDistance, 10, sec, nullptr);
    rows.push_back(measure("IDW", *idw, test, queries, sec));
    Row sk;
    std::cerr << "running scikit-learn GaussianProcessRegressor on " << train1000.size()
              << " rows\n";
    const bool haveSk = opt.sklearn && sklearnRow(train1000, test, queries, fk, sk);
    if (haveSk) rows.push_back(sk);

    const double ref = rows[0].medianUs;
    std::cout << std::left << std::setw(13) << "strategy" << std::right << std::setw(6) << "n"
              << std::setw(6) << "M" << std::setw(12) << "median us" << std::setw(10) << "x GPF-SE"
              << std::setw(11) << "batch1 us" << std::setw(11) << "batch2 us" << std::setw(10)
              << "MAE" << std::setw(10) << "sMSE" << std::setw(9) << "MSLL" << std::setw(10)
              << "train s"
              << "\n";
    for (const Row& r : rows)
      std::cout << std::left << std::setw(13) << r.name << std::right << std::setw(6) << r.n
                << std::setw(6) << r.m << std::fixed << std::setprecision(1) << std::setw(12)
                << r.medianUs << std::setprecision(3) << std::setw(10) << r.medianUs / ref
                << std::setprecision(1) << std::setw(11) << r.batch1Us << std::setw(11)
                << r.batch2Us << std::setprecision(4) << std::setw(10) << r.s.mae << std::scientific
                << std::setprecision(2) << std::setw(10) << r.s.smse << std::fixed
                << std::setprecision(3) << std::setw(9) << r.s.msll << std::setprecision(2)
                << std::setw(10) << r.trainS << "\n";
    auto find = [&](const std::string& n) -> const Row& {
      return *std::find_if(rows.begin(), rows.end(), [&](const Row& r) { return r.name == n; });
    };
    const Row &gpdNn = find("GPD-NN"), &gpfNn = find("GPF-NN");
    std::cout << "target GPD-NN <= 20 us/prediction: " << gpdNn.medianUs << " us -> "
              << (gpdNn.medianUs <= 20 ? "met" : "NOT met") << "\n"
              << "target GPD-NN accuracy within 5 % of GPF-NN: MAE ratio "
              << gpdNn.s.mae / gpfNn.s.mae << ", sMSE ratio " << gpdNn.s.smse / gpfNn.s.smse
              << " -> " << (gpdNn.s.mae <= 1.05 * gpfNn.s.mae ? "met" : "NOT met") << " (MAE)\n";
    if (haveSk)
      std::cout << "scikit-learn full GP: " << sk.medianUs / gpdNn.medianUs
                << "x the GPD-NN latency, sMSE " << sk.s.smse << "\n";
  }
  // Training time (hyperparameter optimisation with restarts) on 1,000 and 3,000 rows, with
  // restarts on 1 and on 2 threads.
  for (int n : {1000, 3000}) {
    if (n > train.size() || (n == 3000 && !train3000)) continue;
    for (const std::string k : {"se", "nn"})
      for (int threads : {1, 2}) {
        const dataset::DataSet d = subset(train, 0, n);
        Eigen::MatrixXd x = TrajectoryFeatures::embed(d.inputs, d.info.dim, fk,
                                                      d.info.radius > 0 ? d.info.radius : 1.0);
        Eigen::VectorXd y = d.costs.array() - d.costs.mean();
        KernelPtr kern = makeKernel(k, d.info.dim);
        double ln = 0;
        TrainOptions o;
        o.threads = threads;
        const TrainResult r = HyperparameterTrainer::train(*kern, ln, x, y, o);
        std::cout << "training " << k << " on " << n << " rows, " << threads
                  << " thread(s): " << std::setprecision(2) << r.seconds << " s (" << r.restartsRun
                  << " restarts, " << r.evaluations << " evaluations, log ML " << r.initialLml
                  << " -> " << r.finalLml << ")"
                  << (n == 1000 ? (r.seconds < 5 ? "  target < 5 s met" : "  target < 5 s NOT met")
                                : "")
                  << "\n";
      }
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> files;
  int dim = 2, rowsN = 5000;
  BenchOptions opt;
  std::string writeFile;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw std::runtime_error(a + " needs a value");
      return argv[++i];
    };
    if (a == "--data")
      files.push_back(next());
    else if (a == "--queries")
      opt.queries = std::stoi(next());
    else if (a == "--no-3000")
      opt.train3000 = false;
    else if (a == "--train-only")
      opt.trainOnly = true;
    else if (a == "--no-sklearn")
      opt.sklearn = false;
    else if (a == "--features")
      opt.features = next();
    else if (a == "--write-synthetic")
      writeFile = next();
    else if (a == "--dim")
      dim = std::stoi(next());
    else if (a == "--rows")
      rowsN = std::stoi(next());
    else {
      std::cerr << "usage: gp_benchmark [--data FILE]... [--queries N] [--no-3000] [--train-only]"
                   " [--no-sklearn] [--features auto|endpoints|chord]\n"
                   "       gp_benchmark --write-synthetic FILE [--dim 2|3] [--rows N]\n";
      return 2;
    }
  }
  try {
    if (!writeFile.empty()) {
      gp::test::syntheticDataSet(rowsN, dim, 42, 7, 0.02).write(writeFile);
      std::cout << "wrote " << writeFile << "\n";
      return 0;
    }
    if (files.empty()) {
      std::cout
          << "no --data given: synthetic smooth cost functions (2D 5,000 rows, 3D 8,000 rows)\n";
      auto d2 = gp::test::syntheticDataSet(5000, 2, 1, 7, 0.02);
      d2.info.object = "synthetic-2d";
      benchmark(d2, opt);
      auto d3 = gp::test::syntheticDataSet(8000, 3, 2, 7, 0.02);
      d3.info.object = "synthetic-3d";
      benchmark(d3, opt);
    }
    for (const auto& f : files) benchmark(dataset::DataSet::read(f), opt);
  } catch (const std::exception& e) {
    std::cerr << "gp_benchmark: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
