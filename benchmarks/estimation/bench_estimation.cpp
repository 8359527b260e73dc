// The synthetic experiment of thesis 4.4.1: a 20 cm cube (E = 100 N/dm^2, nu = 0.3, 625 tets)
// standing on a table is pushed down at the top centre with 10 forces from 3 to 30 N; runs
// 1-3 add one noise source each (depth 2.5 mm, force 0.05 |f| + 1 N, contact point 20 mm),
// run 4 all of them, run 0 none. Each run estimates (E, nu) back with Rprop per sample
// (Algorithm 1) and jointly over the 10 samples (Levenberg-Marquardt with exact
// sensitivities; also with the contact points kept fixed), and prints mean relative errors,
// residual MSE (Eq. 4.5) and times (CPU seconds of this single-threaded process, and wall),
// averaged over seeds. ci E / ci nu: mean 95 % half widths relative to the truth.
//
// Usage: bench_estimation [--seeds N] [--cells C] [--lattice L] [--rprop-samples K]
#include <CLI/CLI.hpp>

#include "../common/Timing.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "ompl_deform/estimation/JointEstimator.h"
#include "ompl_deform/estimation/ProbingSimulator.h"
#include "ompl_deform/estimation/RpropEstimator.h"
#include "ompl_deform/fem/BoxMesher.h"

using namespace ompl_deform;
using namespace ompl_deform::estimation;
using ompl_deform::bench::Clock;

using bench::cpuSeconds;
using bench::seconds;

int main(int argc, char** argv) {
  int seeds = 3, cells = 5, lattice = 6, rpropSamples = 10;
  CLI::App app{"Elasticity estimation on the synthetic cube of thesis 4.4.1"};
  app.add_option("--seeds", seeds, "noise seeds per run (results are averaged)")
      ->check(CLI::Range(1, 1000));
  app.add_option("--cells", cells, "cubes per edge (5 tets each; 5 gives 625 tets)")
      ->check(CLI::Range(1, 20));
  app.add_option("--lattice", lattice, "surface lattice divisions per triangle edge")
      ->check(CLI::Range(1, 20));
  app.add_option("--rprop-samples", rpropSamples,
                 "samples estimated by Rprop per run, strongest forces first (default all 10)")
      ->check(CLI::Range(0, 10));
  CLI11_PARSE(app, argc, argv);

  const double E = 1.0e4, nu = 0.3;  // 100 N/dm^2
  auto mesh = std::make_shared<fem::TetMesh>(fem::BoxMesher::mesh(Eigen::Vector3d::Constant(0.2),
                                                                  Eigen::Vector3i::Constant(cells),
                                                                  Eigen::Vector3d(0, 0, 0.1)));
  ProbeModel::Options po;
  po.latticeDivisions = lattice;
  const auto model = std::make_shared<const ProbeModel>(mesh, po);
  std::printf(
      "cube 0.2 m, %d tets, %zu surface points, 10 samples 3..30 N at the top centre, "
      "truth E = 100 N/dm^2, nu = 0.3, start E = 50 N/dm^2, nu = 0.2, %d seed(s)\n",
      mesh->numTets(), model->surfacePoints().size(), seeds);
  std::printf("%-10s | %-36s | %-64s | %-17s\n", "", "Rprop per sample (mean over samples)",
              "joint Levenberg-Marquardt over 10 samples, contacts refined",
              "joint, fixed contacts");
  std::printf("%-10s | %6s %6s %8s %8s | %6s %6s %8s %7s %7s %6s %6s | %6s %6s\n", "run", "dE/E",
              "dnu/nu", "MSE mm2", "cpu s", "dE/E", "dnu/nu", "MSE mm2", "ci E", "ci nu", "cpu s",
              "wall s", "dE/E", "dnu/nu");
  const char* names[] = {"0 none", "1 depth", "2 force", "3 contact", "4 all"};
  for (int run = 0; run < 5; ++run) {
    double rE = 0, rNu = 0, rMse = 0, rTime = 0, jE = 0, jNu = 0, jMse = 0, jTime = 0, jCiE = 0,
           jCiNu = 0, jCpu = 0, fE = 0, fNu = 0;
    int rCount = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
      NoiseModel noise;
      noise.depth = run == 1 || run == 4;
      noise.force = run == 2 || run == 4;
      noise.contact = run == 3 || run == 4;
      noise.seed = static_cast<std::uint64_t>(seed);
      ProbingSimulator sim(model, E, nu, noise);
      std::vector<Sample> samples;
      for (int k = 1; k <= 10; ++k)
        samples.push_back(
            sim.sampleAtForce(Eigen::Vector3d(0, 0, 0.2), Eigen::Vector3d(0, 0, -3.0 * k)));
      RpropEstimator::Options ro;
      ro.initialE = 0.5 * E;
      ro.initialNu = 0.2;
      const RpropEstimator rprop(ro);
      for (int k = 10 - rpropSamples; k < 10; ++k) {
        const double c0 = cpuSeconds();
        const Estimate est = rprop.estimate(*model, samples[k]);
        rTime += cpuSeconds() - c0;
        rE += std::abs(est.youngsModulus - E) / E;
        rNu += std::abs(est.poissonRatio - nu) / nu;
        rMse += est.mse;
        ++rCount;
      }
      JointEstimator::Options jo;
      jo.initialE = 0.5 * E;
      jo.initialNu = 0.2;
      const auto t0 = Clock::now();
      const double c0 = cpuSeconds();
      const Estimate est = JointEstimator(jo).estimate(*model, samples);
      jCpu += (cpuSeconds() - c0) / seeds;
      jTime += seconds(t0, Clock::now()) / seeds;
      jo.refineContacts = false;
      const Estimate fixed = JointEstimator(jo).estimate(*model, samples);
      fE += std::abs(fixed.youngsModulus - E) / E / seeds;
      fNu += std::abs(fixed.poissonRatio - nu) / nu / seeds;
      jE += std::abs(est.youngsModulus - E) / E / seeds;
      jNu += std::abs(est.poissonRatio - nu) / nu / seeds;
      jMse += est.mse / seeds;
      jCiE += est.youngsModulusHalfWidth / E / seeds;
      jCiNu += est.poissonRatioHalfWidth / nu / seeds;
    }
    const double n = std::max(1, rCount);
    std::printf(
        "%-10s | %5.2f%% %5.2f%% %8.4f %8.3f | %5.2f%% %5.2f%% %8.4f %6.2f%% %6.2f%% %6.3f %6.3f | "
        "%5.2f%% %5.2f%%\n",
        names[run], 100 * rE / n, 100 * rNu / n, 1e6 * rMse / n, rTime / n, 100 * jE, 100 * jNu,
        1e6 * jMse, 100 * jCiE, 100 * jCiNu, jCpu, jTime, 100 * fE, 100 * fNu);
    std::fflush(stdout);
  }
  return 0;
}
