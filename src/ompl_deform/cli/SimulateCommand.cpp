// `ompl-deform simulate`: static or dynamic FEM of one object described by a YAML scene.
#include <unistd.h>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "ompl_deform/cli/Commands.h"
#include "ompl_deform/cost/ObjectSceneSource.h"
#include "ompl_deform/fem/SimulationScene.h"
#include "ompl_deform/fem/VtkWriter.h"
#include "ompl_deform/util/OutputFile.h"

namespace ompl_deform::cli {
namespace {

using fem::SimulationScene;
using fem::TetMesh;

void writeVtk(const std::string& path, const TetMesh& mesh, const Eigen::VectorXd& u,
              const std::vector<double>& energy, fem::VtkWriter::Encoding format) {
  std::vector<Eigen::Vector3d> disp(mesh.numNodes());
  for (int i = 0; i < mesh.numNodes(); ++i) disp[i] = u.segment<3>(3 * i);
  fem::VtkWriter::write(path, mesh, &disp, &energy, format);
}

std::string framePath(const std::string& out, std::int64_t k) {
  std::filesystem::path p(out);
  std::ostringstream name;
  name << p.stem().string() << "_" << std::setw(4) << std::setfill('0') << k
       << p.extension().string();
  return (p.parent_path() / name.str()).string();
}

void runSimulate(const std::string& sceneFile, const std::string& out,
                 fem::VtkWriter::Encoding format) {
  util::OutputFile::checkAll({{"--out", out}}, {{"scene", sceneFile}});
  const cost::ObjectSceneSource objects;
  const SimulationScene s = SimulationScene::read(sceneFile, &objects);
  std::cout << s.objectSummary;
  if (!s.meshFile.empty()) {
    std::vector<util::OutputFile::Named> meshes{{"mesh.file", s.meshFile}};
    std::filesystem::path other(s.meshFile);  // the other file of a TetGen pair
    if (other.extension() == ".node" || other.extension() == ".ele")
      meshes.emplace_back(
          "mesh.file",
          other.replace_extension(other.extension() == ".node" ? ".ele" : ".node").string());
    util::OutputFile::checkAll({{"--out", out}}, meshes);
  }
  std::cout << "mesh: " << s.mesh->numNodes() << " nodes, " << s.mesh->numTets() << " tets, "
            << s.fixed.size() << " fixed nodes; E = " << s.material.youngsModulus
            << " Pa, nu = " << s.material.poissonRatio << "\n";
  const auto t0 = std::chrono::steady_clock::now();
  SimulationScene::Result r;
  if (!s.dynamic) {
    r = s.solveStatic();
    std::cout << "static solve: " << r.iterations << " iteration(s), relative residual "
              << r.relativeResidual << " (tolerance " << r.tolerance << ")";
    if (r.loadSteps > 1) std::cout << " in " << r.loadSteps << " load steps";
    std::cout << "\n";
  } else {
    const std::int64_t every = s.frameEvery();
    const bool tty = isatty(STDOUT_FILENO) != 0;  // rewrite one line only on a terminal
    r = s.simulateDynamic([&](std::int64_t k, std::int64_t steps,
                              const fem::DynamicSimulator& sim) {
      if (every && k % every == 0) {
        std::vector<double> e;
        sim.elasticEnergy(&e);
        writeVtk(framePath(out, k / every), *s.mesh, sim.displacement(), e, format);
      }
      if (k % std::max<std::int64_t>(1, steps / 10) == 0 || k == steps)
        std::cout << (tty ? "\r" : "") << "  step " << k << "/" << steps << "  t = " << sim.time()
                  << " s  elastic " << sim.elasticEnergy() << " J  kinetic " << sim.kineticEnergy()
                  << " J" << (tty ? "" : "\n") << std::flush;
    });
    if (tty) std::cout << "\n";
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  writeVtk(out, *s.mesh, r.displacement, r.energy, format);
  std::cout << "max displacement: " << r.maxDisplacement() << " m\n"
            << "total elastic energy: " << r.totalEnergy << " J\n"
            << "wrote " << out << " (" << secs << " s)\n";
}

}  // namespace

void addSimulateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "simulate",
      "FEM simulation of one object from a YAML scene: static solve or dynamic steps; writes VTK "
      "(.vtu/.vtk) whose points are the deformed positions, with the point array "
      "'displacement' and the per-tet 'energy'");
  auto scene = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("simulate.vtu");
  auto format = std::make_shared<std::string>("ascii");
  cmd->add_option("scene", *scene, "scene file (see demos/fem/*.yaml)")->required();
  cmd->add_option("-o,--out", *out, "output VTK file (.vtu or .vtk)")->capture_default_str();
  cmd->add_option("--vtk-format", *format,
                  "ascii, or binary (raw appended data in .vtu, BINARY in legacy .vtk) for "
                  "large meshes")
      ->check(CLI::IsMember({"ascii", "binary"}))
      ->capture_default_str();
  cmd->callback([scene, out, format] {
    runSimulate(
        *scene, *out,
        *format == "binary" ? fem::VtkWriter::Encoding::Binary : fem::VtkWriter::Encoding::Ascii);
  });
}

}  // namespace ompl_deform::cli
