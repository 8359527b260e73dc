// The synthetic experiment of thesis 4.4.1: a 20 cm cube (E = 100 N/dm^2, nu = 0.3, 625 tets)
// standing on a table is pushed down at the top centre with 10 forces from 3 to 30 N; runs
// 1-3 add one noise source each (depth 2.5 mm, force 0.05 |f| + 1 N, contact point 20 mm),
// run 4 all of them, run 0 none. Each run estimates (E, nu) back with Rprop per sample
// (Algorithm 1) and jointly over the 10 samples (Levenberg-Marquardt with exact
// sensitivities; also with the contact points kept fixed), and prints mean relative errors,
// residual MSE (Eq. 4.5) and times (CPU seconds of this single-threaded process, and wall),
// averaged over seeds. ci E / ci nu: mean 95 % half widths relative to the truth.
//
// --objects instead runs the same procedure (all noise) on the simulated foam mat, foam cube
// and ball of cost::ObjectLibrary with their thesis parameters and prints the estimates
// beside the thesis's real-object estimates (the upright mat is pushed at the centre of its
// broad face, along y; the others down at the top centre).
//
// Usage: bench_estimation [--seeds N] [--cells C] [--lattice L] [--rprop-samples K] [--objects]
#include <CLI/CLI.hpp>

#include "../common/Timing.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "ompl_deform/cost/ObjectLibrary.h"
#include "ompl_deform/estimation/JointEstimator.h"
#include "ompl_deform/estimation/ProbingSimulator.h"
#include "ompl_deform/estimation/RpropEstimator.h"
#include "ompl_deform/fem/BoxMesher.h"

using namespace ompl_deform;
using namespace ompl_deform::estimation;
using ompl_deform::bench::Clock;

using bench::cpuSeconds;
using bench::seconds;

namespace {

// The library objects estimated back from simulated probing with all noise (thesis 4.4.2).
void runObjects(int seeds, int lattice) {
  struct Row {
    const char* name;
    double thesisE, thesisHalf;  // N/dm^2, the thesis's real-object estimate
  };
  const Row rows[] = {{"foam_mat", 340.2, 88.2}, {"foam_cube", 148.9, 17.2}, {"ball", 65.5, 8.1}};
  std::printf("%-10s | %6s %6s | %-22s %-8s %6s %6s %8s | %-16s\n", "object", "tets", "fixed",
              "joint E (N/dm^2)", "nu", "dE/E", "dnu/nu", "wall s", "thesis (real)");
  for (const Row& r : rows) {
    const cost::DeformableObject obj = cost::ObjectLibrary::make(r.name);
    const double E = obj.material.youngsModulus, nu = obj.material.poissonRatio;
    ProbeModel::Options po;
    po.latticeDivisions = lattice;
    // The library's anchoring: the lowest nodes (the ball: its 2 cm contact patch).
    double lowest = INFINITY;
    for (const auto& x : obj.mesh.nodes()) lowest = std::min(lowest, x.z());
    double anchored = lowest;
    for (int i : obj.fixedNodes) anchored = std::max(anchored, obj.mesh.nodes()[i].z());
    po.tableTolerance = std::max(1e-6, anchored - lowest + 1e-9);
    const auto model =
        std::make_shared<const ProbeModel>(std::make_shared<fem::TetMesh>(obj.mesh), po);
    const auto [lo, hi] = obj.mesh.bounds();
    // Push down at the top centre; the upright mat at the centre of its broad face, along y.
    const bool mat = std::string(r.name) == "foam_mat";
    const Eigen::Vector3d centre = 0.5 * (lo + hi);
    const Eigen::Vector3d aim = mat ? Eigen::Vector3d(centre.x(), lo.y(), centre.z())
                                    : Eigen::Vector3d(centre.x(), centre.y(), hi.z());
    Eigen::Vector3d top = aim;  // the surface node nearest the aim point
    double best = INFINITY;
    for (int i : obj.mesh.surfaceNodes())
      if ((obj.mesh.nodes()[i] - aim).norm() < best) {
        best = (obj.mesh.nodes()[i] - aim).norm();
        top = obj.mesh.nodes()[i];
      }
    const Eigen::Vector3d direction = mat ? Eigen::Vector3d(0, 1, 0) : Eigen::Vector3d(0, 0, -1);
    double mE = 0, mNu = 0, half = 0, dE = 0, dNu = 0, wall = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
      NoiseModel noise;
      noise.depth = noise.force = noise.contact = true;
      noise.seed = static_cast<std::uint64_t>(seed);
      ProbingSimulator sim(model, E, nu, noise);
      std::vector<Sample> samples;
      for (int k = 1; k <= 10; ++k) samples.push_back(sim.sampleAtForce(top, 3.0 * k * direction));
      JointEstimator::Options jo;
      jo.initialE = 0.5 * E;
      jo.initialNu = 0.2;
      const auto t0 = Clock::now();
      const Estimate est = JointEstimator(jo).estimate(*model, samples);
      wall += seconds(t0, Clock::now()) / seeds;
      mE += est.youngsModulus / seeds;
      mNu += est.poissonRatio / seeds;
      half += est.youngsModulusHalfWidth / seeds;
      dE += std::abs(est.youngsModulus - E) / E / seeds;
      dNu += std::abs(est.poissonRatio - nu) / nu / seeds;
    }
    char joint[64], thesis[32];
    std::snprintf(joint, sizeof(joint), "%.1f +- %.1f", mE / 100, half / 100);
    std::snprintf(thesis, sizeof(thesis), "%.1f +- %.1f", r.thesisE, r.thesisHalf);
    std::printf("%-10s | %6d %6zu | %-22s %-8.3f %5.2f%% %5.2f%% %8.3f | %-16s\n", r.name,
                obj.mesh.numTets(), model->fixedNodes().size(), joint, mNu, 100 * dE, 100 * dNu,
                wall, thesis);
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 3, cells = 5, lattice = 6, rpropSamples = 10;
  bool objects = false;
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
  app.add_flag("--objects", objects,
               "the foam mat, foam cube and ball of cost::ObjectLibrary instead of the cube");
  CLI11_PARSE(app, argc, argv);
  if (objects) {
    runObjects(seeds, lattice);
    return 0;
  }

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
