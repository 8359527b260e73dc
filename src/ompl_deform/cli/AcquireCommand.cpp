// `ompl-deform acquire`: a tet mesh of an object from depth scans taken from known but noisy
// poses (thesis 4.1.2): triangulation, Trimmed ICP registration, fusion closed by the support
// plane, voxel meshing. Scans are 16-bit PNGs with their camera YAML, or simulated.
#include <CLI/CLI.hpp>

#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "ompl_deform/cli/Commands.h"
#include "ompl_deform/cli/ProgressBar.h"
#include "ompl_deform/estimation/DepthImageFile.h"
#include "ompl_deform/estimation/EstimationError.h"
#include "ompl_deform/estimation/ModelAcquisition.h"
#include "ompl_deform/fem/TetGenReader.h"
#include "ompl_deform/util/OutputFile.h"

namespace ompl_deform::cli {

namespace est = ompl_deform::estimation;

namespace {

struct AcquireArgs {
  std::vector<std::string> scans, simulate;
  std::string out, surfaceOut, writeScans;
  int views = 8, seed = 1, smoothing = 0;
  std::vector<double> poseNoise = {0.005, 0.01};
  double depthNoise = 0.0025, maxEdge = 0.1, trim = 0.5, cell = 0.01, tableZ = 0,
         tableMargin = 0.005, truncation = 0.02;
  bool quiet = false;
};

// The simulated object: "box SX SY SZ" or "cylinder R H", standing on the table.
fem::SurfaceMesh simulatedObject(const AcquireArgs& a) {
  auto number = [&](size_t i) {
    try {
      return std::stod(a.simulate.at(i));
    } catch (const std::exception&) {
      throw est::EstimationError("--simulate: '" + (i < a.simulate.size() ? a.simulate[i] : "") +
                                 "' is not a number");
    }
  };
  if (a.simulate.size() == 4 && a.simulate[0] == "box")
    return fem::SurfaceMesh::box(Eigen::Vector3d(number(1), number(2), number(3)),
                                 Eigen::Vector3d(0, 0, a.tableZ + number(3) / 2));
  if (a.simulate.size() == 3 && a.simulate[0] == "cylinder")
    return fem::SurfaceMesh::cylinder(number(1), number(2), 64,
                                      Eigen::Vector3d(0, 0, a.tableZ + number(2) / 2));
  throw est::EstimationError("--simulate expects 'box SX SY SZ' or 'cylinder R H' (m)");
}

void runAcquire(const AcquireArgs& a) {
  if (a.scans.empty() == a.simulate.empty())
    throw est::EstimationError("give exactly one of --scans and --simulate");
  if (a.poseNoise.size() != 2) throw est::EstimationError("--pose-noise expects T R");
  const std::string base = fem::TetGenReader::basePath(a.out);
  std::vector<util::OutputFile::Named> outputs = {{"--out (.node)", base + ".node"},
                                                  {"--out (.ele)", base + ".ele"},
                                                  {"--surface-out", a.surfaceOut}};
  std::vector<util::OutputFile::Named> inputs;
  for (const auto& s : a.scans) inputs.emplace_back("--scans", s);
  util::OutputFile::checkAll(outputs, inputs);

  std::vector<est::DepthImage> scans;
  double trueVolume = 0;
  if (!a.simulate.empty()) {
    const fem::SurfaceMesh object = simulatedObject(a);
    trueVolume = object.signedVolume();
    est::ModelAcquisition::ScanSetup setup;
    setup.views = a.views;
    setup.tableZ = a.tableZ;
    setup.camera.depthSigma = a.depthNoise;
    setup.camera.seed = static_cast<std::uint64_t>(a.seed);
    setup.seed = static_cast<std::uint64_t>(a.seed);
    setup.poseSigmaTranslation = a.poseNoise[0];
    setup.poseSigmaRotation = a.poseNoise[1];
    scans = est::ModelAcquisition::simulateScans(object, setup);
    if (!a.writeScans.empty())
      for (size_t k = 0; k < scans.size(); ++k)
        est::DepthImageFile::write(a.writeScans + "/scan" + std::to_string(k + 1) + ".png",
                                   scans[k], 1e-4);
  } else {
    for (const auto& s : a.scans) scans.push_back(est::DepthImageFile::read(s));
  }
  std::cout << "scans      " << scans.size() << (a.simulate.empty() ? " read" : " simulated")
            << "\n";

  est::ModelAcquisition::Options o;
  o.maxEdge = a.maxEdge;
  o.trimRatio = a.trim;
  o.cellSize = a.cell;
  o.tableZ = a.tableZ;
  o.tableMargin = a.tableMargin;
  o.truncation = a.truncation;
  o.smoothingIterations = a.smoothing;
  std::unique_ptr<ProgressBar> bar;
  std::string stage;
  const auto result =
      est::ModelAcquisition(o).acquire(scans, [&](const std::string& s, int done, int total) {
        if (a.quiet) return;
        if (s != stage) {
          if (bar) bar->finish();
          stage = s;
          bar = std::make_unique<ProgressBar>(static_cast<size_t>(total), s);
          bar->start();
        }
        bar->update(static_cast<size_t>(done));
      });
  if (bar) bar->finish();
  for (size_t k = 0; k < result.scans.size(); ++k) {
    const auto& r = result.scans[k];
    const Eigen::AngleAxisd rot(r.correction.linear());
    std::cout << "scan " << std::setw(3) << k + 1 << "   " << std::setw(6) << r.points
              << " points, " << std::setw(6) << r.triangles << " triangles, correction "
              << std::fixed << std::setprecision(1) << r.correction.translation().norm() * 1e3
              << " mm " << rot.angle() * 180 / M_PI << " deg, ICP rms " << std::sqrt(r.icpMse) * 1e3
              << " mm (" << r.icpIterations << " iterations)\n"
              << std::defaultfloat;
  }
  const auto [lo, hi] = result.mesh->bounds();
  std::cout << std::setprecision(4) << "mesh       " << result.mesh->numTets() << " tets, "
            << result.mesh->numNodes() << " nodes, volume " << result.mesh->volume() * 1e3
            << " dm^3";
  if (trueVolume > 0)
    std::cout << " (true " << trueVolume * 1e3 << " dm^3, error " << std::setprecision(3)
              << 100 * (result.mesh->volume() / trueVolume - 1) << " %)" << std::defaultfloat;
  std::cout << "\n           bounds " << lo.transpose() << " .. " << hi.transpose() << " m\n";
  if (!a.surfaceOut.empty()) result.scanSurface.writeObj(a.surfaceOut);
  fem::TetGenReader::write(base, *result.mesh);
  std::cout << "written    " << base << ".node, " << base << ".ele\n";
}

}  // namespace

void addAcquireCommand(CLI::App& app) {
  auto a = std::make_shared<AcquireArgs>();
  CLI::App* c = app.add_subcommand(
      "acquire", "Tet mesh of an object from depth scans from noisy poses (thesis 4.1.2)");
  c->add_option("--scans", a->scans,
                "Depth images: 16-bit PNGs, each with its camera YAML (docs/estimation.md)")
      ->check(CLI::ExistingFile);
  c->add_option("--simulate", a->simulate,
                "Instead of --scans: simulate scans of 'box SX SY SZ' or 'cylinder R H' (m) on "
                "the table");
  c->add_option("--views", a->views, "Simulated ring views (plus one from above)")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  c->add_option("--pose-noise", a->poseNoise, "Simulated pose noise: sigma T (m) and R (rad)")
      ->expected(2);
  c->add_option("--depth-noise", a->depthNoise, "Simulated depth noise sigma (m)")
      ->capture_default_str();
  c->add_option("--seed", a->seed, "Seed of the simulated noise")->capture_default_str();
  c->add_option("--write-scans", a->writeScans,
                "Write the simulated scans as scanK.png + scanK.yaml into this folder")
      ->check(CLI::ExistingDirectory);
  c->add_option("--out,-o", a->out, "Tet mesh to write: TetGen BASE.node and BASE.ele")->required();
  c->add_option("--surface-out", a->surfaceOut, "Registered scan triangulations as OBJ");
  c->add_option("--max-edge", a->maxEdge, "Longest triangulation edge (m)")->capture_default_str();
  c->add_option("--trim", a->trim, "Trimmed ICP: fraction of pairs kept")->capture_default_str();
  c->add_option("--cell", a->cell, "Voxel edge (m)")->capture_default_str();
  c->add_option("--table-z", a->tableZ, "Height of the support plane (m)")->capture_default_str();
  c->add_option("--table-margin", a->tableMargin, "Points this close to the table are dropped (m)")
      ->capture_default_str();
  c->add_option("--truncation", a->truncation, "Signed-distance truncation (m)")
      ->capture_default_str();
  c->add_option("--smoothing", a->smoothing, "Boundary smoothing passes of the voxel mesher")
      ->capture_default_str();
  c->add_flag("--quiet", a->quiet, "No progress output");
  c->callback([a] { runAcquire(*a); });
}

}  // namespace ompl_deform::cli
