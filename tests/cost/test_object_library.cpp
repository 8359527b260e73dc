// Tests of the built-in deformable-object library and loading objects from mesh files.
// Truths: thesis numbers (Table 4.1 moduli, Table 5.1 / 4.3 tet counts, object sizes), box
// volumes and node counts of regular grids.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include "ompl_deform/cost/CostError.h"
#include "ompl_deform/cost/ObjectLibrary.h"
#include "ompl_deform/fem/FemError.h"
#include "ompl_deform/fem/SurfaceMesh.h"
#include "ompl_deform/fem/TetGenReader.h"

using namespace ompl_deform;
using cost::AnchorRule;
using cost::DeformableObject;
using cost::ObjectLibrary;

namespace {

/** This process's scratch folder, removed with its files when the test program exits. */
struct ScratchDir {
  std::filesystem::path path = std::filesystem::temp_directory_path() /
                               ("ompl_deform_objects_test_" + std::to_string(::getpid()));
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

std::string tempPath(const std::string& name) {
  static ScratchDir dir;
  std::filesystem::create_directories(dir.path);
  return (dir.path / name).string();
}

/** True if the points do not all lie on one line (so fixing them removes rigid motions). */
bool spansPlane(const fem::TetMesh& m, const std::vector<int>& ids) {
  if (ids.size() < 3) return false;
  const auto& p = m.nodes();
  const auto [lo, hi] = m.bounds();
  const double scale = (hi - lo).norm();
  for (size_t i = 1; i < ids.size(); ++i)
    for (size_t j = i + 1; j < ids.size(); ++j)
      if ((p[ids[i]] - p[ids[0]]).cross(p[ids[j]] - p[ids[0]]).norm() > 1e-6 * scale * scale)
        return true;
  return false;
}

}  // namespace

TEST(ObjectLibrary, NamesAreTheThesisObjects) {
  const std::vector<std::string> expected = {"ball",     "curtain",     "foam_cube",
                                             "foam_mat", "rubber_duck", "teddy"};
  EXPECT_EQ(ObjectLibrary::names(), expected);
  for (const auto& n : expected) EXPECT_TRUE(ObjectLibrary::has(n));
  EXPECT_FALSE(ObjectLibrary::has("plant"));
}

TEST(ObjectLibrary, UnknownNameListsKnownNames) {
  try {
    ObjectLibrary::make("rubber_ducky");
    FAIL() << "no exception";
  } catch (const cost::CostError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("rubber_ducky"), std::string::npos);
    for (const auto& n : ObjectLibrary::names()) EXPECT_NE(msg.find(n), std::string::npos) << msg;
  }
}

TEST(ObjectLibrary, EveryObjectIsValidCentredAndAnchored) {
  // Thesis tet counts: Table 5.1 (duck 530, curtain 500, foam 385, teddy 940), 4.3 (cube 625).
  for (const auto& name : ObjectLibrary::names()) {
    SCOPED_TRACE(name);
    const DeformableObject o = ObjectLibrary::make(name);
    EXPECT_EQ(o.name, name);
    const fem::TetMesh& m = o.mesh;
    EXPECT_EQ(m.flippedTets(), 0);
    double minVol = 1e300;
    for (int t = 0; t < m.numTets(); ++t) minVol = std::min(minVol, m.tetVolume(t));
    EXPECT_GT(minVol, 0.02 * m.volume() / m.numTets());  // no sliver left by smoothing
    if (o.thesisTets > 0)
      EXPECT_NEAR(m.numTets(), o.thesisTets, 0.1 * o.thesisTets);
    else
      EXPECT_TRUE(m.numTets() >= 1000 && m.numTets() <= 2000);  // ball: thesis 4.4.2 range
    // Centred: bounding-box centre at the origin; radii consistent with the nodes.
    const auto [lo, hi] = m.bounds();
    EXPECT_LT((lo + hi).norm(), 1e-9);
    double r = 0, rc = 0;
    for (const auto& p : m.nodes()) {
      r = std::max(r, p.norm());
      rc = std::max(rc, std::hypot(p.x(), p.y()));
    }
    EXPECT_DOUBLE_EQ(o.boundingRadius(), r);
    EXPECT_DOUBLE_EQ(o.boundingCircleRadius(), rc);
    EXPECT_LE(o.boundingRadius(), 0.5 * (hi - lo).norm() + 1e-12);
    // Anchoring: non-empty, sorted, unique, in range, on its side, not all on a line.
    ASSERT_FALSE(o.fixedNodes.empty());
    EXPECT_TRUE(std::is_sorted(o.fixedNodes.begin(), o.fixedNodes.end()));
    EXPECT_EQ(std::adjacent_find(o.fixedNodes.begin(), o.fixedNodes.end()), o.fixedNodes.end());
    EXPECT_GE(o.fixedNodes.front(), 0);
    EXPECT_LT(o.fixedNodes.back(), m.numNodes());
    EXPECT_TRUE(spansPlane(m, o.fixedNodes));
    EXPECT_LT(o.fixedNodes.size(), m.surfaceNodes().size() / 2);
    const double height = hi.z() - lo.z();
    for (int i : o.fixedNodes) {
      const double z = m.nodes()[i].z();
      if (name == "curtain")
        EXPECT_NEAR(z, hi.z(), 1e-9);  // the rod
      else
        EXPECT_LT(z, lo.z() + 0.06 * height);  // table, mount, floor
    }
    EXPECT_FALSE(o.anchoring.empty());
    EXPECT_FALSE(o.description.empty());
    EXPECT_NO_THROW(o.material.validate());
    std::printf(
        "%-12s %4d tets (thesis %3d) %4d nodes %3zu fixed  volume %.4f m^3  "
        "extent %.3f x %.3f x %.3f m  R %.3f  E %.0f Pa nu %.2f\n",
        name.c_str(), m.numTets(), o.thesisTets, m.numNodes(), o.fixedNodes.size(), m.volume(),
        hi.x() - lo.x(), hi.y() - lo.y(), hi.z() - lo.z(), o.boundingRadius(),
        o.material.youngsModulus, o.material.poissonRatio);
  }
}

TEST(ObjectLibrary, MaterialsFollowThesisTable41) {
  // Table 4.1 in N/dm^2 (x 100 Pa): foam 340.2, cube 148.9, ball 65.5 (nu 0.27), teddy 29.5.
  const std::map<std::string, double> e = {{"foam_mat", 340.2e2}, {"foam_cube", 148.9e2},
                                           {"ball", 65.5e2},      {"teddy", 29.5e2},
                                           {"curtain", 20.0e2},   {"rubber_duck", 100.0e2}};
  for (const auto& [name, pa] : e) {
    const auto o = ObjectLibrary::make(name);
    EXPECT_NEAR(o.material.youngsModulus, pa, 1e-9) << name;
    EXPECT_NEAR(o.material.poissonRatio, name == "ball" ? 0.27 : 0.3, 1e-12) << name;
    EXPECT_GT(o.material.density, 0) << name;
  }
  // The curtain is the softest object (hand-set, thesis 6.3), softer than the teddy.
  EXPECT_LT(ObjectLibrary::make("curtain").material.youngsModulus,
            ObjectLibrary::make("teddy").material.youngsModulus);
}

TEST(ObjectLibrary, BoxObjectsHaveTheThesisShapes) {
  struct Box {
    std::string name;
    Eigen::Vector3d size;
    int fixed;
  };
  // Curtain 1.0 x 0.02 x 1.2 m, 11 x 2 rod nodes; foam mat 80 x 5 x 50 cm (thesis 50 x 80 x 5),
  // 12 x 2 mount nodes; cube 20 cm (thesis 4.3), 6 x 6 bottom nodes.
  const Box boxes[] = {{"curtain", {1.0, 0.02, 1.2}, 22},
                       {"foam_mat", {0.8, 0.05, 0.5}, 24},
                       {"foam_cube", {0.2, 0.2, 0.2}, 36}};
  for (const auto& b : boxes) {
    const auto o = ObjectLibrary::make(b.name);
    const auto [lo, hi] = o.mesh.bounds();
    EXPECT_LT((hi - lo - b.size).norm(), 1e-12) << b.name;
    EXPECT_NEAR(o.mesh.volume(), b.size.prod(), 1e-12) << b.name;
    EXPECT_EQ(static_cast<int>(o.fixedNodes.size()), b.fixed) << b.name;
    EXPECT_EQ(o.mesh.numTets(), o.thesisTets) << b.name;
  }
}

TEST(ObjectLibrary, RoundObjectsHavePlausibleVolumes) {
  // Ball: radius 0.2 m sphere.
  const double ball = 4.0 / 3.0 * M_PI * 0.008;
  EXPECT_NEAR(ObjectLibrary::make("ball").mesh.volume(), ball, 0.05 * ball);
  // Teddy about 50 cm high, duck about 0.4 m long.
  const auto t = ObjectLibrary::make("teddy").mesh.bounds();
  EXPECT_NEAR(t.second.z() - t.first.z(), 0.5, 0.05);
  const auto d = ObjectLibrary::make("rubber_duck").mesh.bounds();
  EXPECT_NEAR(d.second.x() - d.first.x(), 0.4, 0.04);
}

TEST(ObjectLibrary, Deterministic) {
  for (const auto& name : {"teddy", "ball"}) {
    const auto a = ObjectLibrary::make(name), b = ObjectLibrary::make(name);
    EXPECT_EQ(a.mesh.tets(), b.mesh.tets());
    ASSERT_EQ(a.mesh.numNodes(), b.mesh.numNodes());
    for (int i = 0; i < a.mesh.numNodes(); ++i) EXPECT_EQ(a.mesh.nodes()[i], b.mesh.nodes()[i]);
    EXPECT_EQ(a.fixedNodes, b.fixedNodes);
  }
}

TEST(ObjectLibrary, FromObjFileVoxelMeshesAndAnchors) {
  const std::string path = tempPath("crate.obj");
  fem::SurfaceMesh::box({0.3, 0.3, 0.3}, {5, 5, 1}).writeObj(path);
  const fem::Material mat = fem::Material::fromThesisUnits(50, 0.3, 40);
  const auto o = ObjectLibrary::fromFile(path, mat, AnchorRule::Bottom, 0.02, 6);
  EXPECT_EQ(o.name, "crate");
  EXPECT_NEAR(o.mesh.volume(), 0.027, 1e-12);  // a box is meshed exactly
  EXPECT_EQ(o.mesh.numTets(), 5 * 216);
  EXPECT_EQ(o.fixedNodes.size(), 49u);  // 7 x 7 bottom grid nodes
  const auto [lo, hi] = o.mesh.bounds();
  EXPECT_LT((lo + hi).norm(), 1e-12);
  for (int i : o.fixedNodes) EXPECT_NEAR(o.mesh.nodes()[i].z(), -0.15, 1e-12);
  EXPECT_EQ(o.material.youngsModulus, 5000);

  const auto top = ObjectLibrary::fromFile(path, mat, AnchorRule::Top, 0.02, 6);
  for (int i : top.fixedNodes) EXPECT_NEAR(top.mesh.nodes()[i].z(), 0.15, 1e-12);
  EXPECT_TRUE(ObjectLibrary::fromFile(path, mat, AnchorRule::None, 0.02, 6).fixedNodes.empty());
}

TEST(ObjectLibrary, FromStlAndTetGenFiles) {
  const fem::Material mat;
  const std::string stl = tempPath("egg.stl");
  fem::SurfaceMesh::ellipsoid({0.1, 0.1, 0.15}, 3).writeStlBinary(stl);
  const auto egg = ObjectLibrary::fromFile(stl, mat, AnchorRule::Bottom, 0.05, 12);
  const double v = 4.0 / 3.0 * M_PI * 0.1 * 0.1 * 0.15;
  EXPECT_NEAR(egg.mesh.volume(), v, 0.05 * v);
  EXPECT_FALSE(egg.fixedNodes.empty());

  const auto cube = ObjectLibrary::make("foam_cube");
  const std::string base = tempPath("cube_tg");
  fem::TetGenReader::write(base, cube.mesh);
  const auto back = ObjectLibrary::fromFile(base + ".node", cube.material);
  EXPECT_EQ(back.mesh.numTets(), 625);
  EXPECT_EQ(back.fixedNodes, cube.fixedNodes);
}

TEST(ObjectLibrary, FromFileErrorsNameTheFile) {
  const fem::Material mat;
  try {
    ObjectLibrary::fromFile("/tmp/thing.ply", mat);
    FAIL();
  } catch (const fem::FemError& e) {
    EXPECT_NE(std::string(e.what()).find("/tmp/thing.ply"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find(".obj"), std::string::npos);
  }
  const std::string bad = tempPath("bad.obj");
  { std::ofstream(bad) << "v 0 0 0\nv 1 1\n"; }
  try {
    ObjectLibrary::fromFile(bad, mat);
    FAIL();
  } catch (const fem::FemError& e) {
    EXPECT_NE(std::string(e.what()).find(bad + ":2:"), std::string::npos) << e.what();
  }
  fem::Material wrong;
  wrong.poissonRatio = 0.5;
  EXPECT_THROW(ObjectLibrary::fromFile(bad, wrong), fem::FemError);
}
