#include "ompl_deform/fem/MaterialFile.h"

#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "ompl_deform/fem/FemError.h"
#include "ompl_deform/fem/LineReader.h"
#include "ompl_deform/util/AtomicFileWriter.h"
#include "ompl_deform/util/IoError.h"

namespace ompl_deform::fem {

namespace {

void writeInterval(std::ostream& out, const char* key, const Eigen::Vector2d& v, const char* unit) {
  if (v.allFinite()) out << key << ": [" << v[0] << ", " << v[1] << "]" << unit << "\n";
}

// Numbers of a value: "x", or "[x, y]" for an \p interval (the rest of the line after the key).
std::vector<double> values(const LineReader& r, const std::string& key, bool interval = false) {
  std::string text;
  for (std::size_t i = 1; i < r.size(); ++i) text += r.token(i) + " ";
  const bool list = !text.empty() && text.front() == '[';
  if (list != interval)
    r.fail(key + (interval ? ": expected [low, high]" : ": expected one number"));
  if (list) {
    const auto close = text.find(']');
    if (close == std::string::npos || text.find_first_not_of(' ', close + 1) != std::string::npos)
      r.fail(key + ": expected [low, high]");
    text = text.substr(1, close - 1);
    for (char& c : text)
      if (c == ',') c = ' ';
  }
  std::istringstream in(text);
  in.imbue(std::locale::classic());
  std::vector<double> out;
  std::string tok;
  while (in >> tok) {
    std::istringstream num(tok);
    num.imbue(std::locale::classic());
    double v;
    if (!(num >> v) || !num.eof() || !std::isfinite(v))
      r.fail(key + ": '" + tok + "' is not a finite number");
    out.push_back(v);
  }
  if (out.size() != (list ? 2u : 1u))
    r.fail(key + (list ? ": expected [low, high]" : ": expected one number"));
  return out;
}

}  // namespace

void MaterialFile::write(const std::string& path, const MaterialEstimate& m) {
  try {
    m.material.validate("material");
    util::AtomicFileWriter file(path);
    std::ostream& out = file.stream();
    out.precision(std::numeric_limits<double>::max_digits10);
    out << "# ompl_deform material: linear elastic, isotropic (docs/estimation.md)\n"
        << "format: ompl_deform-material\nversion: " << kVersion << "\n"
        << "youngs_modulus: " << m.material.youngsModulus << "  # Pa\n";
    writeInterval(out, "youngs_modulus_ci95", m.youngsModulusInterval, "  # Pa, 95 %");
    out << "poisson_ratio: " << m.material.poissonRatio << "\n";
    writeInterval(out, "poisson_ratio_ci95", m.poissonRatioInterval, "  # 95 %");
    out << "density: " << m.material.density << "  # kg/m^3\n";
    file.commit();
  } catch (const util::IoError& e) {
    throw FemError(e.what());
  }
}

MaterialEstimate MaterialFile::read(const std::string& path) {
  {
    LineReader r(path, '#');
    MaterialEstimate m;
    std::map<std::string, int> seen;  // key -> line
    bool format = false;
    while (r.next()) {
      std::string key = r.token(0);
      if (key.size() < 2 || key.back() != ':') r.fail("expected 'key: value', got '" + key + "'");
      key.pop_back();
      if (!seen.emplace(key, r.lineNumber()).second)
        r.fail("key '" + key + "' repeats the one at line " + std::to_string(seen[key]));
      if (key == "format") {
        r.expectTokens(2, 2, "format");
        if (r.token(1) != "ompl_deform-material")
          r.fail("format is '" + r.token(1) + "', expected ompl_deform-material");
        format = true;
        continue;
      }
      if (!format) r.fail("the first key must be 'format: ompl_deform-material'");
      if (key == "version") {
        r.expectTokens(2, 2, "version");
        if (r.toInt(1, "version") != kVersion)
          r.fail("version " + r.token(1) + " is not supported (expected " +
                 std::to_string(kVersion) + ")");
      } else if (key == "youngs_modulus") {
        m.material.youngsModulus = values(r, key)[0];
        if (!(m.material.youngsModulus > 0)) r.fail("youngs_modulus must be > 0");
      } else if (key == "poisson_ratio") {
        m.material.poissonRatio = values(r, key)[0];
        if (!(m.material.poissonRatio >= 0 && m.material.poissonRatio < 0.5))
          r.fail("poisson_ratio must lie in [0, 0.5)");
      } else if (key == "density") {
        m.material.density = values(r, key)[0];
        if (!(m.material.density > 0)) r.fail("density must be > 0");
      } else if (key == "youngs_modulus_ci95" || key == "poisson_ratio_ci95") {
        const auto v = values(r, key, true);
        if (v[0] > v[1]) r.fail(key + ": low is above high");
        (key[0] == 'y' ? m.youngsModulusInterval : m.poissonRatioInterval) << v[0], v[1];
      } else {
        r.fail("unknown key '" + key + "'");
      }
    }
    for (const char* required : {"format", "version", "youngs_modulus", "poisson_ratio", "density"})
      if (!seen.count(required))
        throw FemError(path + ": missing key '" + std::string(required) + "'");
    m.material.validate(path);
    return m;
  }
}

}  // namespace ompl_deform::fem
