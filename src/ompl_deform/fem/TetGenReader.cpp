#include "ompl_deform/fem/TetGenReader.h"

#include <algorithm>
#include <climits>
#include <iomanip>
#include <sstream>

#include "ompl_deform/fem/FemError.h"
#include "ompl_deform/fem/LineReader.h"
#include "ompl_deform/util/AtomicFileWriter.h"

namespace ompl_deform::fem {

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() > suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Reject non-comment lines after the records announced in the header.
void expectEnd(LineReader& in, long long count, const std::string& what) {
  if (in.next()) {
    std::ostringstream s;
    s << "unexpected data after the " << count << " " << what << " declared in the header";
    in.fail(s.str());
  }
}

std::vector<Eigen::Vector3d> readNodes(const std::string& path, int& base) {
  LineReader in(path, '#');
  in.require("the .node header '<#points> 3 [<#attributes> [<markers>]]'");
  in.expectTokens(2, 4, ".node header");
  const long long n = in.toInt(0, "number of points", 0, INT_MAX - 1);
  if (n == 0) in.fail("the file declares no points");
  if (in.toInt(1, "dimension") != 3) in.fail("dimension must be 3, found " + in.token(1));
  const long long nAttr = in.size() > 2 ? in.toInt(2, "number of attributes", 0, 1000) : 0;
  const long long nMark = in.size() > 3 ? in.toInt(3, "number of boundary markers", 0, 1) : 0;
  const std::size_t width = static_cast<std::size_t>(4 + nAttr + nMark);

  std::vector<Eigen::Vector3d> nodes;
  nodes.reserve(static_cast<std::size_t>(std::min<long long>(n, 1 << 20)));
  for (long long i = 0; i < n; ++i) {
    std::ostringstream expected;
    expected << "point " << i + 1 << " of " << n;
    in.require(expected.str());
    in.expectTokens(width, width, "point record");
    if (i == 0)
      base = static_cast<int>(in.toInt(0, "first point index", 0, 1));
    else
      in.toInt(0, "point index", base + i, base + i);
    nodes.emplace_back(in.toDouble(1, "x coordinate"), in.toDouble(2, "y coordinate"),
                       in.toDouble(3, "z coordinate"));
    for (std::size_t k = 4; k < width - nMark; ++k) in.toDouble(k, "point attribute");
    if (nMark) in.toInt(width - 1, "boundary marker");
  }
  expectEnd(in, n, "points");
  return nodes;
}

std::vector<Tet> readTets(const std::string& path, int base, int numNodes) {
  LineReader in(path, '#');
  in.require("the .ele header '<#tets> <4|10> [<#attributes>]'");
  in.expectTokens(2, 3, ".ele header");
  const long long n = in.toInt(0, "number of tetrahedra", 0, INT_MAX - 1);
  if (n == 0) in.fail("the file declares no tetrahedra");
  const long long perTet = in.toInt(1, "nodes per tetrahedron");
  if (perTet != 4 && perTet != 10) in.fail("nodes per tetrahedron must be 4 or 10");
  const long long nAttr = in.size() > 2 ? in.toInt(2, "number of attributes", 0, 1000) : 0;
  const std::size_t width = static_cast<std::size_t>(1 + perTet + nAttr);

  std::vector<Tet> tets;
  tets.reserve(static_cast<std::size_t>(std::min<long long>(n, 1 << 20)));
  long long tetBase = 0;
  for (long long i = 0; i < n; ++i) {
    std::ostringstream expected;
    expected << "tetrahedron " << i + 1 << " of " << n;
    in.require(expected.str());
    in.expectTokens(width, width, "tetrahedron record");
    if (i == 0)
      tetBase = in.toInt(0, "first tetrahedron index", 0, 1);
    else
      in.toInt(0, "tetrahedron index", tetBase + i, tetBase + i);
    Tet tet;
    for (int k = 0; k < 4; ++k)
      tet[k] = static_cast<int>(in.toInt(1 + k, "node index", base, base + numNodes - 1) - base);
    for (std::size_t k = 5; k < width - nAttr; ++k)
      in.toInt(k, "node index", base, base + numNodes - 1);
    for (std::size_t k = 1 + perTet; k < width; ++k) in.toDouble(k, "tetrahedron attribute");
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        if (tet[a] == tet[b]) in.fail("tetrahedron repeats node " + std::to_string(tet[a] + base));
    tets.push_back(tet);
  }
  expectEnd(in, n, "tetrahedra");
  return tets;
}

}  // namespace

std::string TetGenReader::basePath(const std::string& nodeOrBasePath) {
  for (const char* ext : {".node", ".ele"})
    if (endsWith(nodeOrBasePath, ext))
      return nodeOrBasePath.substr(0, nodeOrBasePath.size() - std::char_traits<char>::length(ext));
  return nodeOrBasePath;
}

TetMesh TetGenReader::read(const std::string& nodeOrBasePath) {
  const std::string base = basePath(nodeOrBasePath);
  int indexBase = 0;
  std::vector<Eigen::Vector3d> nodes = readNodes(base + ".node", indexBase);
  std::vector<Tet> tets = readTets(base + ".ele", indexBase, static_cast<int>(nodes.size()));
  return TetMesh(std::move(nodes), std::move(tets), true, base + ".ele");
}

void TetGenReader::write(const std::string& basePath, const TetMesh& mesh) {
  const std::string base = TetGenReader::basePath(basePath);
  asFemError([&] {
    util::AtomicFileWriter node(base + ".node");
    util::AtomicFileWriter ele(base + ".ele");
    std::ostream& n = node.stream();
    n << std::setprecision(17);
    n << "# TetGen .node file written by ompl_deform: <#points> <dim> <#attributes> <markers>\n";
    n << mesh.numNodes() << " 3 0 0\n";
    for (int i = 0; i < mesh.numNodes(); ++i) {
      const Eigen::Vector3d& p = mesh.nodes()[i];
      n << i + 1 << ' ' << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    }
    std::ostream& e = ele.stream();
    e << "# TetGen .ele file written by ompl_deform: <#tets> <nodes per tet> <#attributes>\n";
    e << mesh.numTets() << " 4 0\n";
    for (int t = 0; t < mesh.numTets(); ++t) {
      const Tet& tet = mesh.tets()[t];
      e << t + 1 << ' ' << tet[0] + 1 << ' ' << tet[1] + 1 << ' ' << tet[2] + 1 << ' ' << tet[3] + 1
        << '\n';
    }
    node.close();
    ele.close();
    node.commit();
    ele.commit();
  });
}

}  // namespace ompl_deform::fem
