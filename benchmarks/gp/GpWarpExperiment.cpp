// gp_warp_cv: 10-fold sMSE / MAE of GPD-NN with target "none" and "log" (CostModelOptions::
// target; both back-transforms) for each M given, and of IDW (M = 10), with folds by trajectory
// or by random non-zero rows; at most 300 test rows per fold, 2 restarts, hyperparameters
// trained once per fold and target and shared by the values of M (as `ompl-deform evaluate`).
//   gp_warp_cv FILE traj|row FOLDS M [M ...]
// Measured (`gp_warp_cv demos/models/<set>.ds traj|row 10 25 50`, 2 cores, about 1 min each),
// sMSE / MAE, mean over 10 folds:
//   set, folds       IDW M=10     none M=25    none M=50    log M=25     log M=50   (median)
//   curtain, traj    0.633/133.8  0.541/132.3  0.561/132.2  0.502/104.8  0.504/104.6
//   curtain, row     0.523/113.0  0.243/86.6   0.248/87.4   0.321/77.1   0.309/76.6
//   foam cube, traj  0.337/12.05  0.413/12.07  0.400/11.70  0.295/9.22   0.264/8.49
//   foam cube, row   0.184/8.23   0.103/4.20   0.102/4.09   0.092/3.87   0.091/3.79
// The lognormal-mean back-transform is within 0.013 sMSE of the median and has the higher MAE
// in 7 of 8 cells (TargetTransform explains the default). These figures predate the noise
// floor of hyperparameter training (TrainOptions::minNoiseRatio 0.1, before 1e-3), which
// lowers the curtain's sMSE by trajectory most (curtain 4,693, target none: 0.55 -> 0.34).
#include <algorithm>
#include <iomanip>
#include <iostream>
#include <map>
#include <random>

#include "ompl_deform/gp/CostModel.h"
#include "ompl_deform/gp/Metrics.h"

using namespace ompl_deform;
using namespace ompl_deform::gp;

namespace {}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::cerr << "usage: gp_warp_cv FILE traj|row FOLDS M [M ...]\n";
    return 2;
  }
  const dataset::DataSet d = dataset::DataSet::read(argv[1]);
  const bool byTraj = std::string(argv[2]) == "traj";
  const int folds = std::atoi(argv[3]);
  std::vector<int> ms;
  for (int i = 4; i < argc; ++i) ms.push_back(std::atoi(argv[i]));
  std::mt19937_64 rng(1);
  std::vector<int> nz, foldOf(d.size());
  for (int i = 0; i < d.size(); ++i)
    if (d.costs[i] > 0) nz.push_back(i);
  if (byTraj) {
    std::vector<std::int64_t> ids(d.trajectoryIds.begin(), d.trajectoryIds.end());
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    std::shuffle(ids.begin(), ids.end(), rng);
    std::map<std::int64_t, int> fo;
    for (size_t i = 0; i < ids.size(); ++i) fo[ids[i]] = static_cast<int>(i % folds);
    for (int i = 0; i < d.size(); ++i) foldOf[i] = fo[d.trajectoryIds[i]];
  } else {
    std::vector<int> p = nz;
    std::shuffle(p.begin(), p.end(), rng);
    for (size_t i = 0; i < p.size(); ++i) foldOf[p[i]] = static_cast<int>(i % folds);
  }
  std::vector<std::string> order;
  std::map<std::string, std::vector<double>> smse, mae;
  for (int f = 0; f < folds; ++f) {
    std::vector<int> tr, te;
    for (int i : nz) (foldOf[i] == f ? te : tr).push_back(i);
    std::shuffle(te.begin(), te.end(), rng);
    if (te.size() > 300) te.resize(300);
    const dataset::DataSet train = d.subset(tr), test = d.subset(te);
    auto run = [&](const std::string& name, const CostModelOptions& o) {
      const CostModelPtr model = CostModel::fit(train, o);
      Eigen::VectorXd m, v;
      model->predictBatch(test.inputs, m, v, 2);
      const Scores s =
          Metrics::score(test.costs, m, v, model->trainingMean(), model->trainingVariance());
      if (!smse.count(name)) order.push_back(name);
      smse[name].push_back(s.smse);
      mae[name].push_back(s.mae);
      return model;
    };
    CostModelOptions idw;
    idw.strategy = Strategy::InverseDistance;
    idw.neighbors = 10;
    run("IDW M=10", idw);
    for (const std::string target : {"none", "log"}) {
      CostModelOptions o;
      o.kernel = "nn";
      o.target = target;
      o.neighbors = ms[0];
      o.train.restarts = 2;
      const CostModelPtr trained = CostModel::fit(train, o);  // hyperparameters of this fold
      o.presetKernel = trained->kernel().clone();
      o.presetLogNoise = trained->logNoise();
      for (int m : ms) {
        o.neighbors = m;
        for (const std::string back : {"median", "mean"}) {
          if (target == "none" && back == "mean") continue;
          o.backTransform = back;
          run("GPD-NN M=" + std::to_string(m) + " " + target +
                  (target == "log" ? " (" + back + ")" : std::string()),
              o);
        }
      }
    }
    std::cerr << "fold " << f + 1 << "/" << folds << " done\n";
  }
  std::cout << argv[1] << ", " << folds << " folds by " << (byTraj ? "trajectory" : "row")
            << ", mean +- 95 % interval over folds\n";
  for (const auto& name : order) {
    const Interval s = Metrics::interval(smse[name]), a = Metrics::interval(mae[name]);
    std::cout << std::left << std::setw(26) << name << std::fixed << std::setprecision(3)
              << " sMSE " << s.mean << " +- " << s.halfWidth << "   MAE " << std::setprecision(4)
              << a.mean << " +- " << a.halfWidth << "\n";
  }
}
