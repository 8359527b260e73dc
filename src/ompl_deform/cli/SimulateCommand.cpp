// `ompl-deform simulate`: static or dynamic FEM of one object described by a YAML scene.
#include <unistd.h>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "ompl_deform/cli/Commands.h"
#include "ompl_deform/cli/YamlUtil.h"
#include "ompl_deform/cost/ObjectLibrary.h"
#include "ompl_deform/fem/BoxMesher.h"
#include "ompl_deform/fem/DynamicSimulator.h"
#include "ompl_deform/fem/GmshReader.h"
#include "ompl_deform/fem/StaticSolver.h"
#include "ompl_deform/fem/TetGenReader.h"
#include "ompl_deform/fem/VtkWriter.h"

namespace ompl_deform::cli {
namespace {

using fem::TetMesh;

struct Scene {
  std::shared_ptr<TetMesh> mesh;
  fem::Material material;
  bool materialGiven = false;
  std::vector<int> fixed;
  Eigen::VectorXd loads;
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
  fem::Formulation formulation = fem::Formulation::Corotational;
  bool dynamic = false;
  fem::DynamicSettings dyn;
  double duration = 1.0;
  int frames = 0;
};

std::shared_ptr<TetMesh> readMesh(const std::string& file, const YAML::Node& m, Scene& scene) {
  checkKeys(file, m, "mesh", {"box", "file", "object", "voxel_cells", "anchor"});
  const auto dir = std::filesystem::path(file).parent_path();
  if (m["box"]) {
    const YAML::Node b = m["box"];
    checkKeys(file, b, "mesh.box", {"size", "cells", "center"});
    if (!b["size"] || !b["cells"])
      throw std::runtime_error(where(file, b) + "mesh.box needs 'size' and 'cells'");
    const Eigen::Vector3d cells = getVector3(file, b["cells"], "mesh.box.cells");
    if ((cells.array() < 1).any() || (cells.array() > fem::BoxMesher::kMaxCells).any())
      throw std::runtime_error(where(file, b["cells"]) + "mesh.box.cells must be between 1 and " +
                               std::to_string(fem::BoxMesher::kMaxCells));
    const Eigen::Vector3d center =
        b["center"] ? getVector3(file, b["center"], "mesh.box.center") : Eigen::Vector3d::Zero();
    return std::make_shared<TetMesh>(fem::BoxMesher::mesh(
        getVector3(file, b["size"], "mesh.box.size"), cells.cast<int>(), center));
  }
  if (m["object"]) {
    const auto obj = cost::ObjectLibrary::make(get<std::string>(file, m["object"], "mesh.object"));
    scene.material = obj.material;
    scene.fixed = obj.fixedNodes;
    std::cout << "object " << obj.name << ": " << obj.description
              << "\n  anchoring: " << obj.anchoring << "\n";
    return std::make_shared<TetMesh>(obj.mesh);
  }
  if (m["file"]) {
    std::string path = get<std::string>(file, m["file"], "mesh.file");
    if (std::filesystem::path(path).is_relative()) path = (dir / path).string();
    const std::string ext = std::filesystem::path(path).extension().string();
    if (ext == ".msh") return std::make_shared<TetMesh>(fem::GmshReader::read(path));
    if (ext == ".node" || ext == ".ele")
      return std::make_shared<TetMesh>(fem::TetGenReader::read(path));
    const std::string anchor =
        m["anchor"] ? get<std::string>(file, m["anchor"], "mesh.anchor") : "none";
    const auto rule = anchor == "bottom" ? cost::AnchorRule::Bottom
                      : anchor == "top"  ? cost::AnchorRule::Top
                                         : cost::AnchorRule::None;
    const int cells = m["voxel_cells"] ? get<int>(file, m["voxel_cells"], "mesh.voxel_cells") : 16;
    auto obj = cost::ObjectLibrary::fromFile(path, scene.material, rule, 0.02, cells);
    scene.fixed = obj.fixedNodes;
    return std::make_shared<TetMesh>(obj.mesh);
  }
  throw std::runtime_error(where(file, m) + "mesh needs one of 'box', 'file' or 'object'");
}

fem::Material readMaterial(const std::string& file, const YAML::Node& m, fem::Material mat) {
  checkKeys(file, m, "material",
            {"youngs_modulus", "poisson_ratio", "density", "mass_damping", "stiffness_damping"});
  if (m["youngs_modulus"]) {
    const YAML::Node e = m["youngs_modulus"];
    if (e.IsMap()) {
      checkKeys(file, e, "material.youngs_modulus", {"value", "unit"});
      mat.youngsModulus =
          fem::modulusToPascal(getNumber(file, e["value"], "material.youngs_modulus.value"),
                               get<std::string>(file, e["unit"], "material.youngs_modulus.unit"),
                               where(file, e) + "material.youngs_modulus");
    } else {
      mat.youngsModulus = getNumber(file, e, "material.youngs_modulus");
    }
  }
  if (m["poisson_ratio"])
    mat.poissonRatio = getNumber(file, m["poisson_ratio"], "material.poisson_ratio");
  if (m["density"]) mat.density = getNumber(file, m["density"], "material.density");
  if (m["mass_damping"])
    mat.massDamping = getNumber(file, m["mass_damping"], "material.mass_damping");
  if (m["stiffness_damping"])
    mat.stiffnessDamping = getNumber(file, m["stiffness_damping"], "material.stiffness_damping");
  mat.validate(where(file, m) + "material");
  return mat;
}

/** Nodes chosen by one of: plane {axis, value, tolerance}, box {min, max}, nodes [..]. */
std::vector<int> select(const std::string& file, const YAML::Node& s, const TetMesh& mesh,
                        const std::string& ctx) {
  if (s["nodes"]) {
    std::vector<int> out;
    for (const auto& n : s["nodes"]) {
      const int i = get<int>(file, n, ctx + ".nodes");
      if (i < 0 || i >= mesh.numNodes())
        throw std::runtime_error(where(file, n) + ctx + ".nodes: node " + std::to_string(i) +
                                 " outside [0, " + std::to_string(mesh.numNodes()) + ")");
      out.push_back(i);
    }
    return out;
  }
  if (s["plane"]) {
    const YAML::Node p = s["plane"];
    checkKeys(file, p, ctx + ".plane", {"axis", "value", "tolerance"});
    const std::string axis = get<std::string>(file, p["axis"], ctx + ".plane.axis");
    if (axis != "x" && axis != "y" && axis != "z")
      throw std::runtime_error(where(file, p["axis"]) + ctx + ".plane.axis must be x, y or z");
    const int a = axis[0] - 'x';
    const double v = getNumber(file, p["value"], ctx + ".plane.value");
    const double tol =
        p["tolerance"] ? getNumber(file, p["tolerance"], ctx + ".plane.tolerance") : 1e-6;
    return mesh.nodesWhere([&](const Eigen::Vector3d& x) { return std::abs(x[a] - v) <= tol; });
  }
  if (s["box"]) {
    const YAML::Node b = s["box"];
    checkKeys(file, b, ctx + ".box", {"min", "max"});
    const Eigen::Vector3d lo = getVector3(file, b["min"], ctx + ".box.min");
    const Eigen::Vector3d hi = getVector3(file, b["max"], ctx + ".box.max");
    return mesh.nodesWhere([&](const Eigen::Vector3d& x) {
      return (x.array() >= lo.array()).all() && (x.array() <= hi.array()).all();
    });
  }
  throw std::runtime_error(where(file, s) + ctx + " needs one of 'plane', 'box' or 'nodes'");
}

Scene readScene(const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(file + ": cannot open scene file");
  } catch (const YAML::ParserException& e) {
    throw std::runtime_error(file + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  checkKeys(file, root, "scene",
            {"mesh", "material", "formulation", "fixed", "loads", "gravity", "solve"});
  Scene s;
  if (!root["mesh"]) throw std::runtime_error(file + ": scene needs a 'mesh'");
  if (root["material"]) s.material = readMaterial(file, root["material"], s.material);
  s.mesh = readMesh(file, root["mesh"], s);
  if (root["material"]) s.material = readMaterial(file, root["material"], s.material);
  if (root["formulation"]) {
    const auto f = get<std::string>(file, root["formulation"], "formulation");
    if (f == "linear")
      s.formulation = fem::Formulation::Linear;
    else if (f != "corotational")
      throw std::runtime_error(where(file, root["formulation"]) +
                               "formulation must be 'linear' or 'corotational'");
  }
  s.loads = Eigen::VectorXd::Zero(3 * s.mesh->numNodes());
  for (const auto& f : root["fixed"]) {
    checkKeys(file, f, "fixed[]", {"plane", "box", "nodes"});
    for (int i : select(file, f, *s.mesh, "fixed[]")) s.fixed.push_back(i);
  }
  for (const auto& l : root["loads"]) {
    checkKeys(file, l, "loads[]", {"plane", "box", "nodes", "force"});
    const auto nodes = select(file, l, *s.mesh, "loads[]");
    if (nodes.empty()) throw std::runtime_error(where(file, l) + "loads[] selects no node");
    if (!l["force"]) throw std::runtime_error(where(file, l) + "loads[] needs 'force' (total, N)");
    const Eigen::Vector3d total = getVector3(file, l["force"], "loads[].force");
    for (int i : nodes) s.loads.segment<3>(3 * i) += total / nodes.size();
  }
  if (root["gravity"]) s.gravity = getVector3(file, root["gravity"], "gravity");
  if (const YAML::Node sv = root["solve"]) {
    checkKeys(file, sv, "solve",
              {"mode", "integrator", "time_step", "duration", "frames", "solver_tolerance"});
    const std::string mode =
        sv["mode"] ? get<std::string>(file, sv["mode"], "solve.mode") : "static";
    if (mode != "static" && mode != "dynamic")
      throw std::runtime_error(where(file, sv["mode"]) +
                               "solve.mode must be 'static' or 'dynamic'");
    s.dynamic = mode == "dynamic";
    if (sv["integrator"]) {
      const auto in = get<std::string>(file, sv["integrator"], "solve.integrator");
      if (in == "verlet")
        s.dyn.integrator = fem::Integrator::Verlet;
      else if (in != "backward_euler")
        throw std::runtime_error(where(file, sv["integrator"]) +
                                 "solve.integrator must be 'backward_euler' or 'verlet'");
    }
    if (sv["time_step"]) s.dyn.timeStep = getNumber(file, sv["time_step"], "solve.time_step");
    if (sv["duration"]) s.duration = getNumber(file, sv["duration"], "solve.duration");
    if (sv["frames"]) s.frames = get<int>(file, sv["frames"], "solve.frames");
    if (sv["solver_tolerance"])
      s.dyn.solverTolerance = getNumber(file, sv["solver_tolerance"], "solve.solver_tolerance");
    if (!(s.duration > 0)) throw std::runtime_error(where(file, sv) + "solve.duration must be > 0");
  }
  s.dyn.gravity = s.gravity;
  return s;
}

void writeVtk(const std::string& path, const TetMesh& mesh, const Eigen::VectorXd& u,
              const std::vector<double>& energy) {
  std::vector<Eigen::Vector3d> disp(mesh.numNodes());
  for (int i = 0; i < mesh.numNodes(); ++i) disp[i] = u.segment<3>(3 * i);
  fem::VtkWriter::write(path, mesh, &disp, &energy);
}

std::string framePath(const std::string& out, int k) {
  std::filesystem::path p(out);
  std::ostringstream name;
  name << p.stem().string() << "_" << std::setw(4) << std::setfill('0') << k
       << p.extension().string();
  return (p.parent_path() / name.str()).string();
}

void runSimulate(const std::string& sceneFile, const std::string& out) {
  const Scene s = readScene(sceneFile);
  auto model = std::make_shared<fem::FemModel>(s.mesh, s.material, s.formulation);
  std::cout << "mesh: " << s.mesh->numNodes() << " nodes, " << s.mesh->numTets() << " tets, "
            << s.fixed.size() << " fixed nodes; E = " << s.material.youngsModulus
            << " Pa, nu = " << s.material.poissonRatio << "\n";
  const auto t0 = std::chrono::steady_clock::now();
  Eigen::VectorXd u;
  std::vector<double> energy;
  double total = 0;
  if (!s.dynamic) {
    fem::StaticSolver solver(model);
    solver.fixNodes(s.fixed);
    solver.setGravity(s.gravity);
    for (int i = 0; i < s.mesh->numNodes(); ++i)
      if (s.loads.segment<3>(3 * i).squaredNorm() > 0) solver.addLoad(i, s.loads.segment<3>(3 * i));
    const auto r = solver.solve();
    u = r.displacement;
    std::cout << "static solve: " << r.iterations << " iteration(s), relative residual "
              << r.relativeResidual << "\n";
    fem::RotationState rot = model->identityRotations();
    const Eigen::VectorXd x = model->restPositions() + u;
    model->updateRotations(x, rot, 50);
    total = model->energy(x, rot, &energy);
  } else {
    fem::DynamicSimulator sim(model, s.dyn);
    sim.fixNodes(s.fixed);
    for (int i = 0; i < s.mesh->numNodes(); ++i)
      if (s.loads.segment<3>(3 * i).squaredNorm() > 0)
        sim.setExternalForce(i, s.loads.segment<3>(3 * i));
    const int steps = static_cast<int>(std::ceil(s.duration / s.dyn.timeStep));
    const int every = s.frames > 0 ? std::max(1, steps / s.frames) : 0;
    const bool tty = isatty(STDOUT_FILENO) != 0;  // rewrite one line only on a terminal
    for (int k = 1; k <= steps; ++k) {
      sim.step();
      if (every && k % every == 0) {
        std::vector<double> e;
        sim.elasticEnergy(&e);
        writeVtk(framePath(out, k / every), *s.mesh, sim.displacement(), e);
      }
      if (k % std::max(1, steps / 10) == 0 || k == steps)
        std::cout << (tty ? "\r" : "") << "  step " << k << "/" << steps << "  t = " << sim.time()
                  << " s  elastic " << sim.elasticEnergy() << " J  kinetic " << sim.kineticEnergy()
                  << " J" << (tty ? "" : "\n") << std::flush;
    }
    if (tty) std::cout << "\n";
    u = sim.displacement();
    total = sim.elasticEnergy(&energy);
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  writeVtk(out, *s.mesh, u, energy);
  double maxDisp = 0;
  for (int i = 0; i < s.mesh->numNodes(); ++i)
    maxDisp = std::max(maxDisp, u.segment<3>(3 * i).norm());
  std::cout << "max displacement: " << maxDisp << " m\n"
            << "total elastic energy: " << total << " J\n"
            << "wrote " << out << " (" << secs << " s)\n";
}

}  // namespace

void checkSimulateScene(const std::string& sceneFile) { readScene(sceneFile); }

void addSimulateCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("simulate",
                         "FEM simulation of one object from a YAML scene: static solve or dynamic "
                         "steps; writes VTK (.vtu/.vtk) with displacement and per-tet energy");
  auto scene = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("simulate.vtu");
  cmd->add_option("scene", *scene, "scene file (see demos/fem/*.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", *out, "output VTK file (.vtu or .vtk)")->capture_default_str();
  cmd->callback([scene, out] { runSimulate(*scene, *out); });
}

}  // namespace ompl_deform::cli
