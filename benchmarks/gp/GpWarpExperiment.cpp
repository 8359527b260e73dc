// gp_warp_cv: 10-fold sMSE/MAE of GPD-NN on raw costs, of GPD-NN on log(1 + y / c) (c = median
// training cost; back-transformed lognormal mean, and median c (e^m - 1)) and of IDW (M = 10),
// with folds by trajectory or by random non-zero rows; 300 test rows per fold, 2 restarts.
// An experiment, not a library option yet: the warp lives here only.
//   gp_warp_cv FILE traj|row FOLDS M
#include <algorithm>
#include <iostream>
#include <map>
#include <random>
#include "ompl_deform/gp/CostModel.h"
#include "ompl_deform/gp/Metrics.h"
using namespace ompl_deform;
using namespace ompl_deform::gp;
cost::DataSet sub(const cost::DataSet& d, const std::vector<int>& r) {
  cost::DataSet s;
  s.info = d.info;
  s.inputs.resize(r.size(), d.inputDim());
  s.costs.resize(r.size());
  s.trajectoryIds.resize(r.size());
  for (size_t i = 0; i < r.size(); ++i) {
    s.inputs.row(i) = d.inputs.row(r[i]);
    s.costs[i] = d.costs[r[i]];
    s.trajectoryIds[i] = d.trajectoryIds[r[i]];
  }
  return s;
}
int main(int argc, char** argv) {
  if (argc < 5) {
    std::cerr << "usage: gp_warp_cv FILE traj|row FOLDS M\n";
    return 2;
  }
  auto d = cost::DataSet::load(argv[1]);
  bool byTraj = std::string(argv[2]) == "traj";
  int folds = std::atoi(argv[3]);
  int M = std::atoi(argv[4]);
  std::mt19937_64 rng(1);
  std::vector<int> nz;
  for (int i = 0; i < d.size(); ++i)
    if (d.costs[i] > 0) nz.push_back(i);
  std::map<long, int> fo;
  std::vector<int> foldOf(d.size());
  if (byTraj) {
    std::vector<long> ids(d.trajectoryIds.begin(), d.trajectoryIds.end());
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    std::shuffle(ids.begin(), ids.end(), rng);
    for (size_t i = 0; i < ids.size(); ++i) fo[ids[i]] = i % folds;
    for (int i = 0; i < d.size(); ++i) foldOf[i] = fo[d.trajectoryIds[i]];
  } else {
    std::vector<int> p = nz;
    std::shuffle(p.begin(), p.end(), rng);
    for (size_t i = 0; i < p.size(); ++i) foldOf[p[i]] = i % folds;
  }
  std::map<std::string, std::vector<double>> sm, mae;
  for (int f = 0; f < folds; ++f) {
    std::vector<int> tr, te;
    for (int i : nz) (foldOf[i] == f ? te : tr).push_back(i);
    std::shuffle(te.begin(), te.end(), rng);
    if (te.size() > 300) te.resize(300);
    auto train = sub(d, tr), test = sub(d, te);
    auto score = [&](const std::string& name, const Eigen::VectorXd& m, const Eigen::VectorXd& v) {
      auto s = Metrics::score(test.costs, m, v, train.costs.mean(),
                              (train.costs.array() - train.costs.mean()).square().mean());
      sm[name].push_back(s.smse);
      mae[name].push_back(s.mae);
    };
    CostModelOptions o;
    o.kernel = "nn";
    o.neighbors = M;
    o.train.restarts = 2;
    Eigen::VectorXd m, v;
    {
      auto mod = CostModel::fit(train, o);
      mod->predictBatch(test.inputs, m, v, 2);
      score("GPD-NN raw", m, v);
    }
    {
      CostModelOptions oi = o;
      oi.strategy = Strategy::InverseDistance;
      oi.neighbors = 10;
      auto mod = CostModel::fit(train, oi);
      mod->predictBatch(test.inputs, m, v, 2);
      score("IDW", m, v);
    }
    for (double cf : {1.0}) {
      std::vector<double> ys(train.costs.data(), train.costs.data() + train.size());
      std::nth_element(ys.begin(), ys.begin() + ys.size() / 2, ys.end());
      double c = cf * ys[ys.size() / 2];
      cost::DataSet tw = train;
      for (int i = 0; i < tw.size(); ++i) tw.costs[i] = std::log1p(train.costs[i] / c);
      auto mod = CostModel::fit(tw, o);
      mod->predictBatch(test.inputs, m, v, 2);
      // predictions: m clamped >=0 in z (fine: z>=0 for y>=0); v includes noise
      Eigen::VectorXd mm(m.size()), md(m.size()), vv(m.size());
      for (int i = 0; i < m.size(); ++i) {
        const double s2 = std::min(v[i], 4.0);  // variance of z capped at 4
        mm[i] = c * (std::exp(m[i] + 0.5 * s2) - 1);
        md[i] = c * (std::exp(m[i]) - 1);
        vv[i] = c * c * std::exp(2 * m[i] + s2) * (std::exp(s2) - 1) + 1e-12;
      }
      score("GPD-NN log mean", mm, vv);
      score("GPD-NN log median", md, vv);
    }
    std::cerr << "fold " << f << " done\n";
  }
  for (auto& [k, v] : sm) {
    double a = 0, b = 0;
    for (double x : v) a += x;
    for (double x : mae[k]) b += x;
    std::cout << k << ": sMSE " << a / v.size() << " MAE " << b / v.size() << "\n";
  }
}
