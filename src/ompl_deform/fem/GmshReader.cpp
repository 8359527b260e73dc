#include "ompl_deform/fem/GmshReader.h"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <map>
#include <sstream>
#include <unordered_map>

#include "ompl_deform/fem/FemError.h"
#include "ompl_deform/fem/LineReader.h"

namespace ompl_deform::fem {

namespace {

constexpr long long kTetType = 4;
constexpr long long kMaxCount = INT_MAX - 1;

struct RawNode {
  long long tag;
  Eigen::Vector3d x;
};

struct RawTet {
  std::array<long long, 4> tags;
  int line;
};

class MshParser {
 public:
  explicit MshParser(const std::string& path) : in_(path, '\0') {}

  TetMesh parse() {
    readFormat();
    bool haveNodes = false, haveElements = false;
    while (in_.next()) {
      const std::string& head = in_.token(0);
      if (head.empty() || head[0] != '$' || in_.size() != 1)
        in_.fail("expected a section header such as $Nodes, found '" + head + "'");
      if (head == "$Nodes") {
        if (haveNodes) in_.fail("duplicate $Nodes section");
        haveNodes = true;
        version4_ ? readNodes4() : readNodes2();
        expectEnd("$EndNodes");
      } else if (head == "$Elements") {
        if (haveElements) in_.fail("duplicate $Elements section");
        haveElements = true;
        version4_ ? readElements4() : readElements2();
        expectEnd("$EndElements");
      } else if (head == "$MeshFormat") {
        in_.fail("duplicate $MeshFormat section");
      } else {
        skipSection(head);
      }
    }
    if (!haveNodes) in_.fail("no $Nodes section in the file");
    if (!haveElements) in_.fail("no $Elements section in the file");
    return build();
  }

 private:
  void readFormat() {
    in_.require("$MeshFormat");
    if (in_.token(0) != "$MeshFormat")
      in_.fail("not a Gmsh .msh file: expected $MeshFormat, found '" + in_.token(0) + "'");
    in_.require("'<version> <file-type> <data-size>'");
    in_.expectTokens(3, 3, "$MeshFormat record");
    const std::string& version = in_.token(0);
    const long long fileType = in_.toInt(1, "file type");
    if (fileType != 0)
      in_.fail("binary .msh files are not supported (file type " + in_.token(1) +
               "); re-save the mesh as ASCII (Gmsh option Mesh.Binary = 0)");
    double v = in_.toDouble(0, "format version");
    if (v >= 2.0 && v < 3.0)
      version4_ = false;
    else if (version == "4.1")
      version4_ = true;
    else
      in_.fail("unsupported .msh format version " + version + " (supported: 2.2 and 4.1)");
    expectEnd("$EndMeshFormat");
  }

  void expectEnd(const std::string& end) {
    in_.require(end);
    if (in_.size() != 1 || in_.token(0) != end)
      in_.fail("expected " + end + ", found '" + in_.token(0) + "' (wrong count in the section?)");
  }

  // Next data line of a section; a '$' line here means the section is shorter than declared.
  void record(const std::string& expected) {
    in_.require(expected);
    if (in_.token(0)[0] == '$')
      in_.fail("found '" + in_.token(0) + "', expected " + expected +
               " (the section holds fewer records than declared)");
  }

  void skipSection(const std::string& head) {
    const std::string end = "$End" + head.substr(1);
    const int start = in_.lineNumber();
    while (true) {
      if (!in_.next())
        in_.fail("unexpected end of file, expected " + end + " closing the section opened at " +
                 in_.where(start));
      if (in_.token(0) == end) return;
    }
  }

  void addNode(long long tag, const Eigen::Vector3d& x) {
    auto [it, inserted] = index_.emplace(tag, static_cast<int>(nodes_.size()));
    if (!inserted)
      in_.fail("duplicate node tag " + std::to_string(tag) + " (first defined at " +
               in_.where(nodeLines_[it->second]) + ")");
    nodes_.push_back({tag, x});
    nodeLines_.push_back(in_.lineNumber());
  }

  Eigen::Vector3d coordinates(std::size_t first) {
    return {in_.toDouble(first, "x coordinate"), in_.toDouble(first + 1, "y coordinate"),
            in_.toDouble(first + 2, "z coordinate")};
  }

  RawTet tetRecord(std::size_t first) {
    RawTet t;
    for (int k = 0; k < 4; ++k) t.tags[k] = in_.toInt(first + k, "node tag");
    t.line = in_.lineNumber();
    return t;
  }

  void readNodes2() {
    record("the number of nodes");
    in_.expectTokens(1, 1, "$Nodes count");
    const long long n = in_.toInt(0, "number of nodes", 0, kMaxCount);
    for (long long i = 0; i < n; ++i) {
      record("node " + std::to_string(i + 1) + " of " + std::to_string(n));
      in_.expectTokens(4, 4, "node record '<tag> <x> <y> <z>'");
      const long long tag = in_.toInt(0, "node tag");
      addNode(tag, coordinates(1));
    }
  }

  void readElements2() {
    record("the number of elements");
    in_.expectTokens(1, 1, "$Elements count");
    const long long n = in_.toInt(0, "number of elements", 0, kMaxCount);
    for (long long i = 0; i < n; ++i) {
      record("element " + std::to_string(i + 1) + " of " + std::to_string(n));
      in_.expectTokens(3, SIZE_MAX, "element record '<tag> <type> <#tags> <tags...> <nodes...>'");
      in_.toInt(0, "element tag");
      const long long type = in_.toInt(1, "element type");
      const long long nTags = in_.toInt(2, "number of element tags", 0, 1000);
      if (type != kTetType) {
        ++ignored_[type];
        continue;
      }
      const std::size_t width = static_cast<std::size_t>(3 + nTags + 4);
      in_.expectTokens(width, width, "tetrahedron record");
      for (std::size_t k = 3; k < width - 4; ++k) in_.toInt(k, "element tag");
      tets_.push_back(tetRecord(3 + nTags));
    }
  }

  void readNodes4() {
    record("'<#blocks> <#nodes> <min tag> <max tag>'");
    in_.expectTokens(4, 4, "$Nodes header");
    const int header = in_.lineNumber();
    const long long blocks = in_.toInt(0, "number of entity blocks", 0, kMaxCount);
    const long long n = in_.toInt(1, "number of nodes", 0, kMaxCount);
    long long total = 0;
    std::vector<long long> tags;
    for (long long b = 0; b < blocks; ++b) {
      record("node block " + std::to_string(b + 1) + " of " + std::to_string(blocks));
      in_.expectTokens(4, 4, "node block header '<dim> <tag> <parametric> <#nodes>'");
      const long long dim = in_.toInt(0, "entity dimension", 0, 3);
      in_.toInt(1, "entity tag");
      const long long parametric = in_.toInt(2, "parametric flag", 0, 1);
      const long long count = in_.toInt(3, "number of nodes in block", 0, n - total);
      total += count;
      tags.clear();
      for (long long i = 0; i < count; ++i) {
        record("node tag " + std::to_string(i + 1) + " of " + std::to_string(count));
        in_.expectTokens(1, 1, "node tag");
        tags.push_back(in_.toInt(0, "node tag"));
      }
      const std::size_t width = static_cast<std::size_t>(3 + (parametric ? dim : 0));
      for (long long i = 0; i < count; ++i) {
        record("coordinates of node " + std::to_string(i + 1) + " of " + std::to_string(count));
        in_.expectTokens(width, width, "node coordinates");
        addNode(tags[i], coordinates(0));
      }
    }
    if (total != n) {
      std::ostringstream s;
      s << in_.where(header) << ": the $Nodes header declares " << n
        << " nodes but the blocks hold " << total;
      throw FemError(s.str());
    }
  }

  void readElements4() {
    record("'<#blocks> <#elements> <min tag> <max tag>'");
    in_.expectTokens(4, 4, "$Elements header");
    const int header = in_.lineNumber();
    const long long blocks = in_.toInt(0, "number of entity blocks", 0, kMaxCount);
    const long long n = in_.toInt(1, "number of elements", 0, kMaxCount);
    long long total = 0;
    for (long long b = 0; b < blocks; ++b) {
      record("element block " + std::to_string(b + 1) + " of " + std::to_string(blocks));
      in_.expectTokens(4, 4, "element block header '<dim> <tag> <type> <#elements>'");
      in_.toInt(0, "entity dimension", 0, 3);
      in_.toInt(1, "entity tag");
      const long long type = in_.toInt(2, "element type");
      const long long count = in_.toInt(3, "number of elements in block", 0, n - total);
      total += count;
      for (long long i = 0; i < count; ++i) {
        record("element " + std::to_string(i + 1) + " of " + std::to_string(count) +
               " in the block");
        if (type != kTetType) {
          ++ignored_[type];
          continue;
        }
        in_.expectTokens(5, 5, "tetrahedron record '<tag> <n1> <n2> <n3> <n4>'");
        in_.toInt(0, "element tag");
        tets_.push_back(tetRecord(1));
      }
    }
    if (total != n) {
      std::ostringstream s;
      s << in_.where(header) << ": the $Elements header declares " << n
        << " elements but the blocks hold " << total;
      throw FemError(s.str());
    }
  }

  TetMesh build() {
    if (tets_.empty()) {
      std::ostringstream s;
      s << in_.path() << ": no 4-node tetrahedra (element type 4) in the file";
      if (!ignored_.empty()) {
        s << "; ignored element types:";
        for (const auto& [type, count] : ignored_) s << ' ' << type << " (x" << count << ")";
      }
      throw FemError(s.str());
    }
    // Resolve tags; keep only nodes referenced by a tet, in file order.
    std::vector<int> newIndex(nodes_.size(), -1);
    std::vector<std::array<int, 4>> raw;
    raw.reserve(tets_.size());
    for (const RawTet& t : tets_) {
      std::array<int, 4> ids;
      for (int k = 0; k < 4; ++k) {
        auto it = index_.find(t.tags[k]);
        if (it == index_.end())
          throw FemError(in_.where(t.line) + ": tetrahedron references node tag " +
                         std::to_string(t.tags[k]) + ", which is not defined in $Nodes");
        ids[k] = it->second;
      }
      for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b)
          if (ids[a] == ids[b])
            throw FemError(in_.where(t.line) + ": tetrahedron repeats node tag " +
                           std::to_string(t.tags[a]));
      for (int id : ids) newIndex[id] = 0;
      raw.push_back(ids);
    }
    std::vector<Eigen::Vector3d> nodes;
    for (std::size_t i = 0; i < nodes_.size(); ++i)
      if (newIndex[i] == 0) {
        newIndex[i] = static_cast<int>(nodes.size());
        nodes.push_back(nodes_[i].x);
      }
    std::vector<Tet> tets;
    tets.reserve(raw.size());
    for (const auto& ids : raw)
      tets.push_back({newIndex[ids[0]], newIndex[ids[1]], newIndex[ids[2]], newIndex[ids[3]]});
    return TetMesh(std::move(nodes), std::move(tets), true, in_.path());
  }

  LineReader in_;
  bool version4_ = false;
  std::vector<RawNode> nodes_;
  std::vector<int> nodeLines_;
  std::unordered_map<long long, int> index_;
  std::vector<RawTet> tets_;
  std::map<long long, long long> ignored_;
};

}  // namespace

TetMesh GmshReader::read(const std::string& path) { return MshParser(path).parse(); }

}  // namespace ompl_deform::fem
