#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <utility>

#include "Synthetic.h"
#include "ompl_deform/gp/CostModel.h"
#include "ompl_deform/gp/ExactGp.h"
#include "ompl_deform/gp/GpError.h"
#include "ompl_deform/gp/HyperparameterTrainer.h"
#include "ompl_deform/gp/SeArdKernel.h"
#include "ompl_deform/gp/TrajectoryFeatures.h"
#include "ompl_deform/gp/TrajectorySeKernel.h"

using namespace ompl_deform::gp;

namespace {

void makeData(int n, int dim, unsigned seed, Eigen::MatrixXd& x, Eigen::VectorXd& y) {
  const auto ds = test::syntheticDataSet(n, dim, seed);
  x = TrajectoryFeatures::embed(ds.inputs, dim);
  y = ds.costs;
}

/* A python3 that can import sklearn (the pyenv shim may lack it), or "" if none. */
std::string findPython() {
  for (const char* py : {"python3", "/usr/bin/python3"}) {
    const std::string cmd = std::string(py) + " -c 'import sklearn' > /dev/null 2>&1";
    if (std::system(cmd.c_str()) == 0) return py;
  }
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

}  // namespace

TEST(ExactGp, MatchesDenseSolve) {
  Eigen::MatrixXd x, xt;
  Eigen::VectorXd y, yt;
  makeData(40, 3, 1, x, y);
  makeData(5, 3, 2, xt, yt);
  TrajectorySeKernel k(3);
  Eigen::VectorXd p(4);
  p << -0.3, 0.1, -0.5, 0.4;
  k.setLogParams(p);
  const double ln = std::log(0.05);
  ExactGp gp(k, ln);
  gp.fit(x, y);
  // Independent truth: explicit inverse of K + sn^2 I by LU, kernel by direct evaluation.
  const int n = 40;
  Eigen::MatrixXd kk(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) kk(i, j) = k.eval(x.row(i), x.row(j));
  kk.diagonal().array() += std::exp(2 * ln);
  const Eigen::MatrixXd inv = kk.fullPivLu().inverse();
  const double mu = y.mean();
  for (int t = 0; t < 5; ++t) {
    Eigen::VectorXd ks(n);
    for (int i = 0; i < n; ++i) ks[i] = k.eval(x.row(i), xt.row(t));
    const double m = mu + ks.dot(inv * (y.array() - mu).matrix());
    const double v = k.eval(xt.row(t), xt.row(t)) - ks.dot(inv * ks) + std::exp(2 * ln);
    const Prediction pr = gp.predict(xt.row(t).transpose());
    EXPECT_NEAR(pr.mean, m, 1e-8 * (1 + std::abs(m)));
    EXPECT_NEAR(pr.variance, v, 1e-8);
  }
  const Eigen::VectorXd yc = y.array() - mu;
  const double lml =
      -0.5 * yc.dot(inv * yc) - 0.5 * std::log(kk.determinant()) - 0.5 * n * std::log(2 * M_PI);
  EXPECT_NEAR(gp.logMarginalLikelihood(), lml, 1e-8 * std::abs(lml));
}

TEST(ExactGp, LogMarginalLikelihoodGradient) {
  // n = 300 takes the blocked, threaded inverse (10 blocks over 1 and 3 threads).
  for (const auto& [n, threads] : {std::pair{30, 0}, std::pair{300, 1}, std::pair{300, 3}}) {
    Eigen::MatrixXd x;
    Eigen::VectorXd y;
    makeData(n, 2, 3, x, y);
    y.array() -= y.mean();
    for (const auto& name : {"se", "nn"}) {
      KernelPtr k = makeKernel(name, 2);
      Eigen::VectorXd p = k->initialLogParams(x, y);
      k->setLogParams(p);
      const double ln = std::log(0.1);
      Eigen::VectorXd g;
      ExactGp::logMarginalLikelihood(*k, ln, x, y, &g, threads);
      for (int i = 0; i <= k->numParams(); ++i) {
        auto f = [&](double h) {
          Eigen::VectorXd q = p;
          double lq = ln;
          if (i < k->numParams())
            q[i] += h;
          else
            lq += h;
          KernelPtr c = k->clone();
          c->setLogParams(q);
          return ExactGp::logMarginalLikelihood(*c, lq, x, y);
        };
        const double fd = (f(1e-5) - f(-1e-5)) / 2e-5;
        EXPECT_NEAR(g[i], fd, 1e-4 * (1 + std::abs(fd))) << name << " n " << n << " param " << i;
      }
    }
  }
}

TEST(ExactGp, TrainingResultDoesNotDependOnThreads) {
  // 3 restarts on a 300-row subset of 400 rows, then the polish on all rows.
  Eigen::MatrixXd x;
  Eigen::VectorXd y;
  makeData(400, 2, 8, x, y);
  y.array() -= y.mean();
  for (const auto& name : {"se", "nn"}) {
    TrainOptions o;
    o.restarts = 3;
    o.maxIterations = 30;
    o.stopWhenConverged = false;
    KernelPtr k1 = makeKernel(name, 2), k2 = makeKernel(name, 2);
    double ln1 = 0, ln2 = 0;
    o.threads = 1;
    const TrainResult r1 = HyperparameterTrainer::train(*k1, ln1, x, y, o);
    o.threads = 3;
    const TrainResult r2 = HyperparameterTrainer::train(*k2, ln2, x, y, o);
    EXPECT_EQ(r1.restartsRun, 3);
    EXPECT_EQ(r2.restartsRun, 3);
    EXPECT_NEAR(r1.finalLml, r2.finalLml, 1e-8 * std::abs(r1.finalLml)) << name;
    EXPECT_LT((k1->logParams() - k2->logParams()).cwiseAbs().maxCoeff(), 1e-6) << name;
    EXPECT_NEAR(ln1, ln2, 1e-6) << name;
    EXPECT_GT(r1.finalLml, r1.initialLml) << name;
  }
}

TEST(ExactGp, RestartsStopAtARepeatedOptimum) {
  // A smooth problem with one optimum: later restarts find the first one's optimum again, so
  // training stops early and loses nothing against running all six.
  Eigen::MatrixXd x;
  Eigen::VectorXd y;
  makeData(120, 2, 9, x, y);
  y.array() -= y.mean();
  KernelPtr k = makeKernel("se", 2);
  double ln = 0;
  TrainOptions o;
  o.restarts = 6;
  const TrainResult r = HyperparameterTrainer::train(*k, ln, x, y, o);
  o.stopWhenConverged = false;
  KernelPtr k2 = makeKernel("se", 2);
  double ln2 = 0;
  const TrainResult all = HyperparameterTrainer::train(*k2, ln2, x, y, o);
  EXPECT_EQ(all.restartsRun, 6);
  EXPECT_LT(r.restartsRun, 6);
  EXPECT_GE(r.finalLml, all.finalLml - 1e-4 * std::abs(all.finalLml) - 0.1);
}

TEST(ExactGp, TrainingRaisesLogMarginalLikelihood) {
  Eigen::MatrixXd x;
  Eigen::VectorXd y;
  makeData(150, 2, 4, x, y);
  y.array() -= y.mean();
  for (const auto& name : {"se", "nn"}) {
    KernelPtr k = makeKernel(name, 2);
    double ln = 0;
    TrainOptions o;
    o.restarts = 2;
    const TrainResult r = HyperparameterTrainer::train(*k, ln, x, y, o);
    EXPECT_GT(r.finalLml, r.initialLml + 1.0) << name;
    EXPECT_NEAR(ExactGp::logMarginalLikelihood(*k, ln, x, y), r.finalLml,
                1e-6 * std::abs(r.finalLml));
  }
}

TEST(ExactGp, FailedFactorisationIsReported) {
  Eigen::MatrixXd k = -Eigen::MatrixXd::Identity(3, 3);
  Eigen::LLT<Eigen::MatrixXd> llt;
  try {
    ExactGp::factorise(k, llt);
    FAIL() << "expected GpError";
  } catch (const GpError& e) {
    EXPECT_NE(std::string(e.what()).find("3 x 3"), std::string::npos) << e.what();
  }
}

TEST(ExactGp, MatchesScikitLearnWithFixedHyperparameters) {
  const std::string py = findPython();
  if (py.empty()) GTEST_SKIP() << "python3 with scikit-learn not available";
  const std::string script = std::string(OMPL_DEFORM_SOURCE_DIR) + "/tests/gp/sklearn_gp.py";
  Eigen::MatrixXd x, xt;
  Eigen::VectorXd y, yt;
  makeData(60, 3, 7, x, y);
  makeData(20, 3, 8, xt, yt);
  // Two equivalent kernels: SE-ARD with per-feature length-scales, and the trajectory SE
  // whose grouped length-scales become per-feature length-scales of sklearn's RBF.
  struct Case {
    KernelPtr kernel;
    std::vector<double> ls;
  };
  SeArdKernel ard(7);
  Eigen::VectorXd pa(8);
  pa << 0.1, -0.2, 0.3, -0.1, 0.2, 0.0, -0.4, 0.3;
  ard.setLogParams(pa);
  TrajectorySeKernel traj(3);
  Eigen::VectorXd pt(4);
  pt << -0.2, 0.1, -0.6, 0.25;
  traj.setLogParams(pt);
  std::vector<Case> cases;
  cases.push_back({ard.clone(), {}});
  for (int j = 0; j < 7; ++j) cases[0].ls.push_back(std::exp(pa[j]));
  cases.push_back({traj.clone(), {}});
  for (int g : {0, 0, 0, 1, 1, 1, 2}) cases[1].ls.push_back(std::exp(pt[g]));
  const std::string dir = ::testing::TempDir();
  writeCsv(dir + "/gp_train.csv", x, y);
  writeCsv(dir + "/gp_test.csv", xt, yt);
  const double ln = std::log(0.03);
  for (const Case& c : cases) {
    const double sf2 = c.kernel->signalVariance();
    {
      std::ofstream o(dir + "/gp_params.json");
      o.precision(17);
      nlohmann::json j{{"length_scales", c.ls}, {"sf2", sf2}, {"sn2", std::exp(2 * ln)}};
      o << j.dump();
    }
    const std::string cmd = py + " " + script + " predict " + dir + "/gp_train.csv " + dir +
                            "/gp_test.csv " + dir + "/gp_params.json " + dir + "/gp_out.csv";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    ExactGp gp(*c.kernel, ln);
    gp.fit(x, y);
    std::ifstream in(dir + "/gp_out.csv");
    for (int t = 0; t < xt.rows(); ++t) {
      double m, s;
      char comma;
      ASSERT_TRUE(in >> m >> comma >> s);
      const Prediction p = gp.predict(xt.row(t).transpose());
      EXPECT_NEAR(p.mean, m, 1e-7 * (1 + std::abs(m))) << c.kernel->name() << " row " << t;
      EXPECT_NEAR(std::sqrt(p.variance), s, 1e-7) << c.kernel->name() << " row " << t;
    }
  }
}
