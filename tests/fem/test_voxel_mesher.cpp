// Tests of SurfaceMesh (OBJ/STL readers, generators) and VoxelMesher (thesis 4.1.2).
// Truths used are independent of the code: analytic volumes (box, sphere, union of two
// spheres), counts of a regular grid, and file contents written here by hand.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <unistd.h>
#include <cmath>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>

#include "common/ScratchFolder.h"
#include "ompl_deform/fem/FemError.h"
#include "ompl_deform/fem/SurfaceMesh.h"
#include "ompl_deform/fem/VoxelMesher.h"

using namespace ompl_deform::fem;

namespace {

std::string tempPath(const std::string& name) {
  return ompl_deform::test::processScratch().file(name);
}

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string p = tempPath(name);
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

/** Message of the FemError thrown by f, or "" if none. */
template <class F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const FemError& e) {
    return e.what();
  }
  return "";
}

const char* kCubeObj =
    "# unit cube, quads, mixed index styles\n"
    "o cube\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
    "v 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "vt 0 0\nvn 0 0 1\n"
    "f 1 4 3 2\n"                      // bottom (outward -z)
    "f 5/1 6/1 7/1 8/1\n"              // top
    "f 1//1 2//1 6//1 5//1\n"          // front (-y)
    "f -5/1/1 -1/1/1 -2/1/1 -6/1/1\n"  // back (+y): 4 8 7 3
    "f 1 5 8 4\n"                      // left (-x)
    "f 2 3 7 6\n";                     // right (+x)

double minTetVolume(const TetMesh& m) {
  double v = std::numeric_limits<double>::infinity();
  for (int t = 0; t < m.numTets(); ++t) v = std::min(v, m.tetVolume(t));
  return v;
}

}  // namespace

// ---------------------------------------------------------------- SurfaceMesh readers

TEST(SurfaceMeshObj, CubeWithQuadsAndNegativeIndices) {
  const SurfaceMesh m = SurfaceMesh::readObj(writeFile("cube.obj", kCubeObj));
  EXPECT_EQ(m.numVertices(), 8);
  EXPECT_EQ(m.numTriangles(), 12);  // 6 quads fan-triangulated
  EXPECT_NEAR(m.signedVolume(), 1.0, 1e-12);
  EXPECT_NEAR(m.area(), 6.0, 1e-12);
  EXPECT_EQ(m.boundaryEdges(), 0);
}

TEST(SurfaceMeshObj, PentagonIsFanTriangulated) {
  std::istringstream in("v 0 0 0\nv 1 0 0\nv 1.5 1 0\nv 0.5 2 0\nv -0.5 1 0\nf 1 2 3 4 5\n");
  const SurfaceMesh m = SurfaceMesh::parseObj(in, "pentagon");
  ASSERT_EQ(m.numTriangles(), 3);
  EXPECT_EQ(m.triangles()[2], (Triangle{0, 3, 4}));
}

TEST(SurfaceMeshObj, MalformedFilesNameFileAndLine) {
  struct Case {
    std::string text, expect;
  };
  const Case cases[] = {
      {"v 0 0 0\nv 1 0\n", ":2: vertex needs three coordinates"},
      {"v 0 0 0\n\nv 1 x 0\n", ":3: vertex coordinate 'x' is not a number"},
      {"v 0 0 0\nv nan 0 0\n", ":2: vertex has a non-finite coordinate"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", ":4: face needs at least three vertices"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 q\n", ":4: face index 'q' is not an integer"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", ":4: face index 0 is invalid"},
      {"v 0 0 0\nv 1 0 0\nf -1 -2 -3\nv 0 1 0\n", ":3: relative face index -3"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\n# comment\nf 1 2 9\n", ":5: face index 9 exceeds"},
      {"v 0 0 0\n", "contains no faces"},
  };
  int n = 0;
  for (const auto& c : cases) {
    const std::string path = writeFile("bad" + std::to_string(n++) + ".obj", c.text);
    const std::string msg = errorOf([&] { SurfaceMesh::readObj(path); });
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.expect), std::string::npos) << "got: " << msg << "\nwant: " << c.expect;
  }
  EXPECT_NE(errorOf([] { SurfaceMesh::readObj("/nonexistent/x.obj"); }).find("cannot open"),
            std::string::npos);
  EXPECT_NE(errorOf([] { SurfaceMesh::read("mesh.ply"); }).find("unknown surface mesh extension"),
            std::string::npos);
}

TEST(SurfaceMeshStl, AsciiTetrahedron) {
  // Unit right tetrahedron, outward oriented, written by hand; volume 1/6.
  const std::string text =
      "solid tet\n"
      " facet normal 0 0 -1\n  outer loop\n   vertex 0 0 0\n   vertex 0 1 0\n   vertex 1 0 0\n"
      "  endloop\n endfacet\n"
      " facet normal 0 -1 0\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 0 1\n"
      "  endloop\n endfacet\n"
      " facet normal -1 0 0\n  outer loop\n   vertex 0 0 0\n   vertex 0 0 1\n   vertex 0 1 0\n"
      "  endloop\n endfacet\n"
      " facet normal 1 1 1\n  outer loop\n   vertex 1 0 0\n   vertex 0 1 0\n   vertex 0 0 1\n"
      "  endloop\n endfacet\n"
      "endsolid tet\n";
  const SurfaceMesh m = SurfaceMesh::read(writeFile("tet.STL", text));
  EXPECT_EQ(m.numVertices(), 4);  // corners merged
  EXPECT_EQ(m.numTriangles(), 4);
  EXPECT_NEAR(m.signedVolume(), 1.0 / 6.0, 1e-12);
  EXPECT_EQ(m.boundaryEdges(), 0);
}

TEST(SurfaceMeshStl, AsciiErrorsNameLine) {
  const std::string head = "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n";
  const std::string p1 = writeFile("b1.stl", head + "   vertex 1 0\n");
  EXPECT_NE(errorOf([&] { SurfaceMesh::readStl(p1); }).find(p1 + ":5: malformed 'vertex"),
            std::string::npos);
  const std::string p2 = writeFile("b2.stl", head + "   vertex 1 nan 0\n");
  EXPECT_NE(errorOf([&] { SurfaceMesh::readStl(p2); }).find(":5: vertex has a non-finite"),
            std::string::npos);
  const std::string p3 = writeFile("b3.stl", head + "   vertex 1 0 0\n   vertex 0 1 0\n  endlop\n");
  EXPECT_NE(errorOf([&] { SurfaceMesh::readStl(p3); }).find(":7: expected 'endloop'"),
            std::string::npos);
  const std::string p4 = writeFile("b4.stl", head);
  EXPECT_NE(errorOf([&] { SurfaceMesh::readStl(p4); }).find("unexpected end of file"),
            std::string::npos);
  const std::string p5 = writeFile("b5.stl", "solid empty\nendsolid empty\n");
  EXPECT_NE(errorOf([&] { SurfaceMesh::readStl(p5); }).find("no triangles"), std::string::npos);
}

TEST(SurfaceMeshStl, BinaryRoundTripAndTruncation) {
  const SurfaceMesh sphere = SurfaceMesh::icosphere(0.5, 2);
  const std::string p = tempPath("sphere.stl");
  sphere.writeStlBinary(p);
  EXPECT_EQ(std::filesystem::file_size(p), 84u + 50u * sphere.numTriangles());
  const SurfaceMesh back = SurfaceMesh::readStl(p);
  EXPECT_EQ(back.numTriangles(), sphere.numTriangles());
  EXPECT_EQ(back.numVertices(), sphere.numVertices());  // welded back to shared vertices
  EXPECT_NEAR(back.signedVolume(), sphere.signedVolume(), 1e-6);

  // Truncate by 10 bytes: declared size no longer matches.
  std::string data;
  {
    std::ifstream in(p, std::ios::binary);
    data.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::string cut = writeFile("cut.stl", data.substr(0, data.size() - 10));
  EXPECT_NE(errorOf([&] { SurfaceMesh::readStl(cut); }).find("truncated"), std::string::npos);

  // A NaN in triangle 3 names that triangle.
  std::string bad = data;
  const float nan = std::nanf("");
  std::memcpy(&bad[84 + 50 * 3 + 12 + 4], &nan, 4);
  const std::string pn = writeFile("nan.stl", bad);
  EXPECT_NE(errorOf([&] { SurfaceMesh::readStl(pn); }).find("triangle 3 has a non-finite"),
            std::string::npos);
}

TEST(SurfaceMesh, GeneratorsAreClosedAndOriented) {
  const SurfaceMesh s = SurfaceMesh::icosphere(2.0, 3);
  EXPECT_EQ(s.numTriangles(), 20 * 64);
  EXPECT_EQ(s.boundaryEdges(), 0);
  EXPECT_GT(s.signedVolume(), 0.98 * 4.0 / 3.0 * M_PI * 8.0);
  EXPECT_LT(s.signedVolume(), 4.0 / 3.0 * M_PI * 8.0);
  const SurfaceMesh b = SurfaceMesh::box({1, 2, 3});
  EXPECT_NEAR(b.signedVolume(), 6.0, 1e-12);
  EXPECT_EQ(b.boundaryEdges(), 0);
  const SurfaceMesh e = SurfaceMesh::ellipsoid({1, 2, 0.5}, 3);
  EXPECT_NEAR(e.signedVolume(), s.signedVolume() / 8.0, 1e-9);
}

// ---------------------------------------------------------------- VoxelMesher

TEST(VoxelMesher, CubeObjGivesExactlyTheBoxVolume) {
  const SurfaceMesh cube = SurfaceMesh::readObj(writeFile("cube2.obj", kCubeObj));
  VoxelMesherOptions o;
  o.cellsAlongLongestAxis = 4;
  VoxelMeshReport rep;
  const TetMesh m = VoxelMesher(o).mesh(cube, &rep);
  EXPECT_EQ(rep.keptCubes, 64);
  EXPECT_EQ(m.numTets(), 320);
  EXPECT_EQ(m.numNodes(), 125);
  EXPECT_NEAR(m.volume(), 1.0, 1e-12);
  EXPECT_EQ(static_cast<int>(m.surface().size()), 6 * 16 * 2);  // conforming: 2 per face
  // Smoothing cannot change it: every boundary node already lies on the surface.
  o.smoothingIterations = 3;
  const TetMesh s = VoxelMesher(o).mesh(cube, &rep);
  EXPECT_NEAR(s.volume(), 1.0, 1e-12);
  EXPECT_LE(rep.maxSurfaceDistance, 1e-12);
}

TEST(VoxelMesher, BoxWithCellSizeIsExact) {
  const SurfaceMesh box = SurfaceMesh::box({2.0, 1.0, 0.5}, {3, -1, 7});
  VoxelMesherOptions o;
  o.cellSize = 0.25;
  VoxelMeshReport rep;
  const TetMesh m = VoxelMesher(o).mesh(box, &rep);
  EXPECT_EQ(rep.cells, Eigen::Vector3i(8, 4, 2));
  EXPECT_EQ(m.numTets(), 5 * 64);
  EXPECT_NEAR(m.volume(), 1.0, 1e-12);
  const auto [lo, hi] = m.bounds();
  EXPECT_NEAR((lo - Eigen::Vector3d(2, -1.5, 6.75)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((hi - Eigen::Vector3d(4, -0.5, 7.25)).norm(), 0.0, 1e-12);
}

TEST(VoxelMesher, ClosedSphereVolumeWithinFivePercent) {
  // Stated resolution: 16 cells across the diameter (cell = r / 8), icosphere of 5,120 faces.
  const double r = 0.2;
  const double exact = 4.0 / 3.0 * M_PI * r * r * r;
  const SurfaceMesh sphere = SurfaceMesh::icosphere(r, 4);
  VoxelMesherOptions o;
  o.cellsAlongLongestAxis = 16;
  VoxelMeshReport raw, smooth;
  const TetMesh m = VoxelMesher(o).mesh(sphere, &raw);
  o.smoothingIterations = 4;
  const TetMesh s = VoxelMesher(o).mesh(sphere, &smooth);
  const double errRaw = m.volume() / exact - 1, errSmooth = s.volume() / exact - 1;
  std::printf(
      "sphere r=%.2f, 16 cells/diameter: %d cubes, %d tets, voxel volume error %+.2f %%, "
      "smoothed %+.2f %% (max node-surface distance %.4f, %d moves undone)\n",
      r, raw.keptCubes, m.numTets(), 100 * errRaw, 100 * errSmooth, smooth.maxSurfaceDistance,
      smooth.rejectedMoves);
  RecordProperty("voxel_volume_error_percent", std::to_string(100 * errRaw));
  RecordProperty("smoothed_volume_error_percent", std::to_string(100 * errSmooth));
  EXPECT_LT(std::abs(errRaw), 0.05);
  EXPECT_LT(std::abs(errSmooth), 0.05);
  EXPECT_EQ(raw.components, 1);
  EXPECT_EQ(raw.ambiguousRays, 0);
  // Smoothing brings the boundary onto the surface (within a fraction of a cell).
  EXPECT_LT(smooth.maxSurfaceDistance, 0.25 * smooth.cellSize.maxCoeff());
  // Mirror symmetry of the grid: the mesh's bounding box is centred on the sphere.
  const auto [lo, hi] = m.bounds();
  EXPECT_NEAR((lo + hi).norm(), 0.0, 1e-9);
}

TEST(VoxelMesher, SphereVolumeConvergesWithResolution) {
  const SurfaceMesh sphere = SurfaceMesh::icosphere(1.0, 5);
  const double exact = sphere.signedVolume();  // compare with the polyhedron itself
  double prev = 1.0;
  for (int cells : {8, 16, 32}) {
    VoxelMesherOptions o;
    o.cellsAlongLongestAxis = cells;
    o.smoothingIterations = 4;
    const double err = std::abs(VoxelMesher(o).mesh(sphere).volume() / exact - 1);
    EXPECT_LT(err, prev + 1e-3) << cells;
    prev = err;
  }
  EXPECT_LT(prev, 0.01);
}

TEST(VoxelMesher, SphereWithHoleStillMeshesSensibly) {
  // Remove the polar cap z > 0.8 r: a hole of radius 0.6 r, 10 % of the sphere's area.
  const double r = 1.0;
  const SurfaceMesh sphere = SurfaceMesh::icosphere(r, 4);
  const SurfaceMesh holed = sphere.filtered([&](int t) {
    const auto& tri = sphere.triangles()[t];
    const double z = (sphere.vertices()[tri[0]].z() + sphere.vertices()[tri[1]].z() +
                      sphere.vertices()[tri[2]].z()) /
                     3;
    return z <= 0.8 * r;
  });
  ASSERT_LT(holed.numTriangles(), sphere.numTriangles());
  EXPECT_GT(holed.boundaryEdges(), 0);
  const double exact = 4.0 / 3.0 * M_PI * r * r * r;
  VoxelMesherOptions o;
  o.cellsAlongLongestAxis = 16;
  VoxelMeshReport rep;
  const TetMesh m = VoxelMesher(o).mesh(holed, &rep);
  std::printf(
      "sphere with a hole (cap z > 0.8 r removed), 16 cells: volume error %+.2f %%, "
      "%d component(s)\n",
      100 * (m.volume() / exact - 1), rep.components);
  EXPECT_LT(std::abs(m.volume() / exact - 1), 0.10);
  EXPECT_EQ(rep.components, 1);
  // Points below the hole are still inside; points above the sphere are not.
  const auto in = VoxelMesher(o).classify(holed, {{0, 0, 0.3}, {0, 0, 0}, {0, 0, 1.2}, {2, 0, 0}});
  EXPECT_TRUE(in[0]);
  EXPECT_TRUE(in[1]);
  EXPECT_FALSE(in[2]);
  EXPECT_FALSE(in[3]);
  // A single ray is not robust: it misclassifies some cells the 9-ray vote gets right.
  VoxelMesherOptions one = o;
  one.numRays = 1;
  VoxelMeshReport rep1;
  VoxelMesher(one).mesh(holed, &rep1);
  EXPECT_NE(rep1.insideCells, rep.insideCells);
}

TEST(VoxelMesher, SmoothingNeverInvertsTets) {
  // Aggressive settings on a coarse sphere and on a non-convex union.
  SurfaceMesh shape = SurfaceMesh::icosphere(1.0, 3);
  shape.append(SurfaceMesh::ellipsoid({0.4, 0.4, 1.4}, 3, {0.9, 0, 0}));
  for (int cells : {5, 9, 14}) {
    VoxelMesherOptions o;
    o.cellsAlongLongestAxis = cells;
    o.insideRule = InsideRule::Winding;
    o.smoothingIterations = 10;
    o.smoothingFraction = 1.0;
    o.laplacianWeight = 0.5;
    o.minVolumeRatio = 0.05;
    VoxelMeshReport rep;
    const TetMesh m = VoxelMesher(o).mesh(shape, &rep);  // TetMesh rejects inverted tets
    const double h3 = rep.cellSize.prod();
    EXPECT_GE(minTetVolume(m), 0.05 * h3 / 6.0 * (1 - 1e-9)) << cells;
    EXPECT_EQ(m.flippedTets(), 0);
    EXPECT_GT(rep.smoothedNodes, 0);
  }
}

TEST(VoxelMesher, MeshIsConforming) {
  // Every boundary triangle must lie on a cube face whose other side is empty; a face shared
  // by two kept cubes split along different diagonals would show up as boundary triangles.
  const SurfaceMesh sphere = SurfaceMesh::icosphere(1.0, 3);
  VoxelMesherOptions o;
  o.cellsAlongLongestAxis = 11;
  VoxelMeshReport rep;
  const TetMesh m = VoxelMesher(o).mesh(sphere, &rep);
  std::set<std::array<int, 3>> cells;
  for (int t = 0; t < m.numTets(); ++t) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int v : m.tets()[t]) c += m.nodes()[v] / 4;
    const Eigen::Vector3d g = (c - rep.origin).cwiseQuotient(rep.cellSize);
    cells.insert({int(std::floor(g.x())), int(std::floor(g.y())), int(std::floor(g.z()))});
  }
  EXPECT_EQ(static_cast<int>(cells.size()), rep.keptCubes);
  for (const auto& tri : m.surface()) {
    const auto& p = m.nodes();
    const Eigen::Vector3d c = (p[tri[0]] + p[tri[1]] + p[tri[2]]) / 3;
    const Eigen::Vector3d nrm = (p[tri[1]] - p[tri[0]]).cross(p[tri[2]] - p[tri[0]]).normalized();
    const Eigen::Vector3d g =
        (c + 0.25 * rep.cellSize.cwiseProduct(nrm) - rep.origin).cwiseQuotient(rep.cellSize);
    const std::array<int, 3> out{int(std::floor(g.x())), int(std::floor(g.y())),
                                 int(std::floor(g.z()))};
    EXPECT_EQ(cells.count(out), 0u);
  }
}

TEST(VoxelMesher, LargestComponentOnly) {
  SurfaceMesh two = SurfaceMesh::icosphere(1.0, 3);
  two.append(SurfaceMesh::icosphere(0.5, 3, {3, 0, 0}));
  VoxelMesherOptions o;
  o.cellSize = 0.2;
  VoxelMeshReport all, big;
  const TetMesh a = VoxelMesher(o).mesh(two, &all);
  o.largestComponentOnly = true;
  const TetMesh b = VoxelMesher(o).mesh(two, &big);
  EXPECT_EQ(all.components, 2);
  EXPECT_GT(big.droppedCubes, 0);
  EXPECT_EQ(big.keptCubes + big.droppedCubes, all.keptCubes);
  EXPECT_NEAR(b.volume(), 4.0 / 3.0 * M_PI, 0.05 * 4.0 / 3.0 * M_PI);
  EXPECT_LT(b.bounds().second.x(), 1.5);
}

TEST(VoxelMesher, WindingRuleMeshesUnionOfInterpenetratingParts) {
  // Two unit spheres, centres 1 apart: union volume 2 (4/3 pi) - pi (4 + 1)(2 - 1)^2 / 12.
  SurfaceMesh u = SurfaceMesh::icosphere(1.0, 4, {-0.5, 0, 0});
  u.append(SurfaceMesh::icosphere(1.0, 4, {0.5, 0, 0}));
  const double exact = 8.0 / 3.0 * M_PI - 5.0 * M_PI / 12.0;
  VoxelMesherOptions o;
  o.cellsAlongLongestAxis = 24;
  o.insideRule = InsideRule::Winding;
  o.smoothingIterations = 4;
  const TetMesh w = VoxelMesher(o).mesh(u);
  EXPECT_LT(std::abs(w.volume() / exact - 1), 0.05);
  // Parity calls the doubly covered lens outside.
  o.insideRule = InsideRule::Parity;
  o.smoothingIterations = 0;
  const TetMesh p = VoxelMesher(o).mesh(u);
  EXPECT_LT(p.volume(), 0.9 * exact);
}

TEST(VoxelMesher, DeterministicAndValidatesInput) {
  const SurfaceMesh s = SurfaceMesh::ellipsoid({1, 0.7, 0.5}, 3);
  VoxelMesherOptions o;
  o.cellsAlongLongestAxis = 10;
  o.smoothingIterations = 2;
  const TetMesh a = VoxelMesher(o).mesh(s), b = VoxelMesher(o).mesh(s);
  ASSERT_EQ(a.numNodes(), b.numNodes());
  EXPECT_EQ(a.tets(), b.tets());
  for (int i = 0; i < a.numNodes(); ++i) EXPECT_EQ(a.nodes()[i], b.nodes()[i]);

  EXPECT_NE(errorOf([&] { VoxelMesher().mesh(SurfaceMesh()); }).find("no triangles"),
            std::string::npos);
  // A single flat triangle encloses nothing.
  const SurfaceMesh tri({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}, "one-triangle");
  const std::string msg = errorOf([&] { VoxelMesher().mesh(tri); });
  EXPECT_NE(msg.find("one-triangle"), std::string::npos) << msg;
  EXPECT_NE(msg.find("no voxel centre is inside"), std::string::npos) << msg;
  VoxelMesherOptions bad;
  bad.smoothingFraction = 0;
  EXPECT_THROW(VoxelMesher{bad}, FemError);
  bad = VoxelMesherOptions();
  bad.numRays = 0;
  EXPECT_THROW(VoxelMesher{bad}, FemError);
}

TEST(VoxelMesher, RayDirectionsAreOffAxisUnitVectors) {
  const auto d = VoxelMesher::rayDirections(9);
  ASSERT_EQ(d.size(), 9u);
  for (const auto& v : d) {
    EXPECT_NEAR(v.norm(), 1.0, 1e-12);
    EXPECT_GT(v.cwiseAbs().minCoeff(), 1e-4);
  }
}
