#include "ompl_deform/cost/ObjectLibrary.h"
#include "ompl_deform/cost/CostError.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

#include "ompl_deform/fem/BoxMesher.h"
#include "ompl_deform/fem/FemError.h"
#include "ompl_deform/fem/GmshReader.h"
#include "ompl_deform/fem/SurfaceMesh.h"
#include "ompl_deform/fem/TetGenReader.h"
#include "ompl_deform/fem/VoxelMesher.h"

namespace ompl_deform::cost {

namespace {

using Eigen::Vector3d;
using fem::SurfaceMesh;

/*
 * Materials (thesis Table 4.1, E in N/dm^2 = 100 Pa).
 *
 * Poisson ratio: the thesis estimates 0.0 (foam mat), 0.002 (cube) and 0.07 (teddy), and
 * explains the near-zero values by the sensor setup: "an extension of the object transverse
 * to the applied force ... cannot be observed" (4.4.2); its own chapter 3 puts foam at 0.25 to
 * 0.35. We therefore use nu = 0.3 for these and keep the ball's estimate 0.27, which the
 * thesis could observe. Densities are not in the thesis; the values below are plausible
 * effective densities (mass / meshed volume) and only matter for dynamics and gravity.
 */
constexpr double kNuDefault = 0.3;

fem::Material thesisMaterial(double eNPerDm2, double nu, double density) {
  fem::Material m = fem::Material::fromThesisUnits(eNPerDm2, nu, density);
  m.validate("object library material");
  return m;
}

/** Union of parts, every vertex below \p floorZ lifted onto it: a closed surface standing on
    a flat base (the thesis completes unobserved parts by planes, e.g. the table, 4.1.2). */
SurfaceMesh flattenBelow(const SurfaceMesh& s, double floorZ, const std::string& name) {
  std::vector<Vector3d> v = s.vertices();
  for (auto& p : v) p.z() = std::max(p.z(), floorZ);
  return SurfaceMesh(std::move(v), s.triangles(), name);
}

fem::TetMesh voxelMesh(const SurfaceMesh& surface, int cells, fem::InsideRule rule) {
  fem::VoxelMesherOptions o;
  o.cellsAlongLongestAxis = cells;
  o.insideRule = rule;
  o.largestComponentOnly = true;
  o.smoothingIterations = 3;
  o.smoothingFraction = 0.5;
  o.minVolumeRatio = 0.2;  // keep tets well shaped for the FEM
  return fem::VoxelMesher(o).mesh(surface);
}

std::vector<int> sortedUnique(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

DeformableObject finish(std::string name, const fem::TetMesh& raw, fem::Material material,
                        AnchorRule rule, double tolerance, std::string anchoring,
                        std::string description, int thesisTets) {
  fem::TetMesh mesh = ObjectLibrary::centred(raw);
  std::vector<int> fixed = ObjectLibrary::anchorNodes(mesh, rule, tolerance);
  return DeformableObject{std::move(name),      std::move(mesh),        material,  std::move(fixed),
                          std::move(anchoring), std::move(description), thesisTets};
}

// ---------------------------------------------------------------- the objects

DeformableObject makeCurtain() {
  // Thesis Table 5.1, D2 Curtain-A: 500 tets; a "very thin" volumetric curtain (6.3). 1.0 m
  // wide (x), 0.02 m thick (y), 1.2 m high (z); 10 x 1 x 10 cells of 0.1 x 0.02 x 0.12 m.
  const fem::TetMesh mesh = fem::BoxMesher::mesh({1.0, 0.02, 1.2}, {10, 1, 10});
  // The thesis set the curtain's parameters by hand (6.3) and does not give them. E = 20
  // N/dm^2 (2 kPa) makes it the softest object of the library, below the teddy (29.5), as
  // cloth gives way more easily than any probed object and curtain deformations are meant to
  // be cheap next to ducks' (thesis 6.1 scene). Density 15 kg/m^3 = 0.3 kg/m^2 of fabric
  // spread over the 2 cm slab. Under its own weight the top strain would be rho g H / E = 9 %.
  return finish("curtain", mesh, thesisMaterial(20.0, kNuDefault, 15.0), AnchorRule::Top, 1e-9,
                "top edge nodes (z = max, 22 nodes): the curtain hangs from its rod",
                "thin slab 1.0 m wide (x) x 0.02 m thick (y) x 1.2 m high (z), 10x1x10 cubes; "
                "E = 20 N/dm^2 hand-set (thesis 6.3 sets it manually, value not given), "
                "nu = 0.3, 15 kg/m^3",
                500);
}

DeformableObject makeFoamMat() {
  // Thesis 4.4.2: foam mat 50 x 80 x 5 cm; Table 5.1 D4 Foam: 385 tets = 77 cubes = 11 x 1 x 7.
  // Standing upright on its mount as the barrier of the arm experiment (thesis 6.5, Fig. 6.6):
  // 0.8 m wide (x), 0.05 m thick (y), 0.5 m high (z).
  const fem::TetMesh mesh = fem::BoxMesher::mesh({0.8, 0.05, 0.5}, {11, 1, 7});
  return finish("foam_mat", mesh, thesisMaterial(340.2, kNuDefault, 30.0), AnchorRule::Bottom, 1e-9,
                "bottom face nodes (z = min, 24 nodes): the mat stands on its mount",
                "foam slab 0.8 m wide (x) x 0.05 m thick (y) x 0.5 m high (z), 11x1x7 cubes; "
                "E = 340.2 N/dm^2 (Table 4.1), nu = 0.3 (thesis estimate 0.0 unobservable), "
                "30 kg/m^3 (polyurethane foam)",
                385);
}

DeformableObject makeFoamCube() {
  // Thesis 4.3: the 20 cm cube of 625 tets (5 x 5 x 5 cubes). The real toy cube of Table 4.1
  // has 15 cm edges; we keep the thesis's 625-tet 20 cm model with the real cube's stiffness.
  const fem::TetMesh mesh = fem::BoxMesher::mesh({0.2, 0.2, 0.2}, {5, 5, 5});
  return finish("foam_cube", mesh, thesisMaterial(148.9, kNuDefault, 25.0), AnchorRule::Bottom,
                1e-9, "bottom face nodes (z = min, 36 nodes): the cube rests on a table",
                "foam cube 0.2 m, 5x5x5 cubes (thesis 4.3 model); E = 148.9 N/dm^2 "
                "(Table 4.1 cube), nu = 0.3 (estimate 0.002 unobservable), 25 kg/m^3",
                625);
}

DeformableObject makeBall() {
  // Thesis 4.4.2: inflatable ball of about 40 cm diameter, meshed with 1,000 to 2,000 tets.
  const double r = 0.2;
  const SurfaceMesh s = SurfaceMesh::icosphere(r, 3);
  const int cells = 8;
  const fem::TetMesh mesh = voxelMesh(s, cells, fem::InsideRule::Parity);
  // Resting on a table: nodes within 0.4 cell (2 cm) of the lowest point, a contact patch.
  const double tol = 0.4 * 2 * r / cells;
  return finish("ball", mesh, thesisMaterial(65.5, 0.27, 10.0), AnchorRule::Bottom, tol,
                "nodes within 2 cm of the lowest point: the ball's contact patch on the table",
                "sphere of radius 0.2 m (icosphere, 1,280 faces) voxel-meshed at 8 cells across, "
                "smoothed; E = 65.5 N/dm^2, nu = 0.27 (Table 4.1), 10 kg/m^3 (air-filled, "
                "about 0.35 kg)",
                0);
}

DeformableObject makeRubberDuck() {
  // Thesis Table 5.1, D1 Duck (2D): 530 tets, an artificial object (no Table 4.1 entry).
  // About 0.42 m long (x, beak towards +x), 0.24 m wide, 0.30 m high; flat bottom.
  SurfaceMesh s = SurfaceMesh::ellipsoid({0.17, 0.12, 0.10}, 3, {-0.02, 0, 0.10});  // body
  s.append(SurfaceMesh::icosphere(0.075, 3, {0.09, 0, 0.22}));                      // head
  s.append(SurfaceMesh::ellipsoid({0.05, 0.035, 0.015}, 2, {0.17, 0, 0.21}));       // beak
  s.append(SurfaceMesh::ellipsoid({0.05, 0.04, 0.03}, 2, {-0.17, 0, 0.15}));        // tail
  const fem::TetMesh mesh =
      voxelMesh(flattenBelow(s, 0.02, "rubber_duck"), 10, fem::InsideRule::Winding);
  // Duck material, our choice: the thesis gives none. E = 100 N/dm^2 is the thesis's own
  // synthetic test value (4.3), between the ball (65.5) and the foam cube (148.9), and 5x
  // the curtain, so deforming a duck costs more than deforming a curtain as in the thesis's
  // navigation scene (6.1). nu = 0.3 rather than rubber's ~0.5, which locks linear tets.
  // 100 kg/m^3: a hollow vinyl toy.
  return finish("rubber_duck", mesh, thesisMaterial(100.0, kNuDefault, 100.0), AnchorRule::Bottom,
                1e-6, "flat bottom nodes (z = min): the duck sits on the floor",
                "union of ellipsoids (body, head, beak, tail), flat base, 0.42 x 0.24 x 0.30 m, "
                "voxel-meshed (winding vote) and smoothed; E = 100 N/dm^2 (our choice: thesis "
                "4.3 synthetic value, stiffer than curtain), nu = 0.3, 100 kg/m^3",
                530);
}

DeformableObject makeTeddy() {
  // Thesis 4.4.2: plush teddy about 50 cm high; Table 5.1 D5 Teddy: 940 tets. Sitting, facing
  // -y, on a flat base.
  SurfaceMesh s = SurfaceMesh::ellipsoid({0.125, 0.105, 0.16}, 3, {0, 0, 0.16});  // body
  s.append(SurfaceMesh::icosphere(0.095, 3, {0, 0, 0.39}));                       // head
  s.append(SurfaceMesh::ellipsoid({0.04, 0.035, 0.03}, 2, {0, -0.085, 0.37}));    // muzzle
  for (double side : {-1.0, 1.0}) {
    s.append(SurfaceMesh::icosphere(0.035, 2, {side * 0.075, 0, 0.47}));                    // ear
    s.append(SurfaceMesh::ellipsoid({0.045, 0.045, 0.10}, 2, {side * 0.14, -0.02, 0.21}));  // arm
    s.append(SurfaceMesh::ellipsoid({0.055, 0.11, 0.05}, 2, {side * 0.08, -0.10, 0.05}));   // leg
  }
  const fem::TetMesh mesh = voxelMesh(flattenBelow(s, 0.03, "teddy"), 11, fem::InsideRule::Winding);
  return finish("teddy", mesh, thesisMaterial(29.5, kNuDefault, 40.0), AnchorRule::Bottom, 1e-6,
                "flat bottom nodes (z = min): the teddy sits on a table",
                "blob of ellipsoids (body, head, muzzle, ears, arms, legs), about 0.5 m high, "
                "flat base, voxel-meshed (winding vote) and smoothed; E = 29.5 N/dm^2 (Table "
                "4.1), nu = 0.3 (estimate 0.07 unobservable), 40 kg/m^3 (plush)",
                940);
}

const std::map<std::string, std::function<DeformableObject()>>& registry() {
  static const std::map<std::string, std::function<DeformableObject()>> r = {
      {"ball", makeBall},        {"curtain", makeCurtain},        {"foam_cube", makeFoamCube},
      {"foam_mat", makeFoamMat}, {"rubber_duck", makeRubberDuck}, {"teddy", makeTeddy}};
  return r;
}

std::string lowerExtension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

double DeformableObject::boundingRadius() const {
  double r = 0;
  for (const auto& p : mesh.nodes()) r = std::max(r, p.norm());
  return r;
}

double DeformableObject::boundingCircleRadius() const {
  double r = 0;
  for (const auto& p : mesh.nodes()) r = std::max(r, p.head<2>().norm());
  return r;
}

std::vector<std::string> ObjectLibrary::names() {
  std::vector<std::string> out;
  for (const auto& e : registry()) out.push_back(e.first);
  return out;
}

bool ObjectLibrary::has(const std::string& name) { return registry().count(name) > 0; }

DeformableObject ObjectLibrary::make(const std::string& name) {
  const auto it = registry().find(name);
  if (it == registry().end()) {
    std::string known;
    for (const auto& n : names()) known += (known.empty() ? "" : ", ") + n;
    throw CostError("unknown object '" + name + "'; known objects: " + known +
                    " (or a mesh file .obj/.stl/.node/.ele/.msh)");
  }
  return it->second();
}

DeformableObject ObjectLibrary::fromFile(const std::string& meshPath, const fem::Material& material,
                                         AnchorRule rule, double anchorTolerance, int voxelCells) {
  material.validate(meshPath + ": material");
  if (!(anchorTolerance >= 0) || !std::isfinite(anchorTolerance))
    throw fem::FemError(meshPath + ": anchor tolerance must be finite and >= 0");
  const std::string ext = lowerExtension(meshPath);
  auto make = [&]() -> fem::TetMesh {
    if (ext == "obj" || ext == "stl") {
      if (voxelCells < 1) throw fem::FemError(meshPath + ": voxelCells must be >= 1");
      return voxelMesh(SurfaceMesh::read(meshPath), voxelCells, fem::InsideRule::Parity);
    }
    if (ext == "node" || ext == "ele") return fem::TetGenReader::read(meshPath);
    if (ext == "msh") return fem::GmshReader::read(meshPath);
    throw fem::FemError(meshPath + ": unknown mesh extension '." + ext +
                        "' (expected .obj, .stl, .node, .ele or .msh)");
  };
  const fem::TetMesh raw = make();
  const auto [lo, hi] = raw.bounds();
  const double height = hi.z() - lo.z();
  std::string stem = meshPath.substr(meshPath.find_last_of('/') + 1);
  stem = stem.substr(0, stem.find_last_of('.'));
  const char* where = rule == AnchorRule::Bottom ? "bottom" : rule == AnchorRule::Top ? "top" : "";
  std::ostringstream anchoring;
  if (rule == AnchorRule::None)
    anchoring << "none";
  else
    anchoring << "nodes within " << anchorTolerance << " x height of the " << where;
  DeformableObject obj = finish(stem, raw, material, rule, anchorTolerance * height,
                                anchoring.str(), "loaded from " + meshPath, 0);
  if (rule != AnchorRule::None && obj.fixedNodes.empty())
    throw fem::FemError(meshPath + ": anchoring selected no node");
  return obj;
}

std::vector<int> ObjectLibrary::anchorNodes(const fem::TetMesh& mesh, AnchorRule rule,
                                            double tolerance) {
  if (rule == AnchorRule::None) return {};
  const auto [lo, hi] = mesh.bounds();
  const double scale = std::max(1.0, (hi - lo).maxCoeff());
  const double tol = tolerance + 1e-12 * scale;
  const double bottom = lo.z(), top = hi.z();  // lambdas cannot capture bindings before C++20
  if (rule == AnchorRule::Bottom)
    return sortedUnique(mesh.nodesWhere([&](const Vector3d& p) { return p.z() <= bottom + tol; }));
  return sortedUnique(mesh.nodesWhere([&](const Vector3d& p) { return p.z() >= top - tol; }));
}

fem::TetMesh ObjectLibrary::centred(const fem::TetMesh& mesh) {
  const auto [lo, hi] = mesh.bounds();
  const Vector3d c = 0.5 * (lo + hi);
  std::vector<Vector3d> nodes = mesh.nodes();
  for (auto& p : nodes) p -= c;
  return fem::TetMesh(std::move(nodes), mesh.tets(), false, "centred mesh");
}

}  // namespace ompl_deform::cost
