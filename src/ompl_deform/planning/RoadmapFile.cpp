#include "ompl_deform/planning/RoadmapFile.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "ompl_deform/planning/PlanningError.h"
#include "ompl_deform/util/AtomicFileWriter.h"
#include "ompl_deform/util/Checksum.h"
#include "ompl_deform/util/InputFile.h"
#include "ompl_deform/util/IoError.h"
#include "ompl_deform/util/NumberParser.h"

namespace ompl_deform::planning {

namespace {

void putReal(std::string& out, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, " %a", x);
  out += buf;
}

/** Tokenised line with the file name and line number for errors. */
class LineParser {
 public:
  LineParser(const std::string& file, std::size_t lineNo, const std::string& line)
      : file_(file), lineNo_(lineNo), in_(line) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw PlanningError(file_ + ":" + std::to_string(lineNo_) + ": " + what);
  }
  std::string word(const char* what) {
    std::string w;
    if (!(in_ >> w)) fail(std::string("missing ") + what);
    return w;
  }
  void expect(const char* keyword) {
    const std::string w = word(keyword);
    if (w != keyword) fail(std::string("expected '") + keyword + "', got '" + w + "'");
  }
  std::size_t count(const char* what) {
    const std::string w = word(what);
    unsigned long long v = 0;
    if (util::NumberParser::parseUnsigned(w, v) != util::NumberParser::Status::Ok)
      fail(std::string("bad ") + what + " '" + w + "'");
    return static_cast<std::size_t>(v);
  }
  double real(const char* what) {
    const std::string w = word(what);
    double v = 0;  // written with %a: hexadecimal, and inf or nan
    if (util::NumberParser::parseDouble(w, v, true, true) != util::NumberParser::Status::Ok)
      fail(std::string("bad ") + what + " '" + w + "'");
    return v;
  }
  std::string rest() {
    std::string r;
    std::getline(in_ >> std::ws, r);
    return r;
  }
  void end() {
    std::string w;
    if (in_ >> w) fail("unexpected '" + w + "' at the end of the line");
  }

 private:
  const std::string& file_;
  std::size_t lineNo_;
  std::istringstream in_;
};

}  // namespace

void RoadmapFile::write(const std::string& path) const {
  std::string body;
  body.reserve(64 * (vertices.size() + edges.size()) + 256);
  body += std::string(formatName) + " " + std::to_string(formatVersion) + "\n";
  body += "space " + std::to_string(dimension) + " " + std::to_string(realsPerState) + " " +
          spaceName + "\n";
  body += std::string("costs ") + (deformationCosts ? "deformation" : "generic") + "\n";
  body += "objects " + std::to_string(objects.size()) + "\n";
  for (const auto& o : objects) {
    if (o.pose.size() != 12)
      throw PlanningError(path + ": object '" + o.name + "' needs 12 pose reals, has " +
                          std::to_string(o.pose.size()));
    if (o.name.empty() || o.name.find('\n') != std::string::npos)
      throw PlanningError(path + ": object names must be non-empty single lines");
    body += "o";
    putReal(body, o.radius);
    body += " " + std::to_string(o.dimension);
    for (double x : o.pose) putReal(body, x);
    body += " " + o.name + "\n";
  }
  body += "vertices " + std::to_string(vertices.size()) + "\n";
  body += "edges " + std::to_string(edges.size()) + "\n";
  for (const auto& v : vertices) {
    if (v.size() != realsPerState)
      throw PlanningError(path + ": vertex with " + std::to_string(v.size()) + " reals, expected " +
                          std::to_string(realsPerState));
    body += "v";
    for (double x : v) putReal(body, x);
    body += "\n";
  }
  for (const auto& e : edges) {
    body += "e " + std::to_string(e.u) + " " + std::to_string(e.v);
    putReal(body, e.travel);
    putReal(body, e.mean);
    putReal(body, e.stddev);
    putReal(body, e.travelReverse);
    putReal(body, e.meanReverse);
    putReal(body, e.stddevReverse);
    body += "\n";
  }
  body += "checksum " + util::toHex(util::fnv1a64(body.data(), body.size())) + "\n";
  util::AtomicFileWriter::write(path,
                                [&](std::ostream& out) { out.write(body.data(), body.size()); });
}

RoadmapFile RoadmapFile::read(const std::string& path) {
  std::uint64_t fileSize = 0;
  std::string text;
  try {
    fileSize = util::InputFile::checkedSize(path, maxBytes, "roadmap file");
    // The first line decides whether this is a roadmap at all before the rest is read.
    std::ifstream in(path, std::ios::binary);
    if (!in) throw PlanningError(path + ": cannot open roadmap file");
    std::string first;
    if (util::InputFile::getLine(in, first, 256) == util::InputFile::Line::TooLong ||
        first.rfind(std::string(formatName) + " ", 0) != 0)
      throw PlanningError(path + ":1: not a roadmap file (expected '" + formatName + " " +
                          std::to_string(formatVersion) + "')");
    text = util::InputFile::readAll(path, maxBytes, "roadmap file");
  } catch (const util::IoError& e) {
    throw PlanningError(e.what());
  }
  if (text.empty()) throw PlanningError(path + ": empty roadmap file");

  // The last line must be the checksum of everything before it.
  if (text.back() != '\n')
    throw PlanningError(path + ": truncated roadmap file (no final newline)");
  const std::size_t lastStart = text.rfind('\n', text.size() - 2);
  const std::size_t bodyEnd = lastStart == std::string::npos ? 0 : lastStart + 1;
  const std::string last = text.substr(bodyEnd, text.size() - 1 - bodyEnd);
  if (last.rfind("checksum ", 0) != 0)
    throw PlanningError(path + ": truncated roadmap file (no checksum line at the end)");
  // Version 2 files were hashed from the legacy start value: the version decides.
  const bool legacy =
      text.compare(0, std::strlen(formatName) + 3, std::string(formatName) + " 2\n") == 0;
  const std::string expected = util::toHex(
      util::fnv1a64(text.data(), bodyEnd, legacy ? util::kLegacyFnvBasis : util::kFnv1a64Basis));
  if (last.substr(9) != expected)
    throw PlanningError(path + ": corrupt roadmap file (checksum " + last.substr(9) +
                        ", contents give " + expected + ")");

  RoadmapFile f;
  std::istringstream lines(text.substr(0, bodyEnd));
  std::string line;
  std::size_t lineNo = 0;
  auto next = [&](const char* what) {
    if (!std::getline(lines, line))
      throw PlanningError(path + ": truncated roadmap file (missing " + what + ")");
    return LineParser(path, ++lineNo, line);
  };
  {
    LineParser p = next("header");
    const std::string format = p.word("format name");
    if (format != formatName)
      p.fail("not a roadmap file (format '" + format + "', expected '" + formatName + "')");
    const std::size_t version = p.count("version");
    if (version == 1)
      p.fail(
          "unsupported roadmap format version 1 (deformation costs of one direction per edge; "
          "this build reads version " +
          std::to_string(formatVersion) + " with both directions: rebuild the roadmap)");
    if (version != static_cast<std::size_t>(formatVersion) && version != 2)
      p.fail("unsupported roadmap format version " + std::to_string(version) +
             " (this build reads 2 and " + std::to_string(formatVersion) + ")");
    p.end();
  }
  {
    LineParser p = next("space line");
    p.expect("space");
    f.dimension = static_cast<unsigned>(p.count("dimension"));
    f.realsPerState = p.count("reals per state");
    if (!util::InputFile::fits(f.realsPerState, 2, fileSize))
      p.fail("reals per state " + std::to_string(f.realsPerState) + " exceed the file size");
    f.spaceName = p.rest();
  }
  {
    LineParser p = next("costs line");
    p.expect("costs");
    const std::string kind = p.word("cost kind");
    if (kind != "deformation" && kind != "generic")
      p.fail("cost kind must be 'deformation' or 'generic', got '" + kind + "'");
    f.deformationCosts = kind == "deformation";
    p.end();
  }
  {
    LineParser p = next("object count");
    p.expect("objects");
    const std::size_t k = p.count("object count");
    p.end();
    if (!util::InputFile::fits(k, 30, fileSize))
      p.fail("object count " + std::to_string(k) + " exceeds what the file can hold");
    for (std::size_t i = 0; i < k; ++i) {
      LineParser q = next("object lines");
      q.expect("o");
      Object o;
      o.radius = q.real("object radius");
      o.dimension = static_cast<int>(q.count("object dimension"));
      o.pose.resize(12);
      for (double& x : o.pose) x = q.real("object pose value");
      o.name = q.rest();
      if (o.name.empty()) q.fail("missing object name");
      f.objects.push_back(std::move(o));
    }
  }
  std::size_t n = 0, m = 0;
  {
    LineParser p = next("vertex count");
    p.expect("vertices");
    n = p.count("vertex count");
    p.end();
  }
  {
    LineParser p = next("edge count");
    p.expect("edges");
    m = p.count("edge count");
    p.end();
    // Refuse counts the file cannot hold before reserving for them: a vertex line is at least
    // 2 + 2 * reals bytes, an edge line at least 18.
    if (!util::InputFile::fits(n, 2 + 2 * f.realsPerState, fileSize) ||
        !util::InputFile::fits(m, 18, fileSize))
      p.fail("vertex count " + std::to_string(n) + " or edge count " + std::to_string(m) +
             " exceeds what the " + std::to_string(fileSize) + "-byte file can hold");
  }
  // Counts come from the file: grow with the lines actually read, not reserve what they claim.
  f.vertices.reserve(std::min<std::size_t>(n, 1 << 16));
  for (std::size_t i = 0; i < n; ++i) {
    LineParser p = next("vertex lines");
    p.expect("v");
    std::vector<double> v;
    for (std::size_t j = 0; j < f.realsPerState; ++j) v.push_back(p.real("state value"));
    p.end();
    f.vertices.push_back(std::move(v));
  }
  f.edges.reserve(std::min<std::size_t>(m, 1 << 16));
  for (std::size_t i = 0; i < m; ++i) {
    LineParser p = next("edge lines");
    p.expect("e");
    Edge e;
    e.u = p.count("vertex index");
    e.v = p.count("vertex index");
    if (e.u >= n || e.v >= n || e.u == e.v)
      p.fail("edge " + std::to_string(e.u) + " - " + std::to_string(e.v) +
             " is not between two of " + std::to_string(n) + " vertices");
    e.travel = p.real("travel cost");
    e.mean = p.real("deformation mean");
    e.stddev = p.real("deformation stddev");
    e.travelReverse = p.real("reverse travel cost");
    e.meanReverse = p.real("reverse deformation mean");
    e.stddevReverse = p.real("reverse deformation stddev");
    p.end();
    f.edges.push_back(e);
  }
  if (std::getline(lines, line))
    throw PlanningError(path + ":" + std::to_string(lineNo + 1) +
                        ": more lines than the header's vertex and edge counts");
  return f;
}

}  // namespace ompl_deform::planning
