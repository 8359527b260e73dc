#include "ompl_deform/estimation/PointCloudFile.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "ompl_deform/estimation/EstimationError.h"
#include "ompl_deform/util/AtomicFileWriter.h"
#include "ompl_deform/util/InputFile.h"
#include "ompl_deform/util/IoError.h"

namespace ompl_deform::estimation {

namespace {

constexpr long long kMaxPoints = 200000000;

// A scalar property: its byte size, whether it is floating point / signed, and its role.
struct Field {
  std::string name;
  int size = 4;
  char kind = 'F';  // F float, I signed, U unsigned
  int axis = -1;    // 0, 1, 2 for x, y, z
};

bool plyType(const std::string& t, Field& f) {
  static const struct {
    const char* name;
    int size;
    char kind;
  } types[] = {{"char", 1, 'I'},  {"int8", 1, 'I'},    {"uchar", 1, 'U'},  {"uint8", 1, 'U'},
               {"short", 2, 'I'}, {"int16", 2, 'I'},   {"ushort", 2, 'U'}, {"uint16", 2, 'U'},
               {"int", 4, 'I'},   {"int32", 4, 'I'},   {"uint", 4, 'U'},   {"uint32", 4, 'U'},
               {"float", 4, 'F'}, {"float32", 4, 'F'}, {"double", 8, 'F'}, {"float64", 8, 'F'}};
  for (const auto& x : types)
    if (t == x.name) {
      f.size = x.size;
      f.kind = x.kind;
      return true;
    }
  return false;
}

double decode(const unsigned char* p, const Field& f, bool bigEndian) {
  unsigned char b[8];
  std::memcpy(b, p, f.size);
  if (bigEndian) std::reverse(b, b + f.size);
  if (f.kind == 'F') {
    if (f.size == 4) {
      float v;
      std::memcpy(&v, b, 4);
      return v;
    }
    double v;
    std::memcpy(&v, b, 8);
    return v;
  }
  long long v = 0;
  if (f.kind == 'U') {
    unsigned long long u = 0;
    std::memcpy(&u, b, f.size);
    return static_cast<double>(u);
  }
  std::memcpy(&v, b, f.size);
  const int shift = 64 - 8 * f.size;  // sign-extend
  return static_cast<double>(shift ? (v << shift) >> shift : v);
}

class Parser {
 public:
  explicit Parser(const std::string& path) : path_(path) {
    try {
      data_ = util::InputFile::readAll(path, util::InputFile::kMaxMeshBytes, "point cloud");
    } catch (const util::IoError& e) {
      throw EstimationError(e.what());
    }
  }
  [[noreturn]] void fail(const std::string& m) const {
    throw EstimationError(path_ + ":" + std::to_string(line_) + ": " + m);
  }
  // Next header line split into tokens; false at end of data.
  bool nextLine(std::vector<std::string>& tokens) {
    tokens.clear();
    if (pos_ >= data_.size()) return false;
    const size_t end = data_.find('\n', pos_);
    std::string text =
        data_.substr(pos_, end == std::string::npos ? std::string::npos : end - pos_);
    pos_ = end == std::string::npos ? data_.size() : end + 1;
    ++line_;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    std::istringstream ss(text);
    for (std::string t; ss >> t;) tokens.push_back(t);
    return true;
  }
  long long count(const std::string& t, const std::string& what) const {
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(t.c_str(), &end, 10);
    if (errno || *end || v < 0 || v > kMaxPoints) fail(what + " '" + t + "' is not a valid count");
    return v;
  }
  // A number, "nan" and "inf" included (rejected later as a non-finite point).
  double number(const std::string& t, const std::string& what) const {
    std::istringstream s(t);
    s.imbue(std::locale::classic());
    double v;
    if (s >> v && s.eof()) return v;
    std::string lower = t;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (lower == "nan" || lower == "-nan" || lower == "+nan") return NAN;
    if (lower == "inf" || lower == "+inf" || lower == "infinity") return INFINITY;
    if (lower == "-inf" || lower == "-infinity") return -INFINITY;
    fail(what + " '" + t + "' is not a number");
  }
  // Binary records of the given fields after the header.
  std::vector<Eigen::Vector3d> binary(const std::vector<Field>& fields, long long n,
                                      bool bigEndian) const {
    int stride = 0;
    for (const Field& f : fields) stride += f.size;
    if (static_cast<long long>(data_.size() - pos_) < n * stride)
      throw EstimationError(path_ + ": binary data holds " +
                            std::to_string((data_.size() - pos_) / std::max(stride, 1)) +
                            " points, the header declares " + std::to_string(n));
    std::vector<Eigen::Vector3d> out(static_cast<size_t>(n));
    const auto* p = reinterpret_cast<const unsigned char*>(data_.data() + pos_);
    for (long long k = 0; k < n; ++k) {
      for (const Field& f : fields) {
        if (f.axis >= 0) out[k][f.axis] = decode(p, f, bigEndian);
        p += f.size;
      }
      if (!out[k].allFinite())
        throw EstimationError(path_ + ": point " + std::to_string(k + 1) + " is not finite");
    }
    return out;
  }
  // ASCII records: one point per line, the tokens in field order.
  std::vector<Eigen::Vector3d> ascii(const std::vector<Field>& fields, long long n) {
    std::vector<Eigen::Vector3d> out;
    std::vector<std::string> tok;
    while (static_cast<long long>(out.size()) < n) {
      if (!nextLine(tok))
        fail("unexpected end of file after " + std::to_string(out.size()) + " of " +
             std::to_string(n) + " points");
      if (tok.empty()) continue;
      if (tok.size() < fields.size())
        fail("expected " + std::to_string(fields.size()) + " values, got " +
             std::to_string(tok.size()));
      Eigen::Vector3d p;
      for (size_t i = 0; i < fields.size(); ++i)
        if (fields[i].axis >= 0) p[fields[i].axis] = number(tok[i], fields[i].name);
      if (!p.allFinite()) fail("point " + std::to_string(out.size() + 1) + " is not finite");
      out.push_back(p);
    }
    return out;
  }

 private:
  std::string path_, data_;
  size_t pos_ = 0;
  int line_ = 0;
};

void finish(const std::string& path, const std::vector<Eigen::Vector3d>& points) {
  if (points.empty()) throw EstimationError(path + ": the point cloud has no points");
}

void checkAxes(Parser& p, const std::vector<Field>& fields) {
  for (int a = 0; a < 3; ++a)
    if (std::none_of(fields.begin(), fields.end(), [&](const Field& f) { return f.axis == a; }))
      p.fail(std::string("no '") + "xyz"[a] + "' property");
}

int axisOf(const std::string& name) {
  return name == "x" ? 0 : name == "y" ? 1 : name == "z" ? 2 : -1;
}

}  // namespace

std::vector<Eigen::Vector3d> PointCloudFile::read(const std::string& path) {
  std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == ".ply") return readPly(path);
  if (ext == ".pcd") return readPcd(path);
  throw EstimationError(path + ": unknown point-cloud extension (expected .ply or .pcd)");
}

std::vector<Eigen::Vector3d> PointCloudFile::readPly(const std::string& path) {
  return asEstimationError([&] {
    Parser p(path);
    std::vector<std::string> t;
    if (!p.nextLine(t) || t.size() != 1 || t[0] != "ply") p.fail("not a PLY file (no 'ply' line)");
    std::string format;
    long long n = -1;
    bool inVertex = false, seenElement = false;
    std::vector<Field> fields;
    while (true) {
      if (!p.nextLine(t)) p.fail("unexpected end of file in the header (no end_header)");
      if (t.empty() || t[0] == "comment" || t[0] == "obj_info") continue;
      if (t[0] == "end_header") break;
      if (t[0] == "format") {
        if (t.size() != 3) p.fail("expected 'format <type> 1.0'");
        format = t[1];
        if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
          p.fail("unknown format '" + format + "'");
      } else if (t[0] == "element") {
        if (t.size() != 3) p.fail("expected 'element <name> <count>'");
        if (!seenElement && t[1] != "vertex") p.fail("the first element must be 'vertex'");
        inVertex = t[1] == "vertex";
        if (inVertex) n = p.count(t[2], "vertex count");
        seenElement = true;
      } else if (t[0] == "property") {
        if (!inVertex) continue;  // properties of later elements are not read
        if (t.size() >= 2 && t[1] == "list") p.fail("list property in the vertex element");
        Field f;
        if (t.size() != 3 || !plyType(t[1], f)) p.fail("expected 'property <scalar type> <name>'");
        f.name = t[2];
        f.axis = axisOf(f.name);
        fields.push_back(f);
      } else {
        p.fail("unknown header keyword '" + t[0] + "'");
      }
    }
    if (format.empty()) p.fail("no format line");
    if (n < 0) p.fail("no vertex element");
    checkAxes(p, fields);
    const auto points =
        format == "ascii" ? p.ascii(fields, n) : p.binary(fields, n, format == "binary_big_endian");
    finish(path, points);
    return points;
  });
}

std::vector<Eigen::Vector3d> PointCloudFile::readPcd(const std::string& path) {
  return asEstimationError([&] {
    Parser p(path);
    std::vector<std::string> t, names, sizes, types, counts;
    long long n = -1;
    std::string data;
    while (data.empty()) {
      if (!p.nextLine(t)) p.fail("unexpected end of file in the header (no DATA line)");
      if (t.empty() || t[0][0] == '#') continue;
      const std::string key = t[0];
      const std::vector<std::string> rest(t.begin() + 1, t.end());
      if (key == "FIELDS")
        names = rest;
      else if (key == "SIZE")
        sizes = rest;
      else if (key == "TYPE")
        types = rest;
      else if (key == "COUNT")
        counts = rest;
      else if (key == "POINTS" && rest.size() == 1)
        n = p.count(rest[0], "POINTS");
      else if (key == "DATA" && rest.size() == 1)
        data = rest[0];
      else if (key != "VERSION" && key != "WIDTH" && key != "HEIGHT" && key != "VIEWPOINT")
        p.fail("unknown or malformed header line '" + key + "'");
    }
    if (names.empty()) p.fail("no FIELDS line before DATA");
    if (n < 0) p.fail("no POINTS line before DATA");
    if (sizes.size() != names.size() || types.size() != names.size())
      p.fail("FIELDS, SIZE and TYPE must list the same number of entries");
    if (!counts.empty() && counts.size() != names.size())
      p.fail("COUNT must list as many entries as FIELDS");
    std::vector<Field> fields;
    for (size_t i = 0; i < names.size(); ++i) {
      Field f;
      f.name = names[i];
      f.axis = axisOf(f.name);
      f.kind = types[i].size() == 1 ? types[i][0] : '?';
      f.size = static_cast<int>(p.count(sizes[i], "SIZE"));
      const bool ok = (f.kind == 'F' && (f.size == 4 || f.size == 8)) ||
                      ((f.kind == 'I' || f.kind == 'U') &&
                       (f.size == 1 || f.size == 2 || f.size == 4 || f.size == 8));
      if (!ok) p.fail("field '" + f.name + "': unsupported TYPE/SIZE " + types[i] + "/" + sizes[i]);
      if (!counts.empty() && counts[i] != "1") p.fail("field '" + f.name + "': COUNT must be 1");
      fields.push_back(f);
    }
    checkAxes(p, fields);
    std::vector<Eigen::Vector3d> points;
    if (data == "ascii")
      points = p.ascii(fields, n);
    else if (data == "binary")
      points = p.binary(fields, n, false);
    else
      p.fail("DATA " + data + " is not supported (expected ascii or binary)");
    finish(path, points);
    return points;
  });
}

void PointCloudFile::writePly(const std::string& path, const std::vector<Eigen::Vector3d>& points) {
  asEstimationError([&] {
    util::AtomicFileWriter file(path);
    std::ostream& out = file.stream();
    out.precision(std::numeric_limits<double>::max_digits10);
    out << "ply\nformat ascii 1.0\ncomment ompl_deform point cloud\nelement vertex "
        << points.size() << "\nproperty double x\nproperty double y\nproperty double z\n"
        << "end_header\n";
    for (const auto& p : points) out << p.x() << " " << p.y() << " " << p.z() << "\n";
    file.commit();
  });
}

}  // namespace ompl_deform::estimation
