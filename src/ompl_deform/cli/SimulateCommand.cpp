// `ompl-deform simulate`: static or dynamic FEM of one object described by a YAML scene.
#include <unistd.h>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "ompl_deform/cli/Commands.h"
#include "ompl_deform/cost/CostError.h"
#include "ompl_deform/cost/ObjectLibrary.h"
#include "ompl_deform/fem/BoxMesher.h"
#include "ompl_deform/fem/DynamicSimulator.h"
#include "ompl_deform/fem/FemError.h"
#include "ompl_deform/fem/GmshReader.h"
#include "ompl_deform/fem/StaticSolver.h"
#include "ompl_deform/fem/TetGenReader.h"
#include "ompl_deform/fem/VtkWriter.h"
#include "ompl_deform/util/InputFile.h"
#include "ompl_deform/util/OutputFile.h"
#include "ompl_deform/util/YamlReader.h"

namespace ompl_deform::cli {
namespace {

using fem::TetMesh;
using Yaml = util::YamlReader;

/** A 3-vector given as a list [x, y, z] of finite numbers. */
Eigen::Vector3d vector3(const std::string& file, const YAML::Node& node, const std::string& key) {
  const std::vector<double> v = Yaml(file).numbers(node, key, {3});
  return {v[0], v[1], v[2]};
}

constexpr double kMaxSteps = 1e9;  // dynamic steps per run (64-bit counter)
constexpr double kMaxCells = 1e7;  // box mesh cells (5 to 6 tets each)

struct Scene {
  std::shared_ptr<TetMesh> mesh;
  std::string meshFile;  // mesh.file resolved, empty for box and object meshes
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
  bool toleranceGiven = false;  // solve.solver_tolerance also sets the static tolerance
  std::string solveWhere;       // "file:line: " of the solve section (else of fixed, else line 1)
};

/** An integer in [lo, hi] read from a number (2.5 is an error, not 2). */
int getCount(const std::string& file, const YAML::Node& node, const std::string& key, int lo,
             int hi = 1000000000) {
  const double v = Yaml(file).number(node, key);
  if (v != std::floor(v) || v < lo || v > hi)
    throw std::runtime_error(Yaml(file).where(node) + "'" + key + "' must be an integer in [" +
                             std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<int>(v);
}

std::shared_ptr<TetMesh> readMesh(const std::string& file, const YAML::Node& m, Scene& scene) {
  Yaml(file).checkKeys(m, "mesh", {"box", "file", "object", "voxel_cells", "anchor"});
  if ((m["box"] ? 1 : 0) + (m["file"] ? 1 : 0) + (m["object"] ? 1 : 0) > 1)
    throw std::runtime_error(Yaml(file).where(m) +
                             "mesh takes only one of 'box', 'file' or 'object'");
  const auto dir = std::filesystem::path(file).parent_path();
  if (m["box"]) {
    const YAML::Node b = m["box"];
    Yaml(file).checkKeys(b, "mesh.box", {"size", "cells", "center"});
    if (!b["size"] || !b["cells"])
      throw std::runtime_error(Yaml(file).where(b) + "mesh.box needs 'size' and 'cells'");
    const YAML::Node c = b["cells"];
    if (!c.IsSequence() || c.size() != 3)
      throw std::runtime_error(Yaml(file).where(c) +
                               "'mesh.box.cells' must be a list of 3 integers");
    Eigen::Vector3i cells;
    for (int k = 0; k < 3; ++k) cells[k] = getCount(file, c[k], "mesh.box.cells", 1, 10000);
    if (cells.cast<double>().prod() > kMaxCells)
      throw std::runtime_error(Yaml(file).where(c) + "'mesh.box.cells' gives more than 1e7 cells");
    const Eigen::Vector3d center =
        b["center"] ? vector3(file, b["center"], "mesh.box.center") : Eigen::Vector3d::Zero();
    return std::make_shared<TetMesh>(
        fem::BoxMesher::mesh(vector3(file, b["size"], "mesh.box.size"), cells, center));
  }
  if (m["object"]) {
    const auto obj = cost::ObjectLibrary::make(Yaml(file).string(m["object"], "mesh.object"));
    scene.material = obj.material;
    scene.fixed = obj.fixedNodes;
    std::cout << "object " << obj.name << ": " << obj.description
              << "\n  anchoring: " << obj.anchoring << "\n";
    return std::make_shared<TetMesh>(obj.mesh);
  }
  if (m["file"]) {
    std::string path = Yaml(file).string(m["file"], "mesh.file");
    if (std::filesystem::path(path).is_relative()) path = (dir / path).string();
    scene.meshFile = path;
    const std::string ext = std::filesystem::path(path).extension().string();
    if (ext == ".msh") return std::make_shared<TetMesh>(fem::GmshReader::read(path));
    if (ext == ".node" || ext == ".ele")
      return std::make_shared<TetMesh>(fem::TetGenReader::read(path));
    const std::string anchor = m["anchor"] ? Yaml(file).string(m["anchor"], "mesh.anchor") : "none";
    if (anchor != "none" && anchor != "bottom" && anchor != "top")
      throw std::runtime_error(Yaml(file).where(m["anchor"]) +
                               "mesh.anchor must be 'none', 'bottom' or 'top'");
    const auto rule = anchor == "bottom" ? cost::AnchorRule::Bottom
                      : anchor == "top"  ? cost::AnchorRule::Top
                                         : cost::AnchorRule::None;
    const int cells =
        m["voxel_cells"] ? getCount(file, m["voxel_cells"], "mesh.voxel_cells", 1, 1000) : 16;
    auto obj = cost::ObjectLibrary::fromFile(path, scene.material, rule, 0.02, cells);
    scene.fixed = obj.fixedNodes;
    return std::make_shared<TetMesh>(obj.mesh);
  }
  throw std::runtime_error(Yaml(file).where(m) + "mesh needs one of 'box', 'file' or 'object'");
}

fem::Material readMaterial(const std::string& file, const YAML::Node& m, fem::Material mat) {
  Yaml(file).checkKeys(
      m, "material",
      {"youngs_modulus", "poisson_ratio", "density", "mass_damping", "stiffness_damping"});
  if (m["youngs_modulus"]) {
    const YAML::Node e = m["youngs_modulus"];
    if (e.IsMap()) {
      Yaml(file).checkKeys(e, "material.youngs_modulus", {"value", "unit"});
      mat.youngsModulus =
          fem::modulusToPascal(Yaml(file).number(e["value"], "material.youngs_modulus.value"),
                               Yaml(file).string(e["unit"], "material.youngs_modulus.unit"),
                               Yaml(file).where(e) + "material.youngs_modulus");
    } else {
      mat.youngsModulus = Yaml(file).number(e, "material.youngs_modulus");
    }
  }
  if (m["poisson_ratio"])
    mat.poissonRatio = Yaml(file).number(m["poisson_ratio"], "material.poisson_ratio");
  if (m["density"]) mat.density = Yaml(file).number(m["density"], "material.density");
  if (m["mass_damping"])
    mat.massDamping = Yaml(file).number(m["mass_damping"], "material.mass_damping");
  if (m["stiffness_damping"])
    mat.stiffnessDamping = Yaml(file).number(m["stiffness_damping"], "material.stiffness_damping");
  mat.validate(Yaml(file).where(m) + "material");
  return mat;
}

/** Nodes chosen by one of: plane {axis, value, tolerance}, box {min, max}, nodes [..]. */
std::vector<int> select(const std::string& file, const YAML::Node& s, const TetMesh& mesh,
                        const std::string& ctx) {
  if (s["nodes"]) {
    std::vector<int> out;
    for (const auto& n : s["nodes"]) {
      const int i = getCount(file, n, ctx + ".nodes", 0);
      if (i < 0 || i >= mesh.numNodes())
        throw std::runtime_error(Yaml(file).where(n) + ctx + ".nodes: node " + std::to_string(i) +
                                 " outside [0, " + std::to_string(mesh.numNodes()) + ")");
      out.push_back(i);
    }
    return out;
  }
  if (s["plane"]) {
    const YAML::Node p = s["plane"];
    Yaml(file).checkKeys(p, ctx + ".plane", {"axis", "value", "tolerance"});
    const std::string axis = Yaml(file).string(p["axis"], ctx + ".plane.axis");
    if (axis != "x" && axis != "y" && axis != "z")
      throw std::runtime_error(Yaml(file).where(p["axis"]) + ctx + ".plane.axis must be x, y or z");
    const int a = axis[0] - 'x';
    const double v = Yaml(file).number(p["value"], ctx + ".plane.value");
    const double tol =
        p["tolerance"] ? Yaml(file).number(p["tolerance"], ctx + ".plane.tolerance") : 1e-6;
    return mesh.nodesWhere([&](const Eigen::Vector3d& x) { return std::abs(x[a] - v) <= tol; });
  }
  if (s["box"]) {
    const YAML::Node b = s["box"];
    Yaml(file).checkKeys(b, ctx + ".box", {"min", "max"});
    const Eigen::Vector3d lo = vector3(file, b["min"], ctx + ".box.min");
    const Eigen::Vector3d hi = vector3(file, b["max"], ctx + ".box.max");
    return mesh.nodesWhere([&](const Eigen::Vector3d& x) {
      return (x.array() >= lo.array()).all() && (x.array() <= hi.array()).all();
    });
  }
  throw std::runtime_error(Yaml(file).where(s) + ctx + " needs one of 'plane', 'box' or 'nodes'");
}

Scene readScene(const std::string& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw std::runtime_error(
        file + ": cannot open scene file (" +
        (std::filesystem::exists(file, ec) ? "not a regular file" : "no such file") + ")");
  const YAML::Node root = Yaml(file).load(
      util::InputFile::readAll(file, util::InputFile::kMaxConfigBytes, "scene file"));
  Yaml(file).checkKeys(root, "scene",
                       {"mesh", "material", "formulation", "fixed", "loads", "gravity", "solve"});
  Scene s;
  if (!root["mesh"]) throw std::runtime_error(Yaml(file).where(root) + "scene needs a 'mesh'");
  if (root["material"]) s.material = readMaterial(file, root["material"], s.material);
  try {
    s.mesh = readMesh(file, root["mesh"], s);
  } catch (const fem::FemError& e) {  // mesh and object errors: name the scene entry too
    throw std::runtime_error(Yaml(file).where(root["mesh"]) + "mesh: " + e.what());
  } catch (const cost::CostError& e) {
    throw std::runtime_error(Yaml(file).where(root["mesh"]) + "mesh: " + e.what());
  }
  if (root["material"]) s.material = readMaterial(file, root["material"], s.material);
  if (root["formulation"]) {
    const auto f = Yaml(file).string(root["formulation"], "formulation");
    if (f == "linear")
      s.formulation = fem::Formulation::Linear;
    else if (f != "corotational")
      throw std::runtime_error(Yaml(file).where(root["formulation"]) +
                               "formulation must be 'linear' or 'corotational'");
  }
  s.loads = Eigen::VectorXd::Zero(3 * s.mesh->numNodes());
  for (const auto& f : root["fixed"]) {
    Yaml(file).checkKeys(f, "fixed[]", {"plane", "box", "nodes"});
    const auto nodes = select(file, f, *s.mesh, "fixed[]");
    if (nodes.empty()) throw std::runtime_error(Yaml(file).where(f) + "fixed[] selects no node");
    for (int i : nodes) s.fixed.push_back(i);
  }
  for (const auto& l : root["loads"]) {
    Yaml(file).checkKeys(l, "loads[]", {"plane", "box", "nodes", "force"});
    const auto nodes = select(file, l, *s.mesh, "loads[]");
    if (nodes.empty()) throw std::runtime_error(Yaml(file).where(l) + "loads[] selects no node");
    if (!l["force"])
      throw std::runtime_error(Yaml(file).where(l) + "loads[] needs 'force' (total, N)");
    const Eigen::Vector3d total = vector3(file, l["force"], "loads[].force");
    for (int i : nodes) s.loads.segment<3>(3 * i) += total / nodes.size();
  }
  if (root["gravity"]) s.gravity = vector3(file, root["gravity"], "gravity");
  s.solveWhere = Yaml(file).where(root["solve"]   ? root["solve"]
                                  : root["fixed"] ? root["fixed"]
                                                  : root);
  if (const YAML::Node sv = root["solve"]) {
    Yaml(file).checkKeys(
        sv, "solve", {"mode", "integrator", "time_step", "duration", "frames", "solver_tolerance"});
    const std::string mode = sv["mode"] ? Yaml(file).string(sv["mode"], "solve.mode") : "static";
    if (mode != "static" && mode != "dynamic")
      throw std::runtime_error(Yaml(file).where(sv["mode"]) +
                               "solve.mode must be 'static' or 'dynamic'");
    s.dynamic = mode == "dynamic";
    if (sv["integrator"]) {
      const auto in = Yaml(file).string(sv["integrator"], "solve.integrator");
      if (in == "verlet")
        s.dyn.integrator = fem::Integrator::Verlet;
      else if (in != "backward_euler")
        throw std::runtime_error(Yaml(file).where(sv["integrator"]) +
                                 "solve.integrator must be 'backward_euler' or 'verlet'");
    }
    if (sv["time_step"]) s.dyn.timeStep = Yaml(file).number(sv["time_step"], "solve.time_step");
    if (sv["duration"]) s.duration = Yaml(file).number(sv["duration"], "solve.duration");
    if (sv["frames"]) s.frames = getCount(file, sv["frames"], "solve.frames", 0);
    if (sv["solver_tolerance"]) {
      s.dyn.solverTolerance = Yaml(file).number(sv["solver_tolerance"], "solve.solver_tolerance");
      s.toleranceGiven = true;
      if (!(s.dyn.solverTolerance > 0) || s.dyn.solverTolerance >= 1)
        throw std::runtime_error(Yaml(file).where(sv["solver_tolerance"]) +
                                 "solve.solver_tolerance must be in (0, 1)");
    }
    if (!(s.duration > 0))
      throw std::runtime_error(Yaml(file).where(sv["duration"] ? sv["duration"] : sv) +
                               "solve.duration must be > 0");
    if (sv["time_step"] && !(s.dyn.timeStep > 0))
      throw std::runtime_error(Yaml(file).where(sv["time_step"]) + "solve.time_step must be > 0");
    if (s.dynamic && s.duration / s.dyn.timeStep > kMaxSteps) {
      std::ostringstream m;
      m << Yaml(file).where(sv["duration"] ? sv["duration"] : sv)
        << "solve.duration / solve.time_step = " << s.duration / s.dyn.timeStep
        << " steps is more than the limit of " << kMaxSteps;
      throw std::runtime_error(m.str());
    }
  }
  s.dyn.gravity = s.gravity;
  return s;
}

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
  const Scene s = readScene(sceneFile);
  if (!s.meshFile.empty()) {
    std::vector<util::OutputFile::Named> meshes{{"mesh.file", s.meshFile}};
    std::filesystem::path other(s.meshFile);  // the other file of a TetGen pair
    if (other.extension() == ".node" || other.extension() == ".ele")
      meshes.emplace_back(
          "mesh.file",
          other.replace_extension(other.extension() == ".node" ? ".ele" : ".node").string());
    util::OutputFile::checkAll({{"--out", out}}, meshes);
  }
  auto model = std::make_shared<fem::FemModel>(s.mesh, s.material, s.formulation);
  std::cout << "mesh: " << s.mesh->numNodes() << " nodes, " << s.mesh->numTets() << " tets, "
            << s.fixed.size() << " fixed nodes; E = " << s.material.youngsModulus
            << " Pa, nu = " << s.material.poissonRatio << "\n";
  const auto t0 = std::chrono::steady_clock::now();
  Eigen::VectorXd u;
  std::vector<double> energy;
  double total = 0;
  try {
    if (!s.dynamic) {
      fem::StaticSolver solver(model);
      solver.fixNodes(s.fixed);
      solver.setGravity(s.gravity);
      for (int i = 0; i < s.mesh->numNodes(); ++i)
        if (s.loads.segment<3>(3 * i).squaredNorm() > 0)
          solver.addLoad(i, s.loads.segment<3>(3 * i));
      const double tolerance = s.toleranceGiven ? s.dyn.solverTolerance : 1e-9;
      const auto r = solver.solve(200, tolerance);
      u = r.displacement;
      std::cout << "static solve: " << r.iterations << " iteration(s), relative residual "
                << r.relativeResidual << " (tolerance " << tolerance << ")";
      if (r.loadSteps > 1) std::cout << " in " << r.loadSteps << " load steps";
      std::cout << "\n";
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
      const std::int64_t steps = static_cast<std::int64_t>(std::ceil(s.duration / s.dyn.timeStep));
      const std::int64_t every = s.frames > 0 ? std::max<std::int64_t>(1, steps / s.frames) : 0;
      const bool tty = isatty(STDOUT_FILENO) != 0;  // rewrite one line only on a terminal
      for (std::int64_t k = 1; k <= steps; ++k) {
        sim.step();
        if (every && k % every == 0) {
          std::vector<double> e;
          sim.elasticEnergy(&e);
          writeVtk(framePath(out, k / every), *s.mesh, sim.displacement(), e, format);
        }
        if (k % std::max<std::int64_t>(1, steps / 10) == 0 || k == steps)
          std::cout << (tty ? "\r" : "") << "  step " << k << "/" << steps << "  t = " << sim.time()
                    << " s  elastic " << sim.elasticEnergy() << " J  kinetic "
                    << sim.kineticEnergy() << " J" << (tty ? "" : "\n") << std::flush;
      }
      if (tty) std::cout << "\n";
      u = sim.displacement();
      total = sim.elasticEnergy(&energy);
    }
  } catch (const fem::FemError& e) {
    throw std::runtime_error(s.solveWhere + e.what());  // name the scene that failed
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  writeVtk(out, *s.mesh, u, energy, format);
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
