#include "ompl_deform/fem/SimulationScene.h"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "ompl_deform/fem/BoxMesher.h"
#include "ompl_deform/fem/FemError.h"
#include "ompl_deform/fem/GmshReader.h"
#include "ompl_deform/fem/MaterialFile.h"
#include "ompl_deform/fem/StaticSolver.h"
#include "ompl_deform/fem/TetGenReader.h"
#include "ompl_deform/util/InputFile.h"
#include "ompl_deform/util/YamlReader.h"

namespace ompl_deform::fem {
namespace {

// The scene's accessors, each naming the file, line and key (util::YamlReader).
std::string where(const std::string& file, const YAML::Node& node) {
  return util::YamlReader(file).where(node);
}

void checkKeys(const std::string& file, const YAML::Node& node, const std::string& context,
               const std::vector<std::string>& allowed) {
  util::YamlReader(file).checkKeys(node, context, allowed);
}

double getNumber(const std::string& file, const YAML::Node& node, const std::string& key) {
  return util::YamlReader(file).number(node, key);
}

std::string getString(const std::string& file, const YAML::Node& node, const std::string& key) {
  return util::YamlReader(file).string(node, key);
}

Eigen::Vector3d getVector3(const std::string& file, const YAML::Node& node,
                           const std::string& key) {
  const std::vector<double> v = util::YamlReader(file).numbers(node, key, {3});
  return {v[0], v[1], v[2]};
}

/** An integer in [lo, hi] read from a number (2.5 is an error, not 2). */
int getCount(const std::string& file, const YAML::Node& node, const std::string& key, int lo,
             int hi = 1000000000) {
  const double v = getNumber(file, node, key);
  if (v != std::floor(v) || v < lo || v > hi)
    throw std::runtime_error(where(file, node) + "'" + key + "' must be an integer in [" +
                             std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<int>(v);
}

const SceneObjectSource& needSource(const std::string& file, const YAML::Node& node,
                                    const SceneObjectSource* objects, const std::string& key) {
  if (!objects)
    throw std::runtime_error(where(file, node) + key +
                             " needs an object library (SimulationScene::read without a "
                             "SceneObjectSource)");
  return *objects;
}

std::shared_ptr<TetMesh> readMesh(const std::string& file, const YAML::Node& m,
                                  const SceneObjectSource* objects, double maxCells,
                                  SimulationScene& scene) {
  checkKeys(file, m, "mesh", {"box", "file", "object", "voxel_cells", "anchor"});
  if ((m["box"] ? 1 : 0) + (m["file"] ? 1 : 0) + (m["object"] ? 1 : 0) > 1)
    throw std::runtime_error(where(file, m) + "mesh takes only one of 'box', 'file' or 'object'");
  const auto dir = std::filesystem::path(file).parent_path();
  if (m["box"]) {
    const YAML::Node b = m["box"];
    checkKeys(file, b, "mesh.box", {"size", "cells", "center"});
    if (!b["size"] || !b["cells"])
      throw std::runtime_error(where(file, b) + "mesh.box needs 'size' and 'cells'");
    const YAML::Node c = b["cells"];
    if (!c.IsSequence() || c.size() != 3)
      throw std::runtime_error(where(file, c) + "'mesh.box.cells' must be a list of 3 integers");
    Eigen::Vector3i cells;
    for (int k = 0; k < 3; ++k) cells[k] = getCount(file, c[k], "mesh.box.cells", 1, 10000);
    if (cells.cast<double>().prod() > maxCells) {
      std::ostringstream limit;  // 1e7 reads "1e7", 4096 reads "4096"
      const int exponent = static_cast<int>(std::lround(std::log10(maxCells)));
      if (maxCells >= 1e5 && std::pow(10.0, exponent) == maxCells)
        limit << "1e" << exponent;
      else
        limit << maxCells;
      throw std::runtime_error(where(file, c) + "'mesh.box.cells' gives more than " + limit.str() +
                               " cells");
    }
    const Eigen::Vector3d center =
        b["center"] ? getVector3(file, b["center"], "mesh.box.center") : Eigen::Vector3d::Zero();
    return std::make_shared<TetMesh>(
        BoxMesher::mesh(getVector3(file, b["size"], "mesh.box.size"), cells, center));
  }
  if (m["object"]) {
    const std::string name = getString(file, m["object"], "mesh.object");
    auto obj = needSource(file, m["object"], objects, "mesh.object").object(name);
    scene.material = obj.material;
    scene.fixed = obj.fixedNodes;
    scene.objectSummary = obj.summary;
    return std::make_shared<TetMesh>(std::move(obj.mesh));
  }
  if (m["file"]) {
    std::string path = getString(file, m["file"], "mesh.file");
    if (std::filesystem::path(path).is_relative()) path = (dir / path).string();
    scene.meshFile = path;
    const std::string ext = std::filesystem::path(path).extension().string();
    if (ext == ".msh") return std::make_shared<TetMesh>(GmshReader::read(path));
    if (ext == ".node" || ext == ".ele") return std::make_shared<TetMesh>(TetGenReader::read(path));
    const std::string anchor = m["anchor"] ? getString(file, m["anchor"], "mesh.anchor") : "none";
    if (anchor != "none" && anchor != "bottom" && anchor != "top")
      throw std::runtime_error(where(file, m["anchor"]) +
                               "mesh.anchor must be 'none', 'bottom' or 'top'");
    const int cells =
        m["voxel_cells"] ? getCount(file, m["voxel_cells"], "mesh.voxel_cells", 1, 1000) : 16;
    auto obj = needSource(file, m["file"], objects, "mesh.file (.obj, .stl)")
                   .fromFile(path, scene.material, anchor, cells);
    scene.fixed = obj.fixedNodes;
    return std::make_shared<TetMesh>(std::move(obj.mesh));
  }
  throw std::runtime_error(where(file, m) + "mesh needs one of 'box', 'file' or 'object'");
}

Material readMaterial(const std::string& file, const YAML::Node& m, Material mat) {
  checkKeys(
      file, m, "material",
      {"file", "youngs_modulus", "poisson_ratio", "density", "mass_damping", "stiffness_damping"});
  if (m["file"]) {
    // A material file (estimate --material-out) gives E, nu and density; keys beside it
    // override them.
    std::string path = getString(file, m["file"], "material.file");
    if (std::filesystem::path(path).is_relative())
      path = (std::filesystem::path(file).parent_path() / path).string();
    try {
      const Material read = MaterialFile::read(path).material;
      mat.youngsModulus = read.youngsModulus;
      mat.poissonRatio = read.poissonRatio;
      mat.density = read.density;
    } catch (const FemError& e) {
      throw std::runtime_error(where(file, m["file"]) + "material.file: " + e.what());
    }
  }
  if (m["youngs_modulus"]) {
    const YAML::Node e = m["youngs_modulus"];
    if (e.IsMap()) {
      checkKeys(file, e, "material.youngs_modulus", {"value", "unit"});
      mat.youngsModulus =
          modulusToPascal(getNumber(file, e["value"], "material.youngs_modulus.value"),
                          getString(file, e["unit"], "material.youngs_modulus.unit"),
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
      const int i = getCount(file, n, ctx + ".nodes", 0);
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
    const std::string axis = getString(file, p["axis"], ctx + ".plane.axis");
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

void readSolve(const std::string& file, const YAML::Node& sv, SimulationScene& s) {
  checkKeys(file, sv, "solve",
            {"mode", "integrator", "time_step", "duration", "frames", "solver_tolerance"});
  const std::string mode = sv["mode"] ? getString(file, sv["mode"], "solve.mode") : "static";
  if (mode != "static" && mode != "dynamic")
    throw std::runtime_error(where(file, sv["mode"]) + "solve.mode must be 'static' or 'dynamic'");
  s.dynamic = mode == "dynamic";
  if (sv["integrator"]) {
    const auto in = getString(file, sv["integrator"], "solve.integrator");
    if (in == "verlet")
      s.dyn.integrator = Integrator::Verlet;
    else if (in != "backward_euler")
      throw std::runtime_error(where(file, sv["integrator"]) +
                               "solve.integrator must be 'backward_euler' or 'verlet'");
  }
  if (sv["time_step"]) s.dyn.timeStep = getNumber(file, sv["time_step"], "solve.time_step");
  if (sv["duration"]) s.duration = getNumber(file, sv["duration"], "solve.duration");
  if (sv["frames"]) s.frames = getCount(file, sv["frames"], "solve.frames", 0);
  if (sv["solver_tolerance"]) {
    s.dyn.solverTolerance = getNumber(file, sv["solver_tolerance"], "solve.solver_tolerance");
    s.toleranceGiven = true;
    if (!(s.dyn.solverTolerance > 0) || s.dyn.solverTolerance >= 1)
      throw std::runtime_error(where(file, sv["solver_tolerance"]) +
                               "solve.solver_tolerance must be in (0, 1)");
  }
  if (!(s.duration > 0))
    throw std::runtime_error(where(file, sv["duration"] ? sv["duration"] : sv) +
                             "solve.duration must be > 0");
  if (sv["time_step"] && !(s.dyn.timeStep > 0))
    throw std::runtime_error(where(file, sv["time_step"]) + "solve.time_step must be > 0");
  if (s.dynamic && s.duration / s.dyn.timeStep > SimulationScene::kMaxSteps) {
    std::ostringstream m;
    m << where(file, sv["duration"] ? sv["duration"] : sv)
      << "solve.duration / solve.time_step = " << s.duration / s.dyn.timeStep
      << " steps is more than the limit of " << SimulationScene::kMaxSteps;
    throw std::runtime_error(m.str());
  }
}

SimulationScene readScene(const std::string& file, const SceneObjectSource* objects,
                          double maxCells) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw std::runtime_error(
        file + ": cannot open scene file (" +
        (std::filesystem::exists(file, ec) ? "not a regular file" : "no such file") + ")");
  YAML::Node root;
  try {
    root =
        YAML::Load(util::InputFile::readAll(file, util::InputFile::kMaxConfigBytes, "scene file"));
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(file + ": cannot open scene file");
  } catch (const YAML::ParserException& e) {
    throw std::runtime_error(file + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  checkKeys(file, root, "scene",
            {"mesh", "material", "formulation", "fixed", "loads", "gravity", "solve"});
  SimulationScene s;
  if (!root["mesh"]) throw std::runtime_error(where(file, root) + "scene needs a 'mesh'");
  if (root["material"]) s.material = readMaterial(file, root["material"], s.material);
  try {
    s.mesh = readMesh(file, root["mesh"], objects, maxCells, s);
  } catch (const FemError& e) {  // mesh and object errors: name the scene entry too
    throw std::runtime_error(where(file, root["mesh"]) + "mesh: " + e.what());
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(where(file, root["mesh"]) + "mesh: " + e.what());
  }
  if (root["material"]) s.material = readMaterial(file, root["material"], s.material);
  if (root["formulation"]) {
    const auto f = getString(file, root["formulation"], "formulation");
    if (f == "linear")
      s.formulation = Formulation::Linear;
    else if (f != "corotational")
      throw std::runtime_error(where(file, root["formulation"]) +
                               "formulation must be 'linear' or 'corotational'");
  }
  s.loads = Eigen::VectorXd::Zero(3 * s.mesh->numNodes());
  for (const auto& f : root["fixed"]) {
    checkKeys(file, f, "fixed[]", {"plane", "box", "nodes"});
    const auto nodes = select(file, f, *s.mesh, "fixed[]");
    if (nodes.empty()) throw std::runtime_error(where(file, f) + "fixed[] selects no node");
    for (int i : nodes) s.fixed.push_back(i);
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
  s.solveWhere = where(file, root["solve"] ? root["solve"] : root["fixed"] ? root["fixed"] : root);
  if (const YAML::Node sv = root["solve"]) readSolve(file, sv, s);
  s.dyn.gravity = s.gravity;
  return s;
}

}  // namespace

SimulationScene SimulationScene::read(const std::string& path, const SceneObjectSource* objects,
                                      double maxCells) {
  try {
    return readScene(path, objects, maxCells);
  } catch (const FemError&) {
    throw;
  } catch (const std::runtime_error& e) {  // YAML, io and reader errors: fem throws FemError
    throw FemError(e.what());
  }
}

double SimulationScene::Result::maxDisplacement() const {
  double m = 0;
  for (Eigen::Index i = 0; i + 2 < displacement.size(); i += 3)
    m = std::max(m, displacement.segment<3>(i).norm());
  return m;
}

std::int64_t SimulationScene::steps() const {
  return static_cast<std::int64_t>(std::ceil(duration / dyn.timeStep));
}

std::int64_t SimulationScene::frameEvery() const {
  return frames > 0 ? std::max<std::int64_t>(1, steps() / frames) : 0;
}

SimulationScene::Result SimulationScene::solveStatic() const {
  Result r;
  auto model = std::make_shared<FemModel>(mesh, material, formulation);
  try {
    StaticSolver solver(model);
    solver.fixNodes(fixed);
    solver.setGravity(gravity);
    for (int i = 0; i < mesh->numNodes(); ++i)
      if (loads.segment<3>(3 * i).squaredNorm() > 0) solver.addLoad(i, loads.segment<3>(3 * i));
    r.tolerance = toleranceGiven ? dyn.solverTolerance : 1e-9;
    const auto s = solver.solve(200, r.tolerance);
    r.displacement = s.displacement;
    r.iterations = s.iterations;
    r.loadSteps = s.loadSteps;
    r.relativeResidual = s.relativeResidual;
    RotationState rot = model->identityRotations();
    const Eigen::VectorXd x = model->restPositions() + r.displacement;
    model->updateRotations(x, rot, 50);
    r.totalEnergy = model->energy(x, rot, &r.energy);
  } catch (const FemError& e) {
    throw FemError(solveWhere + e.what());  // name the scene that failed
  }
  return r;
}

SimulationScene::Result SimulationScene::simulateDynamic(const StepCallback& onStep) const {
  Result r;
  auto model = std::make_shared<FemModel>(mesh, material, formulation);
  try {
    DynamicSimulator sim(model, dyn);
    sim.fixNodes(fixed);
    for (int i = 0; i < mesh->numNodes(); ++i)
      if (loads.segment<3>(3 * i).squaredNorm() > 0)
        sim.setExternalForce(i, loads.segment<3>(3 * i));
    const std::int64_t n = steps();
    for (std::int64_t k = 1; k <= n; ++k) {
      sim.step();
      if (onStep) onStep(k, n, sim);
    }
    r.displacement = sim.displacement();
    r.totalEnergy = sim.elasticEnergy(&r.energy);
  } catch (const FemError& e) {
    throw FemError(solveWhere + e.what());  // name the scene that failed
  }
  return r;
}

}  // namespace ompl_deform::fem
