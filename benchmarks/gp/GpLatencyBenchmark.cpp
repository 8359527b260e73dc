// gp_latency: per-prediction latency of GPD (M = 50) on one core, with the predictions written
// out so that two builds can be compared to rounding.
//   gp_latency --data FILE [--kernel nn|se] [--neighbors M] [--queries N] [--repeat R]
//              [--target none|log] [--features auto|endpoints|chord] [--out predictions.txt]
//              [--compare predictions.txt]
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "ompl_deform/gp/CostModel.h"

using namespace ompl_deform;
using namespace ompl_deform::gp;
using Clock = std::chrono::steady_clock;

namespace {
/* CPU time of this thread: unaffected by time spent descheduled on a shared machine. */
double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}
}  // namespace

int main(int argc, char** argv) {
  std::string data, kernel = "nn", out, compare, target = "none", features = "auto";
  int m = 50, queries = 1000, repeat = 5;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw std::runtime_error(a + " needs a value");
      return argv[++i];
    };
    if (a == "--data")
      data = next();
    else if (a == "--kernel")
      kernel = next();
    else if (a == "--neighbors")
      m = std::stoi(next());
    else if (a == "--queries")
      queries = std::stoi(next());
    else if (a == "--repeat")
      repeat = std::stoi(next());
    else if (a == "--target")
      target = next();
    else if (a == "--features")
      features = next();
    else if (a == "--out")
      out = next();
    else if (a == "--compare")
      compare = next();
    else {
      std::cerr
          << "usage: gp_latency --data FILE [--kernel nn|se] [--neighbors M] [--queries N]"
             " [--repeat R] [--target none|log] [--features auto|endpoints|chord] [--out FILE]"
             " [--compare FILE]\n";
      return 2;
    }
  }
  try {
    const dataset::DataSet d = dataset::DataSet::read(data);
    // Fixed hyperparameters (lengths 0.3 of the feature spread, beta 1, sigma_f and sigma_n
    // from the costs), so that builds compare exactly.
    CostModelOptions o;
    o.kernel = kernel;
    o.neighbors = m;
    o.target = target;
    o.features = features;
    o.presetKernel = makeKernel(kernel, d.info.dim);
    Eigen::VectorXd lp = Eigen::VectorXd::Constant(o.presetKernel->numParams(), std::log(0.3));
    const double sy = std::sqrt((d.costs.array() - d.costs.mean()).square().mean());
    lp[lp.size() - 1] = std::log(sy);
    o.presetKernel->setLogParams(lp);
    o.presetLogNoise = std::log(0.01 * sy);
    const auto model = CostModel::fit(d, o);
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> pick(0, d.size() - 1);
    std::normal_distribution<double> jitter(0.0, 0.02);
    Eigen::MatrixXd q(queries, d.inputDim());
    for (int i = 0; i < queries; ++i) {
      q.row(i) = d.inputs.row(pick(rng));
      for (int j = 0; j < q.cols(); ++j) q(i, j) += jitter(rng);
    }
    std::vector<double> us, cpuUs;
    Eigen::VectorXd mean(queries), var(queries);
    for (int r = 0; r < repeat; ++r) {
      const double c0 = threadCpuSeconds();
      for (int i = 0; i < queries; ++i) {
        const Eigen::VectorXd x = q.row(i).transpose();
        const auto t = Clock::now();
        const Prediction p = model->predict(x.data());
        us.push_back(1e6 * std::chrono::duration<double>(Clock::now() - t).count());
        mean[i] = p.mean;
        var[i] = p.variance;
      }
      cpuUs.push_back(1e6 * (threadCpuSeconds() - c0) / queries);
    }
    std::nth_element(us.begin(), us.begin() + us.size() / 2, us.end());
    std::cout << "GPD-" << kernel << " M = " << m << ", target " << target << ", features "
              << TrajectoryFeatures::toString(model->features()) << ", " << model->size()
              << " training rows: median " << std::fixed << std::setprecision(2)
              << us[us.size() / 2] << " us per prediction (" << queries << " queries x " << repeat
              << "), thread CPU time " << *std::min_element(cpuUs.begin(), cpuUs.end())
              << " us per prediction (best of " << repeat << " passes)\n";
    if (!out.empty()) {
      std::ofstream f(out);
      f.precision(17);
      for (int i = 0; i < queries; ++i) f << mean[i] << " " << var[i] << "\n";
    }
    if (!compare.empty()) {
      std::ifstream f(compare);
      // Relative to max(|value|, 1e-6 of the largest value): means that cancel to ~0 only
      // agree to the rounding of the terms they cancel from.
      std::vector<double> a(queries), b(queries);
      for (int i = 0; i < queries; ++i) f >> a[i] >> b[i];
      const double ma = 1e-6 * std::max(mean.cwiseAbs().maxCoeff(), 1e-300),
                   mb = 1e-6 * std::max(var.cwiseAbs().maxCoeff(), 1e-300);
      double worst = 0;
      for (int i = 0; i < queries; ++i) {
        worst = std::max(worst, std::abs(a[i] - mean[i]) / std::max(ma, std::abs(a[i])));
        worst = std::max(worst, std::abs(b[i] - var[i]) / std::max(mb, std::abs(b[i])));
      }
      std::cout << "largest relative difference to " << compare << ": " << std::scientific << worst
                << " (relative to max(|value|, 1e-6 max |value|))\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "gp_latency: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
