#include "ompl_deform/estimation/SamplesFile.h"

#include <limits>

#include "ompl_deform/estimation/EstimationError.h"
#include "ompl_deform/fem/LineReader.h"
#include "ompl_deform/util/AtomicFileWriter.h"

namespace ompl_deform::estimation {

namespace {

constexpr long long kMaxCount = 100000000;

void keyword(fem::LineReader& r, const std::string& key, std::size_t values) {
  r.require("'" + key + "'");
  if (r.token(0) != key) r.fail("expected '" + key + "', got '" + r.token(0) + "'");
  r.expectTokens(values + 1, values + 1, key);
}

Eigen::Vector3d vector3(const fem::LineReader& r, std::size_t first, const std::string& what) {
  return Eigen::Vector3d(r.toDouble(first, what + " x"), r.toDouble(first + 1, what + " y"),
                         r.toDouble(first + 2, what + " z"));
}

}  // namespace

void SamplesFile::write(const std::string& path, const std::vector<Sample>& samples) {
  asEstimationError([&] {
    util::AtomicFileWriter file(path);
    std::ostream& out = file.stream();
    out.precision(std::numeric_limits<double>::max_digits10);
    out << "ompl_deform-samples " << kVersion << "\n"
        << "# probing samples (docs/estimation.md): SI units, rest-mesh frame\n"
        << "samples " << samples.size() << "\n";
    for (const Sample& s : samples) {
      out << "sample\nforce " << s.force.x() << " " << s.force.y() << " " << s.force.z() << "\n"
          << "contact " << s.contact.x() << " " << s.contact.y() << " " << s.contact.z() << "\n"
          << "points " << s.points.size() << "\n";
      for (const auto& p : s.points) out << p.x() << " " << p.y() << " " << p.z() << "\n";
    }
    file.commit();
  });
}

std::vector<Sample> SamplesFile::read(const std::string& path) {
  return asEstimationError([&] {
    fem::LineReader r(path, '#');
    r.require("the header 'ompl_deform-samples " + std::to_string(kVersion) + "'");
    if (r.token(0) != "ompl_deform-samples" || r.size() != 2)
      r.fail("expected the header 'ompl_deform-samples " + std::to_string(kVersion) + "'");
    if (r.toInt(1, "version") != kVersion)
      r.fail("version " + r.token(1) + " is not supported (expected " + std::to_string(kVersion) +
             ")");
    keyword(r, "samples", 1);
    const long long count = r.toInt(1, "sample count", 1, kMaxCount);
    const int countLine = r.lineNumber();
    std::vector<Sample> out;
    while (r.next()) {
      if (r.token(0) != "sample") r.fail("expected 'sample', got '" + r.token(0) + "'");
      r.expectTokens(1, 1, "sample");
      if (static_cast<long long>(out.size()) == count)
        r.fail("more samples than the " + std::to_string(count) + " declared at line " +
               std::to_string(countLine));
      Sample s;
      s.name = r.where() + " (sample " + std::to_string(out.size() + 1) + ")";
      keyword(r, "force", 3);
      s.force = vector3(r, 1, "force");
      keyword(r, "contact", 3);
      s.contact = vector3(r, 1, "contact");
      keyword(r, "points", 1);
      const long long n = r.toInt(1, "point count", 0, kMaxCount);
      s.points.reserve(static_cast<std::size_t>(std::min<long long>(n, 1 << 20)));
      for (long long i = 0; i < n; ++i) {
        r.require("point " + std::to_string(i + 1) + " of " + std::to_string(n) + " of " + s.name);
        if (r.size() != 3 || r.token(0) == "sample")
          r.fail("expected point " + std::to_string(i + 1) + " of " + std::to_string(n) + " of " +
                 s.name + " as 'x y z'");
        s.points.push_back(vector3(r, 0, "point"));
      }
      out.push_back(std::move(s));
    }
    if (static_cast<long long>(out.size()) != count)
      throw EstimationError(r.where() + ": the file holds " + std::to_string(out.size()) +
                            " samples but line " + std::to_string(countLine) + " declares " +
                            std::to_string(count));
    return out;
  });
}

}  // namespace ompl_deform::estimation
