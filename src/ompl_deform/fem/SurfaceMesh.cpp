#include "ompl_deform/fem/SurfaceMesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "ompl_deform/fem/FemError.h"
#include "ompl_deform/util/AtomicFileWriter.h"
#include "ompl_deform/util/InputFile.h"
#include "ompl_deform/util/NumberParser.h"

namespace ompl_deform::fem {

namespace {

std::string where(const std::string& source, int line) {
  return source + ":" + std::to_string(line) + ": ";
}

/** Parse a whole token as a double (NaN and infinities are reported by the callers); false if
    it is not a number. */
bool parseDouble(const std::string& tok, double& out) {
  return util::NumberParser::parseDouble(tok, out, true) == util::NumberParser::Status::Ok;
}

/** Parse a whole token as an integer. */
bool parseLong(const std::string& tok, long long& out) {
  return util::NumberParser::parseInteger(tok, out) == util::NumberParser::Status::Ok;
}

std::vector<std::string> splitWords(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream s(line);
  std::string w;
  while (s >> w) out.push_back(w);
  return out;
}

std::string lowerExtension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of("/\\");
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

/** Merges bitwise-equal coordinates into one vertex (STL stores every triangle corner). */
class VertexWelder {
 public:
  int add(const Eigen::Vector3d& p) {
    const std::array<double, 3> key{p.x(), p.y(), p.z()};
    auto it = index_.find(key);
    if (it != index_.end()) return it->second;
    const int id = static_cast<int>(vertices_.size());
    index_.emplace(key, id);
    vertices_.push_back(p);
    return id;
  }
  std::vector<Eigen::Vector3d> take() { return std::move(vertices_); }

 private:
  std::map<std::array<double, 3>, int> index_;
  std::vector<Eigen::Vector3d> vertices_;
};

float readFloatLE(const unsigned char* p) {
  const std::uint32_t u =
      static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
      (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

std::uint32_t readU32LE(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

void writeU32LE(std::ostream& out, std::uint32_t u) {
  const unsigned char b[4] = {
      static_cast<unsigned char>(u & 0xff), static_cast<unsigned char>((u >> 8) & 0xff),
      static_cast<unsigned char>((u >> 16) & 0xff), static_cast<unsigned char>((u >> 24) & 0xff)};
  out.write(reinterpret_cast<const char*>(b), 4);
}

void writeFloatLE(std::ostream& out, float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  writeU32LE(out, u);
}

SurfaceMesh parseStlBinary(const std::string& data, const std::string& path) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
  const std::uint64_t count = readU32LE(bytes + 80);
  VertexWelder welder;
  std::vector<Triangle> tris;
  tris.reserve(count);
  for (std::uint64_t t = 0; t < count; ++t) {
    const unsigned char* rec = bytes + 84 + 50 * t;
    Triangle tri;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d p;
      for (int a = 0; a < 3; ++a) p[a] = readFloatLE(rec + 12 + 12 * k + 4 * a);
      if (!p.allFinite())
        throw FemError(path + ": binary STL triangle " + std::to_string(t) +
                       " has a non-finite vertex coordinate");
      tri[k] = welder.add(p);
    }
    tris.push_back(tri);
  }
  if (tris.empty()) throw FemError(path + ": binary STL contains no triangles");
  return SurfaceMesh(welder.take(), std::move(tris), path);
}

SurfaceMesh parseStlAscii(const std::string& data, const std::string& path) {
  enum class State { Solid, Facet, OuterLoop, Vertex, EndLoop, EndFacet };
  State state = State::Solid;
  std::istringstream in(data);
  std::string line;
  int lineNo = 0, corner = 0;
  VertexWelder welder;
  std::vector<Triangle> tris;
  Triangle tri{};
  auto fail = [&](const std::string& msg) { throw FemError(where(path, lineNo) + msg); };
  while (std::getline(in, line)) {
    ++lineNo;
    const auto w = splitWords(line);
    if (w.empty()) continue;
    const std::string& key = w[0];
    switch (state) {
      case State::Solid:
        if (key != "solid") fail("expected 'solid', found '" + key + "'");
        state = State::Facet;
        break;
      case State::Facet:
        if (key == "endsolid") {
          state = State::Solid;
        } else if (key == "facet") {
          // The normal is ignored (it is recomputed from the vertices) but must be well formed.
          double n;
          if (w.size() != 5 || w[1] != "normal" || !parseDouble(w[2], n) || !parseDouble(w[3], n) ||
              !parseDouble(w[4], n))
            fail("malformed 'facet normal nx ny nz' line");
          state = State::OuterLoop;
        } else {
          fail("expected 'facet' or 'endsolid', found '" + key + "'");
        }
        break;
      case State::OuterLoop:
        if (w.size() != 2 || key != "outer" || w[1] != "loop") fail("expected 'outer loop'");
        state = State::Vertex;
        corner = 0;
        break;
      case State::Vertex: {
        if (key != "vertex") fail("expected 'vertex', found '" + key + "'");
        Eigen::Vector3d p;
        if (w.size() != 4 || !parseDouble(w[1], p.x()) || !parseDouble(w[2], p.y()) ||
            !parseDouble(w[3], p.z()))
          fail("malformed 'vertex x y z' line");
        if (!p.allFinite()) fail("vertex has a non-finite coordinate");
        tri[corner++] = welder.add(p);
        if (corner == 3) state = State::EndLoop;
        break;
      }
      case State::EndLoop:
        if (key != "endloop")
          fail("expected 'endloop' after three vertices (only triangles are supported)");
        state = State::EndFacet;
        break;
      case State::EndFacet:
        if (key != "endfacet") fail("expected 'endfacet'");
        tris.push_back(tri);
        state = State::Facet;
        break;
    }
  }
  if (state != State::Solid && state != State::Facet)
    throw FemError(where(path, lineNo) + "unexpected end of file inside a facet");
  if (tris.empty()) throw FemError(path + ": ASCII STL contains no triangles");
  return SurfaceMesh(welder.take(), std::move(tris), path);
}

}  // namespace

SurfaceMesh::SurfaceMesh(std::vector<Eigen::Vector3d> vertices, std::vector<Triangle> triangles,
                         std::string source)
    : vertices_(std::move(vertices)), source_(std::move(source)) {
  for (size_t i = 0; i < vertices_.size(); ++i)
    if (!vertices_[i].allFinite())
      throw FemError(source_ + ": vertex " + std::to_string(i) + " has a non-finite coordinate");
  const int n = numVertices();
  triangles_.reserve(triangles.size());
  for (size_t t = 0; t < triangles.size(); ++t) {
    const Triangle& tri = triangles[t];
    for (int k = 0; k < 3; ++k)
      if (tri[k] < 0 || tri[k] >= n)
        throw FemError(source_ + ": triangle " + std::to_string(t) + " references vertex " +
                       std::to_string(tri[k]) + " outside [0, " + std::to_string(n) + ")");
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) continue;
    triangles_.push_back(tri);
  }
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> SurfaceMesh::bounds() const {
  if (triangles_.empty()) throw FemError(source_ + ": surface mesh has no triangles");
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const Triangle& t : triangles_)
    for (int k = 0; k < 3; ++k) {
      lo = lo.cwiseMin(vertices_[t[k]]);
      hi = hi.cwiseMax(vertices_[t[k]]);
    }
  return {lo, hi};
}

double SurfaceMesh::area() const {
  double a = 0;
  for (const Triangle& t : triangles_)
    a += 0.5 * (vertices_[t[1]] - vertices_[t[0]]).cross(vertices_[t[2]] - vertices_[t[0]]).norm();
  return a;
}

double SurfaceMesh::signedVolume() const {
  double v = 0;
  for (const Triangle& t : triangles_)
    v += vertices_[t[0]].dot(vertices_[t[1]].cross(vertices_[t[2]]));
  return v / 6.0;
}

int SurfaceMesh::boundaryEdges() const {
  std::map<std::pair<int, int>, int> uses;
  for (const Triangle& t : triangles_)
    for (int k = 0; k < 3; ++k) {
      int a = t[k], b = t[(k + 1) % 3];
      if (a > b) std::swap(a, b);
      ++uses[{a, b}];
    }
  int n = 0;
  for (const auto& e : uses)
    if (e.second == 1) ++n;
  return n;
}

void SurfaceMesh::append(const SurfaceMesh& other) {
  const int off = numVertices();
  vertices_.insert(vertices_.end(), other.vertices_.begin(), other.vertices_.end());
  for (Triangle t : other.triangles_) {
    for (int& i : t) i += off;
    triangles_.push_back(t);
  }
}

SurfaceMesh SurfaceMesh::transformed(double scale, const Eigen::Vector3d& offset) const {
  std::vector<Eigen::Vector3d> v = vertices_;
  for (auto& p : v) p = scale * p + offset;
  return SurfaceMesh(std::move(v), triangles_, source_);
}

SurfaceMesh SurfaceMesh::read(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext == "obj") return readObj(path);
  if (ext == "stl") return readStl(path);
  throw FemError(path + ": unknown surface mesh extension '." + ext + "' (expected .obj or .stl)");
}

SurfaceMesh SurfaceMesh::readObj(const std::string& path) {
  asFemError([&] {
    return util::InputFile::checkedSize(path, util::InputFile::kMaxMeshBytes, "OBJ file");
  });
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FemError(path + ": cannot open file");
  return parseObj(in, path);
}

SurfaceMesh SurfaceMesh::parseObj(std::istream& in, const std::string& source) {
  std::vector<Eigen::Vector3d> verts;
  std::vector<Triangle> tris;
  // Positive indices may in practice refer to vertices defined later in the file, so they are
  // checked at the end against the final vertex count; the line is kept for the message.
  // Such a corner is stored as the placeholder -(p + 2) for pending entry p.
  std::vector<std::pair<long, int>> pending;  // (1-based index, line)
  std::string line;
  int lineNo = 0;
  for (;;) {
    const util::InputFile::Line got = util::InputFile::getLine(in, line);
    if (got == util::InputFile::Line::End) break;
    ++lineNo;
    if (got == util::InputFile::Line::TooLong)
      throw FemError(where(source, lineNo) + "line longer than " +
                     std::to_string(util::InputFile::kMaxLineBytes) + " bytes");
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    const auto w = splitWords(line);
    if (w.empty()) continue;
    if (w[0] == "v") {
      if (w.size() < 4)
        throw FemError(where(source, lineNo) + "vertex needs three coordinates, found " +
                       std::to_string(w.size() - 1));
      Eigen::Vector3d p;
      for (int a = 0; a < 3; ++a)
        if (!parseDouble(w[a + 1], p[a]))
          throw FemError(where(source, lineNo) + "vertex coordinate '" + w[a + 1] +
                         "' is not a number");
      if (!p.allFinite())
        throw FemError(where(source, lineNo) + "vertex has a non-finite coordinate");
      verts.push_back(p);
    } else if (w[0] == "f") {
      if (w.size() < 4)
        throw FemError(where(source, lineNo) + "face needs at least three vertices, found " +
                       std::to_string(w.size() - 1));
      std::vector<int> poly;
      for (size_t k = 1; k < w.size(); ++k) {
        const std::string head = w[k].substr(0, w[k].find('/'));
        long long idx;
        if (!parseLong(head, idx))
          throw FemError(where(source, lineNo) + "face index '" + w[k] + "' is not an integer");
        if (idx == 0) throw FemError(where(source, lineNo) + "face index 0 is invalid (1-based)");
        if (idx < 0) {
          const long abs = static_cast<long>(verts.size()) + idx;
          if (abs < 0)
            throw FemError(where(source, lineNo) + "relative face index " + std::to_string(idx) +
                           " refers before the first vertex (" + std::to_string(verts.size()) +
                           " defined so far)");
          poly.push_back(static_cast<int>(abs));
        } else {
          if (idx > std::numeric_limits<int>::max())
            throw FemError(where(source, lineNo) + "face index " + w[k] + " is too large");
          pending.emplace_back(idx, lineNo);
          poly.push_back(-static_cast<int>(pending.size()) - 1);
        }
      }
      // Fan triangulation of the polygon (exact for convex polygons, the common case).
      for (size_t k = 1; k + 1 < poly.size(); ++k) tris.push_back({poly[0], poly[k], poly[k + 1]});
    }
    // vt, vn, g, o, s, usemtl, mtllib, l, p, ... carry nothing the mesher needs.
  }
  const long n = static_cast<long>(verts.size());
  for (Triangle& t : tris)
    for (int& i : t)
      if (i < -1) {
        const auto& [idx, at] = pending[-i - 2];
        if (idx > n)
          throw FemError(where(source, at) + "face index " + std::to_string(idx) +
                         " exceeds the number of vertices (" + std::to_string(n) + ")");
        i = static_cast<int>(idx - 1);
      }
  if (tris.empty()) throw FemError(source + ": OBJ file contains no faces");
  return SurfaceMesh(std::move(verts), std::move(tris), source);
}

SurfaceMesh SurfaceMesh::readStl(const std::string& path) {
  const std::uint64_t size = asFemError([&] {
    return util::InputFile::checkedSize(path, util::InputFile::kMaxMeshBytes, "STL file");
  });
  if (size == 0) throw FemError(path + ": STL file is empty");
  {
    // Fail before reading the whole file when it is neither ASCII nor a consistent binary STL.
    std::ifstream in(path, std::ios::binary);
    char head[84] = {};
    in.read(head, sizeof head);
    const std::string start(head, static_cast<std::size_t>(in.gcount()));
    const auto first = start.find_first_not_of(" \t\r\n");
    const bool ascii = first != std::string::npos && start.compare(first, 5, "solid") == 0;
    const std::uint64_t count = readU32LE(reinterpret_cast<const unsigned char*>(head + 80));
    if (!ascii && size >= 84 && 84 + 50 * count != size)
      throw FemError(path + ": binary STL declares " + std::to_string(count) + " triangles (" +
                     std::to_string(84 + 50 * count) + " bytes) but the file has " +
                     std::to_string(size) + " bytes (truncated or corrupt)");
  }
  const std::string data = asFemError(
      [&] { return util::InputFile::readAll(path, util::InputFile::kMaxMeshBytes, "STL file"); });
  if (data.empty()) throw FemError(path + ": STL file is empty");
  if (data.size() >= 84) {
    const std::uint64_t count = readU32LE(reinterpret_cast<const unsigned char*>(data.data()) + 80);
    if (84 + 50 * count == data.size()) return parseStlBinary(data, path);
  }
  const auto first = data.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && data.compare(first, 5, "solid") == 0)
    return parseStlAscii(data, path);
  throw FemError(path + ": STL file of " + std::to_string(data.size()) +
                 " bytes is neither ASCII (no 'solid') nor a consistent binary STL");
}

void SurfaceMesh::writeObj(const std::string& path) const {
  asFemError([&] {
    util::AtomicFileWriter file(path);
    std::ostream& out = file.stream();
    out.precision(17);
    out << "# " << source_ << "\n";
    for (const auto& p : vertices_) out << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    for (const auto& t : triangles_)
      out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
    file.commit();
  });
}

void SurfaceMesh::writeStlBinary(const std::string& path) const {
  asFemError([&] {
    util::AtomicFileWriter file(path);
    std::ostream& out = file.stream();
    char header[80] = {};
    std::strncpy(header, "binary STL written by ompl_deform", sizeof header - 1);
    out.write(header, 80);
    writeU32LE(out, static_cast<std::uint32_t>(triangles_.size()));
    for (const auto& t : triangles_) {
      const Eigen::Vector3d a = vertices_[t[0]], b = vertices_[t[1]], c = vertices_[t[2]];
      const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
      for (int k = 0; k < 3; ++k) writeFloatLE(out, static_cast<float>(n[k]));
      for (const Eigen::Vector3d* p : {&a, &b, &c})
        for (int k = 0; k < 3; ++k) writeFloatLE(out, static_cast<float>((*p)[k]));
      out.write("\0\0", 2);
    }
    file.commit();
  });
}

SurfaceMesh SurfaceMesh::icosphere(double radius, int subdivisions, const Eigen::Vector3d& center) {
  if (!(radius > 0) || !std::isfinite(radius))
    throw FemError("icosphere: radius must be finite and positive");
  if (subdivisions < 0 || subdivisions > 8)
    throw FemError("icosphere: subdivisions must lie in [0, 8]");
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0},
                                    {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
                                    {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  for (auto& p : v) p.normalize();
  std::vector<Triangle> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                             {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                             {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                             {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      const int id = static_cast<int>(v.size()) - 1;
      mid.emplace(key, id);
      return id;
    };
    std::vector<Triangle> next;
    next.reserve(4 * f.size());
    for (const auto& t : f) {
      const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      next.push_back({t[0], ab, ca});
      next.push_back({t[1], bc, ab});
      next.push_back({t[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    f = std::move(next);
  }
  for (auto& p : v) p = center + radius * p;
  return SurfaceMesh(std::move(v), std::move(f), "icosphere");
}

SurfaceMesh SurfaceMesh::ellipsoid(const Eigen::Vector3d& radii, int subdivisions,
                                   const Eigen::Vector3d& center) {
  if (!radii.allFinite() || (radii.array() <= 0).any())
    throw FemError("ellipsoid: radii must be finite and positive");
  SurfaceMesh m = icosphere(1.0, subdivisions);
  // A positive diagonal scaling keeps the orientation of every triangle.
  for (auto& p : m.vertices_) p = center + radii.cwiseProduct(p);
  m.source_ = "ellipsoid";
  return m;
}

Eigen::Vector3d SurfaceMesh::closestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                               const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  using Vec3 = Eigen::Vector3d;
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

SurfaceMesh SurfaceMesh::box(const Eigen::Vector3d& size, const Eigen::Vector3d& center) {
  if (!size.allFinite() || (size.array() <= 0).any())
    throw FemError("box: size must be finite and positive");
  std::vector<Eigen::Vector3d> v;
  for (int c = 0; c < 8; ++c)
    v.push_back(center + 0.5 * size.cwiseProduct(Eigen::Vector3d((c & 1) ? 1 : -1, (c & 2) ? 1 : -1,
                                                                 (c & 4) ? 1 : -1)));
  // Corners numbered x + 2y + 4z; each face split into two outward-oriented triangles.
  std::vector<Triangle> f = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                             {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return SurfaceMesh(std::move(v), std::move(f), "box");
}

SurfaceMesh SurfaceMesh::cylinder(double radius, double height, int segments,
                                  const Eigen::Vector3d& center) {
  if (!(radius > 0 && height > 0 && std::isfinite(radius) && std::isfinite(height)) ||
      segments < 3 || !center.allFinite())
    throw FemError("cylinder: radius and height must be finite and positive, segments >= 3");
  std::vector<Eigen::Vector3d> v;
  for (int k = 0; k < segments; ++k) {
    const double a = 2 * M_PI * k / segments;
    for (double z : {-0.5 * height, 0.5 * height})
      v.push_back(center + Eigen::Vector3d(radius * std::cos(a), radius * std::sin(a), z));
  }
  const int bottom = static_cast<int>(v.size()), top = bottom + 1;
  v.push_back(center - Eigen::Vector3d(0, 0, 0.5 * height));
  v.push_back(center + Eigen::Vector3d(0, 0, 0.5 * height));
  std::vector<Triangle> f;
  for (int k = 0; k < segments; ++k) {
    const int b0 = 2 * k, t0 = b0 + 1, b1 = 2 * ((k + 1) % segments), t1 = b1 + 1;
    f.push_back({b0, b1, t1});
    f.push_back({b0, t1, t0});
    f.push_back({bottom, b1, b0});
    f.push_back({top, t0, t1});
  }
  return SurfaceMesh(std::move(v), std::move(f), "cylinder");
}

}  // namespace ompl_deform::fem
