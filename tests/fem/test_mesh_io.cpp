// Tests of mesh file I/O: TetGenReader, GmshReader, VtkWriter (and the atomic writer).
#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdint>
#include <cstring>

#include <Eigen/Core>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "ompl_deform/fem/BoxMesher.h"
#include "ompl_deform/fem/FemError.h"
#include "ompl_deform/fem/GmshReader.h"
#include "ompl_deform/fem/TetGenReader.h"
#include "ompl_deform/fem/TetMesh.h"
#include "ompl_deform/fem/VtkWriter.h"

namespace fs = std::filesystem;
using namespace ompl_deform::fem;

namespace {

std::string data(const std::string& name) {
  return std::string(OMPL_DEFORM_TEST_DATA) + "/fem/" + name;
}

// A fresh, empty directory per test, removed afterwards.
class MeshIoDir {
 public:
  MeshIoDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("ompl_deform_mesh_io_" + std::to_string(::getpid()) + "_" +
                                        info->test_suite_name() + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~MeshIoDir() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string operator/(const std::string& name) const { return (dir_ / name).string(); }
  std::vector<std::string> files() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir_)) out.push_back(e.path().filename());
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  fs::path dir_;
};

// The message of the FemError thrown by f (fails the test if none is thrown).
template <class F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const FemError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected FemError, got other exception: " << e.what();
    return "";
  }
  ADD_FAILURE() << "expected FemError, nothing thrown";
  return "";
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::vector<Eigen::Vector3d> kCubeCorners = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                                                   {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};

// Corner index x + 2y + 4z of a unit-cube corner, -1 if p is not one.
int cornerIndex(const Eigen::Vector3d& p) {
  for (int c = 0; c < 8; ++c)
    if (p == kCubeCorners[c]) return c;
  return -1;
}

// Tets as sets of corner indices, independent of node numbering and orientation.
std::set<std::set<int>> cornerTets(const TetMesh& m) {
  std::set<std::set<int>> out;
  for (const Tet& t : m.tets()) {
    std::set<int> s;
    for (int v : t) s.insert(cornerIndex(m.nodes()[v]));
    out.insert(s);
  }
  return out;
}

const std::set<std::set<int>> kKuhnTets = {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7},
                                           {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};

void expectUnitCube(const TetMesh& m, int tets) {
  EXPECT_EQ(m.numNodes(), 8);
  EXPECT_EQ(m.numTets(), tets);
  EXPECT_NEAR(m.volume(), 1.0, 1e-14);
  for (int t = 0; t < m.numTets(); ++t) EXPECT_GT(m.tetVolume(t), 0.0);
  // The boundary of a cube: 6 faces, each split into 2 triangles; all 8 corners on it.
  EXPECT_EQ(m.surface().size(), 12u);
  EXPECT_EQ(m.surfaceNodes().size(), 8u);
  std::set<int> corners;
  for (const auto& p : m.nodes()) corners.insert(cornerIndex(p));
  EXPECT_EQ(corners, (std::set<int>{0, 1, 2, 3, 4, 5, 6, 7}));
}

void expectSameMesh(const TetMesh& a, const TetMesh& b) {
  ASSERT_EQ(a.numNodes(), b.numNodes());
  ASSERT_EQ(a.numTets(), b.numTets());
  for (int i = 0; i < a.numNodes(); ++i) EXPECT_EQ(a.nodes()[i], b.nodes()[i]) << "node " << i;
  for (int t = 0; t < a.numTets(); ++t) EXPECT_EQ(a.tets()[t], b.tets()[t]) << "tet " << t;
}

// Expect that reading fails with a message that starts with "<file>:<line>:".
void expectErrorAt(const std::string& message, const std::string& file, int line) {
  const std::string where = file + ":" + std::to_string(line) + ": ";
  EXPECT_NE(message.find(where), std::string::npos)
      << "message '" << message << "' lacks '" << where << "'";
}

}  // namespace

// ---------------------------------------------------------------- TetGen

TEST(TetGenReader, ReadsOneBasedFileWithAttributesAndMarkers) {
  TetMesh m = TetGenReader::read(data("cube5"));
  expectUnitCube(m, 5);
  // Node i of the file (1-based) is corner i - 1, in file order.
  for (int c = 0; c < 8; ++c) EXPECT_EQ(m.nodes()[c], kCubeCorners[c]);
  EXPECT_EQ(m.tets()[0][0], 1);  // "1  2 3 5 8": 1-based node 2 -> index 1
  std::set<std::set<int>> five;
  for (const auto& t : BoxMesher::cubeSplit(false)) five.insert({t[0], t[1], t[2], t[3]});
  EXPECT_EQ(cornerTets(m), five);
}

TEST(TetGenReader, ReadsZeroBasedFileWithCrlfAndComments) {
  TetMesh m = TetGenReader::read(data("cube6_zero.node"));
  expectUnitCube(m, 6);
  EXPECT_EQ(cornerTets(m), kKuhnTets);
  EXPECT_EQ(m.tets()[0][0], 0);
}

TEST(TetGenReader, AcceptsBaseNodeOrElePath) {
  TetMesh a = TetGenReader::read(data("cube5"));
  expectSameMesh(a, TetGenReader::read(data("cube5.node")));
  expectSameMesh(a, TetGenReader::read(data("cube5.ele")));
}

TEST(TetGenReader, RoundTripReproducesBoxMesherExactly) {
  MeshIoDir dir;
  // Odd sizes and centre so that coordinates are not short decimals.
  TetMesh box = BoxMesher::mesh(Eigen::Vector3d(0.3, 1.0 / 3.0, 2.7), Eigen::Vector3i(3, 2, 4),
                                Eigen::Vector3d(0.1, -1.0 / 7.0, 1e-3));
  TetGenReader::write(dir / "box", box);
  EXPECT_EQ(dir.files(), (std::vector<std::string>{"box.ele", "box.node"}));
  TetMesh back = TetGenReader::read(dir / "box.ele");
  expectSameMesh(box, back);
  EXPECT_EQ(back.flippedTets(), 0);
  EXPECT_EQ(back.volume(), box.volume());
  // Writing with an extension writes the same pair.
  TetGenReader::write(dir / "box.node", back);
  expectSameMesh(box, TetGenReader::read(dir / "box"));
  EXPECT_EQ(dir.files(), (std::vector<std::string>{"box.ele", "box.node"}));
}

TEST(TetGenReader, MalformedFilesNameFileAndLine) {
  struct Case {
    const char* base;
    const char* file;
    int line;
    const char* text;
  };
  const Case cases[] = {
      {"bad_number", "bad_number.node", 6, "0.5x"},
      {"nan_coord", "nan_coord.node", 8, "not finite"},
      {"bad_index", "bad_index.ele", 5, "node index 9"},
      {"short_record", "short_record.ele", 4, "expected 6 values, found 5"},
      {"truncated", "truncated.ele", 6, "unexpected end of file"},
      {"wrong_count", "wrong_count.node", 10, "after the 7 points"},
      {"bad_dimension", "bad_dimension.node", 2, "dimension"},
      {"repeated_node", "repeated_node.ele", 7, "repeats node 3"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.base);
    std::string msg = errorOf([&] { TetGenReader::read(data(c.base)); });
    expectErrorAt(msg, data(c.file), c.line);
    EXPECT_NE(msg.find(c.text), std::string::npos) << msg;
  }
}

TEST(TetGenReader, MissingFilesAndDegenerateTetsNameTheFile) {
  std::string msg = errorOf([] { TetGenReader::read(data("does_not_exist")); });
  EXPECT_NE(msg.find("does_not_exist.node"), std::string::npos) << msg;
  msg = errorOf([] { TetGenReader::read(data("only_node.node")); });
  EXPECT_NE(msg.find("only_node.ele"), std::string::npos) << msg;
  // Geometry is validated by TetMesh with the .ele path as source.
  msg = errorOf([] { TetGenReader::read(data("degenerate")); });
  EXPECT_NE(msg.find("degenerate.ele"), std::string::npos) << msg;
  EXPECT_NE(msg.find("degenerate"), std::string::npos) << msg;
}

TEST(TetGenReader, FailedWriteLeavesNoFile) {
  MeshIoDir dir;
  TetMesh box = BoxMesher::mesh(Eigen::Vector3d(1, 1, 1), Eigen::Vector3i(1, 1, 1));
  // Target directory does not exist.
  std::string msg = errorOf([&] { TetGenReader::write(dir / "missing_dir/box", box); });
  EXPECT_NE(msg.find("missing_dir/box.node"), std::string::npos) << msg;
  EXPECT_TRUE(dir.files().empty());
  // The .ele target is a directory, so its rename fails; no temporary file may remain.
  fs::create_directory(dir / "box.ele");
  msg = errorOf([&] { TetGenReader::write(dir / "box", box); });
  EXPECT_NE(msg.find("box.ele"), std::string::npos) << msg;
  for (const std::string& f : dir.files())
    EXPECT_EQ(f.find(".tmp"), std::string::npos) << "left over: " << f;
}

// ---------------------------------------------------------------- Gmsh

TEST(GmshReader, ReadsVersion22WithNonContiguousTags) {
  TetMesh m = GmshReader::read(data("cube_v22.msh"));
  expectUnitCube(m, 6);
  EXPECT_EQ(cornerTets(m), kKuhnTets);
  // Nodes are numbered in file order: tag 21 = (1,1,0) comes first, tag 11 = origin second.
  EXPECT_EQ(m.nodes()[0], Eigen::Vector3d(1, 1, 0));
  EXPECT_EQ(m.nodes()[1], Eigen::Vector3d(0, 0, 0));
}

TEST(GmshReader, ReadsVersion41BlocksAndDropsNodesWithoutTets) {
  TetMesh m = GmshReader::read(data("cube_v41.msh"));
  // The file has 9 nodes; node 999 at (5,5,5) belongs only to a point element.
  expectUnitCube(m, 6);
  EXPECT_EQ(cornerTets(m), kKuhnTets);
  EXPECT_EQ(m.bounds().second, Eigen::Vector3d(1, 1, 1));
}

TEST(GmshReader, BothVersionsGiveTheSameGeometry) {
  TetMesh a = GmshReader::read(data("cube_v22.msh"));
  TetMesh b = GmshReader::read(data("cube_v41.msh"));
  EXPECT_EQ(cornerTets(a), cornerTets(b));
  EXPECT_DOUBLE_EQ(a.volume(), b.volume());
}

TEST(GmshReader, RejectsBinaryFiles) {
  std::string msg = errorOf([] { GmshReader::read(data("binary.msh")); });
  expectErrorAt(msg, data("binary.msh"), 2);
  EXPECT_NE(msg.find("binary"), std::string::npos) << msg;
  EXPECT_NE(msg.find("ASCII"), std::string::npos) << msg;
}

TEST(GmshReader, MalformedFilesNameFileAndLine) {
  struct Case {
    const char* file;
    int line;
    const char* text;
  };
  const Case cases[] = {
      {"v30.msh", 2, "unsupported .msh format version 3.0"},
      {"v40.msh", 2, "unsupported .msh format version 4"},
      {"v22_bad_tag.msh", 28, "node tag 77"},
      {"v22_truncated.msh", 27, "unexpected end of file"},
      {"v22_wrong_count.msh", 18, "expected $EndNodes"},
      {"v22_short_section.msh", 31, "fewer records than declared"},
      {"v22_duplicate_tag.msh", 17, "duplicate node tag 21"},
      {"v41_bad_number.msh", 29, "'1.0.0' is not a number"},
      {"v41_wrong_count.msh", 11, "declares 10 nodes but the blocks hold 9"},
      {"v41_short_record.msh", 44, "expected 5 values, found 4"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    std::string msg = errorOf([&] { GmshReader::read(data(c.file)); });
    expectErrorAt(msg, data(c.file), c.line);
    EXPECT_NE(msg.find(c.text), std::string::npos) << msg;
  }
}

TEST(GmshReader, MissingFileAndNoTetsNameTheFile) {
  std::string msg = errorOf([] { GmshReader::read(data("does_not_exist.msh")); });
  EXPECT_NE(msg.find("does_not_exist.msh"), std::string::npos) << msg;
  MeshIoDir dir;
  {
    std::ofstream out(dir / "surface.msh");
    out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n"
           "$EndNodes\n$Elements\n1\n1 2 2 0 1 1 2 3\n$EndElements\n";
  }
  msg = errorOf([&] { GmshReader::read(dir / "surface.msh"); });
  EXPECT_NE(msg.find("surface.msh"), std::string::npos) << msg;
  EXPECT_NE(msg.find("no 4-node tetrahedra"), std::string::npos) << msg;
  EXPECT_NE(msg.find("2 (x1)"), std::string::npos) << msg;
}

// ---------------------------------------------------------------- VTK

namespace {

// Numbers between the '>' closing the DataArray tag with Name="<name>" and its </DataArray>.
std::vector<double> vtuArray(const std::string& xml, const std::string& name) {
  std::size_t at = xml.find("Name=\"" + name + "\"");
  if (at == std::string::npos) {
    ADD_FAILURE() << "no DataArray " << name;
    return {};
  }
  std::size_t begin = xml.find('>', at) + 1;
  std::size_t end = xml.find("</DataArray>", begin);
  std::istringstream s(xml.substr(begin, end - begin));
  std::vector<double> out;
  double v;
  while (s >> v) out.push_back(v);
  return out;
}

std::string vtuAttribute(const std::string& xml, const std::string& attr) {
  std::size_t at = xml.find(attr + "=\"");
  if (at == std::string::npos) return "";
  at += attr.size() + 2;
  return xml.substr(at, xml.find('"', at) - at);
}

// Legacy file: keyword -> numbers following it up to the next keyword line.
std::map<std::string, std::vector<double>> legacySections(
    const std::string& text, std::map<std::string, std::string>& head) {
  std::map<std::string, std::vector<double>> out;
  std::istringstream in(text);
  std::string line, current;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (n <= 4) continue;  // version, title, ASCII, DATASET
    if (!line.empty() && std::isalpha(static_cast<unsigned char>(line[0]))) {
      std::istringstream s(line);
      std::string keyword;
      s >> keyword;
      if (keyword == "LOOKUP_TABLE") continue;
      current = keyword;
      std::getline(s, head[current]);
      if (current == "SCALARS" || current == "VECTORS") {
        std::istringstream t(head[current]);
        t >> current;  // data under the array name
      }
      continue;
    }
    std::istringstream s(line);
    double v;
    while (s >> v) out[current].push_back(v);
  }
  return out;
}

struct VtkFixture {
  TetMesh mesh = BoxMesher::mesh(Eigen::Vector3d(1.0, 0.5, 0.25), Eigen::Vector3i(2, 1, 1),
                                 Eigen::Vector3d(0.1, 0.2, 0.3));
  std::vector<Eigen::Vector3d> disp;
  std::vector<double> energy;
  VtkFixture() {
    for (int i = 0; i < mesh.numNodes(); ++i) disp.emplace_back(0.1 * i, -1.0 / (i + 3), 2.0);
    for (int t = 0; t < mesh.numTets(); ++t) energy.push_back(0.5 * t + 1.0 / 3.0);
  }
};

}  // namespace

TEST(VtkWriter, VtuHoldsDeformedPointsDisplacementAndEnergy) {
  MeshIoDir dir;
  VtkFixture f;
  VtkWriter::write(dir / "out.vtu", f.mesh, &f.disp, &f.energy);
  EXPECT_EQ(dir.files(), (std::vector<std::string>{"out.vtu"}));
  const std::string xml = slurp(dir / "out.vtu");
  EXPECT_EQ(xml.rfind("<?xml", 0), 0u);
  EXPECT_NE(xml.find("type=\"UnstructuredGrid\""), std::string::npos);
  EXPECT_EQ(vtuAttribute(xml, "NumberOfPoints"), std::to_string(f.mesh.numNodes()));
  EXPECT_EQ(vtuAttribute(xml, "NumberOfCells"), std::to_string(f.mesh.numTets()));
  ASSERT_EQ(f.mesh.numNodes(), 12);
  ASSERT_EQ(f.mesh.numTets(), 10);

  std::vector<double> pts = vtuArray(xml, "Points"), d = vtuArray(xml, "displacement");
  ASSERT_EQ(pts.size(), 3u * 12);
  ASSERT_EQ(d.size(), 3u * 12);
  for (int i = 0; i < 12; ++i)
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(d[3 * i + k], f.disp[i][k]);
      EXPECT_EQ(pts[3 * i + k], f.mesh.nodes()[i][k] + f.disp[i][k]);
    }
  // Node 11 of this grid is (0.6, 0.45, 0.425) at rest; d = (1.1, -1/14, 2).
  EXPECT_NEAR(pts[33], 1.7, 1e-15);
  EXPECT_NEAR(pts[35], 2.425, 1e-15);
  std::vector<double> e = vtuArray(xml, "energy");
  ASSERT_EQ(e.size(), 10u);
  for (int t = 0; t < 10; ++t) EXPECT_EQ(e[t], f.energy[t]);
  std::vector<double> conn = vtuArray(xml, "connectivity"), off = vtuArray(xml, "offsets"),
                      types = vtuArray(xml, "types");
  ASSERT_EQ(conn.size(), 40u);
  ASSERT_EQ(off.size(), 10u);
  ASSERT_EQ(types.size(), 10u);
  for (int t = 0; t < 10; ++t) {
    for (int k = 0; k < 4; ++k) EXPECT_EQ(conn[4 * t + k], f.mesh.tets()[t][k]);
    EXPECT_EQ(off[t], 4 * (t + 1));
    EXPECT_EQ(types[t], 10);
  }
}

TEST(VtkWriter, VtuWithoutDataHoldsRestPoints) {
  MeshIoDir dir;
  VtkFixture f;
  VtkWriter::write(dir / "rest.VTU", f.mesh);
  const std::string xml = slurp(dir / "rest.VTU");
  EXPECT_EQ(xml.find("displacement\" Number"), std::string::npos);
  EXPECT_EQ(xml.find("<CellData"), std::string::npos);
  std::vector<double> pts = vtuArray(xml, "Points");
  ASSERT_EQ(pts.size(), 36u);
  for (int i = 0; i < 12; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(pts[3 * i + k], f.mesh.nodes()[i][k]);
}

TEST(VtkWriter, LegacyVtkParsesBack) {
  MeshIoDir dir;
  VtkFixture f;
  VtkWriter::write(dir / "out.vtk", f.mesh, &f.disp, &f.energy);
  const std::string text = slurp(dir / "out.vtk");
  EXPECT_EQ(text.rfind("# vtk DataFile Version 3.0\n", 0), 0u);
  EXPECT_NE(text.find("\nASCII\nDATASET UNSTRUCTURED_GRID\n"), std::string::npos);
  std::map<std::string, std::string> head;
  auto sec = legacySections(text, head);
  EXPECT_EQ(head["POINTS"], " 12 double");
  EXPECT_EQ(head["CELLS"], " 10 50");
  EXPECT_EQ(head["CELL_TYPES"], " 10");
  EXPECT_EQ(head["CELL_DATA"], " 10");
  EXPECT_EQ(head["POINT_DATA"], " 12");
  EXPECT_EQ(head["SCALARS"], " energy double 1");
  EXPECT_EQ(head["VECTORS"], " displacement double");
  ASSERT_EQ(sec["POINTS"].size(), 36u);
  ASSERT_EQ(sec["displacement"].size(), 36u);
  for (int i = 0; i < 12; ++i)
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(sec["displacement"][3 * i + k], f.disp[i][k]);
      EXPECT_EQ(sec["POINTS"][3 * i + k], f.mesh.nodes()[i][k] + f.disp[i][k]);
    }
  ASSERT_EQ(sec["CELLS"].size(), 50u);
  for (int t = 0; t < 10; ++t) {
    EXPECT_EQ(sec["CELLS"][5 * t], 4);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(sec["CELLS"][5 * t + 1 + k], f.mesh.tets()[t][k]);
  }
  EXPECT_EQ(sec["CELL_TYPES"], std::vector<double>(10, 10.0));
  ASSERT_EQ(sec["energy"].size(), 10u);
  for (int t = 0; t < 10; ++t) EXPECT_EQ(sec["energy"][t], f.energy[t]);
}

// Reads `count` little- or big-endian values of type T at p.
template <class T>
std::vector<double> decode(const char* p, std::size_t count, bool bigEndian) {
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i) {
    std::uint64_t bits = 0;
    for (std::size_t k = 0; k < sizeof(T); ++k) {
      const std::size_t shift = 8 * (bigEndian ? sizeof(T) - 1 - k : k);
      bits |= static_cast<std::uint64_t>(static_cast<unsigned char>(p[i * sizeof(T) + k])) << shift;
    }
    T v;
    if constexpr (sizeof(T) == 8) {
      std::memcpy(&v, &bits, 8);
    } else {
      v = static_cast<T>(bits);
    }
    out.push_back(static_cast<double>(v));
  }
  return out;
}

// Array `name` of a .vtu with raw appended data, as doubles.
std::vector<double> appendedArray(const std::string& xml, const std::string& name) {
  const std::size_t tag = xml.find("Name=\"" + name + "\"");
  if (tag == std::string::npos) return {};
  const std::size_t start = xml.rfind("<DataArray", tag), end = xml.find('>', tag);
  const std::string head = xml.substr(start, end - start);
  auto attribute = [&](const std::string& key) {
    const std::size_t k = head.find(key + "=\"") + key.size() + 2;
    return head.substr(k, head.find('"', k) - k);
  };
  EXPECT_EQ(attribute("format"), "appended");
  const std::size_t blob = xml.find('_', xml.find("<AppendedData encoding=\"raw\">")) + 1;
  const char* p = xml.data() + blob + std::stoul(attribute("offset"));
  const std::uint64_t bytes = static_cast<std::uint64_t>(decode<std::uint64_t>(p, 1, false)[0]);
  const std::string type = attribute("type");
  if (type == "Float64") return decode<double>(p + 8, bytes / 8, false);
  if (type == "Int64") return decode<std::int64_t>(p + 8, bytes / 8, false);
  if (type == "UInt8") return decode<std::uint8_t>(p + 8, bytes, false);
  ADD_FAILURE() << "unexpected type " << type;
  return {};
}

TEST(VtkWriter, BinaryVtuHoldsTheAsciiValuesBitExactly) {
  MeshIoDir dir;
  VtkFixture f;
  VtkWriter::write(dir / "a.vtu", f.mesh, &f.disp, &f.energy);
  VtkWriter::write(dir / "b.vtu", f.mesh, &f.disp, &f.energy, VtkWriter::Encoding::Binary);
  const std::string ascii = slurp(dir / "a.vtu"), binary = slurp(dir / "b.vtu");
  EXPECT_NE(binary.find("header_type=\"UInt64\""), std::string::npos);
  EXPECT_EQ(binary.find("format=\"ascii\""), std::string::npos);
  for (const char* name :
       {"Points", "displacement", "energy", "connectivity", "offsets", "types"}) {
    const std::vector<double> a = vtuArray(ascii, name), b = appendedArray(binary, name);
    ASSERT_FALSE(a.empty()) << name;
    EXPECT_EQ(a, b) << name;
  }
  EXPECT_EQ(appendedArray(binary, "Points")[33], f.mesh.nodes()[11].x() + f.disp[11].x());
}

TEST(VtkWriter, BinaryLegacyVtkIsBigEndian) {
  MeshIoDir dir;
  VtkFixture f;
  VtkWriter::write(dir / "b.vtk", f.mesh, &f.disp, &f.energy, VtkWriter::Encoding::Binary);
  const std::string text = slurp(dir / "b.vtk");
  EXPECT_NE(text.find("\nBINARY\nDATASET UNSTRUCTURED_GRID\n"), std::string::npos);
  auto section = [&](const std::string& header) {
    const std::size_t at = text.find(header);
    EXPECT_NE(at, std::string::npos) << header;
    return text.data() + at + header.size();
  };
  const std::vector<double> pts = decode<double>(section("POINTS 12 double\n"), 36, true);
  const std::vector<double> cells = decode<std::int32_t>(section("CELLS 10 50\n"), 50, true);
  const std::vector<double> types = decode<std::int32_t>(section("CELL_TYPES 10\n"), 10, true);
  const std::vector<double> e = decode<double>(section("LOOKUP_TABLE default\n"), 10, true);
  const std::vector<double> d = decode<double>(section("VECTORS displacement double\n"), 36, true);
  for (int i = 0; i < 12; ++i)
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(pts[3 * i + k], f.mesh.nodes()[i][k] + f.disp[i][k]);
      EXPECT_EQ(d[3 * i + k], f.disp[i][k]);
    }
  for (int t = 0; t < 10; ++t) {
    EXPECT_EQ(cells[5 * t], 4);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(cells[5 * t + 1 + k], f.mesh.tets()[t][k]);
    EXPECT_EQ(types[t], 10);
    EXPECT_EQ(e[t], f.energy[t]);
  }
}

TEST(VtkWriter, InvalidInputThrowsAndLeavesNoFile) {
  MeshIoDir dir;
  VtkFixture f;
  std::vector<Eigen::Vector3d> shortDisp(f.disp.begin(), f.disp.end() - 1);
  std::string msg = errorOf([&] { VtkWriter::write(dir / "a.vtu", f.mesh, &shortDisp, nullptr); });
  EXPECT_NE(msg.find("a.vtu"), std::string::npos) << msg;
  EXPECT_NE(msg.find("11 entries"), std::string::npos) << msg;

  std::vector<double> nanEnergy = f.energy;
  nanEnergy[3] = std::nan("");
  msg = errorOf([&] { VtkWriter::write(dir / "b.vtk", f.mesh, nullptr, &nanEnergy); });
  EXPECT_NE(msg.find("b.vtk"), std::string::npos) << msg;
  EXPECT_NE(msg.find("tetrahedron 3 is not finite"), std::string::npos) << msg;

  std::vector<Eigen::Vector3d> infDisp = f.disp;
  infDisp[5].y() = std::numeric_limits<double>::infinity();
  msg = errorOf([&] { VtkWriter::write(dir / "c.vtu", f.mesh, &infDisp, nullptr); });
  EXPECT_NE(msg.find("node 5 is not finite"), std::string::npos) << msg;

  msg = errorOf([&] { VtkWriter::write(dir / "d.txt", f.mesh); });
  EXPECT_NE(msg.find("d.txt"), std::string::npos) << msg;
  EXPECT_NE(msg.find(".vtu or .vtk"), std::string::npos) << msg;
  EXPECT_TRUE(dir.files().empty());
}

TEST(VtkWriter, FailedWriteKeepsOldFileAndLeavesNoTemporary) {
  MeshIoDir dir;
  VtkFixture f;
  VtkWriter::write(dir / "keep.vtu", f.mesh);
  const std::string before = slurp(dir / "keep.vtu");
  std::vector<double> bad(3, 1.0);
  errorOf([&] { VtkWriter::write(dir / "keep.vtu", f.mesh, nullptr, &bad); });
  EXPECT_EQ(slurp(dir / "keep.vtu"), before);
  // Rename onto a directory fails after the data was written: the .tmp must be gone.
  fs::create_directory(dir / "isdir.vtk");
  std::string msg = errorOf([&] { VtkWriter::write(dir / "isdir.vtk", f.mesh, &f.disp); });
  EXPECT_NE(msg.find("isdir.vtk"), std::string::npos) << msg;
  msg = errorOf([&] { VtkWriter::write(dir / "no/such/dir.vtu", f.mesh); });
  EXPECT_NE(msg.find("no/such/dir.vtu"), std::string::npos) << msg;
  EXPECT_EQ(dir.files(), (std::vector<std::string>{"isdir.vtk", "keep.vtu"}));
}

// ---------------------------------------------------------------- MeshIo: cross-format

TEST(MeshIo, GmshMeshWrittenAsTetGenReadsBackIdentical) {
  MeshIoDir dir;
  TetMesh m = GmshReader::read(data("cube_v41.msh"));
  TetGenReader::write(dir / "cube", m);
  expectSameMesh(m, TetGenReader::read(dir / "cube"));
}
