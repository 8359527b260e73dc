#include "ompl_deform/dataset/DataSet.h"

#include "ompl_deform/dataset/DataSetError.h"

#include "ompl_deform/util/AtomicFileWriter.h"
#include "ompl_deform/util/Checksum.h"
#include "ompl_deform/util/InputFile.h"
#include "ompl_deform/util/IoError.h"
#include "ompl_deform/util/NumberParser.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace ompl_deform::dataset {
namespace {

const char* const kMagic = "ompl_deform_dataset";

std::vector<std::string> inputNames(int dim) {
  if (dim == 2) return {"theta_s", "theta_e", "l"};
  return {"theta_s", "phi_s", "theta_e", "phi_e", "l"};
}

/* One row in its canonical text form (also the checksummed form). */
void appendRow(std::string& out, std::int64_t id, const double* x, int d, double y) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(id));
  out += buf;
  for (int j = 0; j < d; ++j) {
    std::snprintf(buf, sizeof buf, " %.17g", x[j]);
    out += buf;
  }
  std::snprintf(buf, sizeof buf, " %.17g\n", y);
  out += buf;
}

std::string rowsText(const DataSet& ds) {
  std::string out;
  out.reserve(static_cast<size_t>(ds.size()) * 24 * (ds.inputDim() + 2));
  Eigen::VectorXd x(ds.inputDim());
  for (int i = 0; i < ds.size(); ++i) {
    x = ds.inputs.row(i).transpose();
    appendRow(out, ds.trajectoryIds[i], x.data(), ds.inputDim(), ds.costs[i]);
  }
  return out;
}

std::string fnv1a(const std::string& text) {
  return util::toHex(util::fnv1a64(text.data(), text.size()));
}

std::uint64_t fnv1a64Legacy(const std::string& text) {
  return util::fnv1a64(text.data(), text.size(), util::kLegacyFnvBasis);
}

constexpr int kLegacyVersion = 1;

[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
  std::ostringstream os;
  os << path;
  if (line > 0) os << ":" << line;
  os << ": " << what;
  throw DataSetError(os.str());
}

template <class T>
T field(const nlohmann::json& j, const char* name, const std::string& path) {
  if (!j.contains(name)) fail(path, 2, std::string("header field '") + name + "' is missing");
  // A JSON real read as an integer is a float-to-int cast: undefined beyond the type's range.
  if constexpr (std::is_integral_v<T>)
    if (!j.at(name).is_number_integer())
      fail(path, 2, std::string("header field '") + name + "' must be an integer");
  try {
    return j.at(name).get<T>();
  } catch (const nlohmann::json::exception& e) {
    fail(path, 2, std::string("header field '") + name + "' has the wrong type: " + e.what());
  }
}

/* Why the inputs \p x (named \p names) of a row lie outside the parametrisation, or "": theta
   in [0, 2 pi], phi in [-pi/2, pi/2], 0 <= l <= 2 r (the longest chord). */
std::string rangeError(const std::vector<std::string>& names, const double* x, int d, double r) {
  for (int j = 0; j < d; ++j) {
    const char kind = names[j][0];  // t(heta), p(hi) or l
    const bool ok = kind == 't'   ? (x[j] >= 0 && x[j] <= 2 * M_PI)
                    : kind == 'p' ? std::abs(x[j]) <= M_PI / 2
                                  : (x[j] >= 0 && x[j] <= 2 * r * (1 + 1e-9));
    if (!ok)
      return names[j] + " = " + std::to_string(x[j]) + " is outside " +
             (kind == 't' ? std::string("[0, 2 pi]")
              : kind == 'p'
                  ? std::string("[-pi/2, pi/2]")
                  : "[0, 2 radius] (the longest chord, radius " + std::to_string(r) + " m)");
  }
  return "";
}

std::string countColumns(const std::string& line) {
  std::istringstream ls(line);
  std::string tok;
  int k = 0;
  while (ls >> tok) ++k;
  return std::to_string(k);
}

}  // namespace

std::string DataSet::inputRangeError(int dim, const double* x, double radius) {
  return rangeError(inputNames(dim), x, dim == 2 ? 3 : 5, radius);
}

void DataSet::validate(const std::string& source) const {
  if (info.dim != 2 && info.dim != 3)
    throw DataSetError(source + ": field 'dim' must be 2 or 3, is " + std::to_string(info.dim));
  const int n = size();
  if (inputs.rows() != n || static_cast<int>(trajectoryIds.size()) != n)
    throw DataSetError(source + ": inputs has " + std::to_string(inputs.rows()) + " rows, costs " +
                       std::to_string(n) + ", trajectory ids " +
                       std::to_string(trajectoryIds.size()));
  if (n > 0 && inputs.cols() != inputDim())
    throw DataSetError(source + ": inputs has " + std::to_string(inputs.cols()) + " columns, dim " +
                       std::to_string(info.dim) + " needs " + std::to_string(inputDim()));
  for (int i = 0; i < n; ++i) {
    if (!inputs.row(i).allFinite() || !std::isfinite(costs[i]))
      throw DataSetError(source + ": row " + std::to_string(i) + " holds a NaN or infinite value");
    if (costs[i] < 0)
      throw DataSetError(source + ": row " + std::to_string(i) + " has negative cost " +
                         std::to_string(costs[i]));
  }
}

std::string DataSet::checksum() const { return fnv1a(rowsText(*this)); }

DataSet DataSet::subset(const std::vector<int>& rows) const {
  DataSet s;
  s.info = info;
  s.inputs.resize(static_cast<Eigen::Index>(rows.size()), inputs.cols());
  s.costs.resize(static_cast<Eigen::Index>(rows.size()));
  s.trajectoryIds.resize(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    if (rows[i] < 0 || rows[i] >= size())
      throw DataSetError("DataSet::subset: row " + std::to_string(rows[i]) + " outside [0, " +
                         std::to_string(size()) + ")");
    s.inputs.row(static_cast<Eigen::Index>(i)) = inputs.row(rows[i]);
    s.costs[static_cast<Eigen::Index>(i)] = costs[rows[i]];
    s.trajectoryIds[i] = trajectoryIds[rows[i]];
  }
  return s;
}

nlohmann::json DataSetInfo::toJson() const {
  nlohmann::json j;
  j["object"] = object;
  j["youngs_modulus"] = youngsModulus;
  j["poisson_ratio"] = poissonRatio;
  j["density"] = density;
  j["radius"] = radius;
  j["dim"] = dim;
  j["seed"] = seed;
  j["trajectories_drawn"] = trajectoriesDrawn;
  j["trajectories_discarded"] = trajectoriesDiscarded;
  j["simulation"] = simulation;
  return j;
}

void DataSet::write(const std::string& path) const {
  validate(path);
  const std::string rows = rowsText(*this);
  nlohmann::json h = info.toJson();
  h["input_names"] = inputNames(info.dim);
  h["checksum"] = fnv1a(rows);
  util::rethrowAs<DataSetError>([&] {
    util::AtomicFileWriter::write(path, [&](std::ostream& out) {
      out << kMagic << " " << kFormatVersion << "\n"
          << h.dump() << "\n"
          << "rows " << size() << "\n"
          << rows << "end\n";
    });
  });
}

DataSet DataSet::read(const std::string& path) {
  const std::uint64_t fileSize = util::rethrowAs<DataSetError>([&] {
    return util::InputFile::checkedSize(path, util::InputFile::kMaxDataBytes, "data set");
  });
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, 0, "cannot open data set");
  std::string line;
  int lineNo = 0;
  std::uint64_t consumed = 0;  // bytes read so far
  util::InputFile::Line got = util::InputFile::Line::Ok;
  auto read = [&] {
    got = util::InputFile::getLine(in, line);
    if (got == util::InputFile::Line::TooLong)
      fail(path, lineNo + 1,
           "line longer than " + std::to_string(util::InputFile::kMaxLineBytes) + " bytes");
    if (got == util::InputFile::Line::Ok) consumed += line.size() + 1;
    return got == util::InputFile::Line::Ok;
  };
  auto next = [&](const char* what) {
    if (!read()) fail(path, lineNo + 1, std::string("truncated: missing ") + what);
    ++lineNo;
  };
  next("magic line 'ompl_deform_dataset 2'");
  int version = -1;
  {
    std::istringstream ls(line);
    std::string magic;
    ls >> magic >> version;
    if (magic != kMagic)
      fail(path, 1, "not an ompl_deform data set (expected 'ompl_deform_dataset 2')");
    if (version != kFormatVersion && version != kLegacyVersion)
      fail(path, 1,
           "data-set format version " + std::to_string(version) + ", this build reads " +
               std::to_string(kLegacyVersion) + " and " + std::to_string(kFormatVersion));
  }
  next("JSON header line");
  nlohmann::json h;
  try {
    h = nlohmann::json::parse(line);
  } catch (const nlohmann::json::exception& e) {
    fail(path, 2, std::string("header is not valid JSON: ") + e.what());
  }
  if (!h.is_object()) fail(path, 2, "header is not a JSON object");
  DataSet ds;
  ds.info.object = field<std::string>(h, "object", path);
  ds.info.youngsModulus = field<double>(h, "youngs_modulus", path);
  ds.info.poissonRatio = field<double>(h, "poisson_ratio", path);
  ds.info.density = field<double>(h, "density", path);
  ds.info.radius = field<double>(h, "radius", path);
  ds.info.dim = field<int>(h, "dim", path);
  ds.info.seed = field<std::uint64_t>(h, "seed", path);
  ds.info.trajectoriesDrawn = field<std::uint64_t>(h, "trajectories_drawn", path);
  ds.info.trajectoriesDiscarded = field<std::uint64_t>(h, "trajectories_discarded", path);
  if (h.contains("simulation")) ds.info.simulation = h["simulation"];
  if (ds.info.dim != 2 && ds.info.dim != 3)
    fail(path, 2, "header field 'dim' must be 2 or 3, is " + std::to_string(ds.info.dim));
  if (!(ds.info.radius > 0) || !std::isfinite(ds.info.radius))
    fail(path, 2, "header field 'radius' must be a finite number > 0, is " + h["radius"].dump());
  const auto names = field<std::vector<std::string>>(h, "input_names", path);
  if (names != inputNames(ds.info.dim))
    fail(path, 2, "header field 'input_names' does not match dim " + std::to_string(ds.info.dim));
  const auto expectedSum = field<std::string>(h, "checksum", path);

  next("'rows N' line");
  long long n = -1;
  {
    std::istringstream ls(line);
    std::string key;
    ls >> key >> n;
    if (key != "rows" || n < 0) fail(path, 3, "expected 'rows N', found '" + line + "'");
  }
  const int d = ds.inputDim();
  // A row is at least d + 2 one-digit numbers with their separators: refuse a count the file
  // cannot hold before allocating anything for it.
  if (!util::InputFile::fits(static_cast<std::uint64_t>(n), 2 * (d + 2), fileSize - consumed))
    fail(path, 3,
         "header says " + std::to_string(n) + " rows, but the " +
             std::to_string(fileSize - consumed) + " bytes after it hold at most " +
             std::to_string((fileSize - consumed) / (2 * (d + 2))));
  const std::size_t initial = static_cast<std::size_t>(std::min<long long>(n, 1 << 16));
  std::vector<double> x, y;
  x.reserve(initial * d);
  y.reserve(initial);
  ds.trajectoryIds.reserve(initial);
  std::uint64_t hash = util::kFnv1a64Basis;  // version 2: over the row bytes exactly as written
  for (long long i = 0; i < n; ++i) {
    if (!read())
      fail(path, lineNo + 1,
           "truncated: header says " + std::to_string(n) + " rows, found " + std::to_string(i) +
               " (no 'end' line)");
    ++lineNo;
    if (line == "end")
      fail(path, lineNo,
           "'end' after " + std::to_string(i) + " rows, header says " + std::to_string(n));
    hash = util::fnv1a64(line.data(), line.size(), hash);
    hash = util::fnv1a64("\n", 1, hash);
    using util::NumberParser;
    std::string_view rest(line);
    long long id = 0;
    if (NumberParser::parseInteger(NumberParser::nextToken(rest), id) != NumberParser::Status::Ok)
      fail(path, lineNo, "trajectory id is not an integer");
    double v[16];
    int cols = 0;
    bool unreadable = false;
    while (cols < d + 2 && !unreadable) {
      const std::string_view token = NumberParser::nextToken(rest);
      if (token.empty()) break;
      unreadable = NumberParser::parseDouble(token, v[cols], true) != NumberParser::Status::Ok;
      if (!unreadable) ++cols;
    }
    if (unreadable || cols != d + 1 || !NumberParser::nextToken(rest).empty())
      fail(path, lineNo,
           "expected " + std::to_string(d + 2) + " columns (trajectory_id, " + std::to_string(d) +
               " inputs, cost), found " + countColumns(line) + " (or an unreadable value)");
    for (int j = 0; j <= d; ++j)
      if (!std::isfinite(v[j])) fail(path, lineNo, "row holds a NaN or infinite value");
    if (v[d] < 0) fail(path, lineNo, "negative cost");
    const std::string range = rangeError(names, v, d, ds.info.radius);
    if (!range.empty()) fail(path, lineNo, range);
    ds.trajectoryIds.push_back(id);
    x.insert(x.end(), v, v + d);
    y.push_back(v[d]);
  }
  if (!read() || (line != "end" && line != "end\r"))
    fail(path, lineNo + 1,
         "truncated or malformed: expected 'end' after " + std::to_string(n) + " rows");
  ds.inputs =
      Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          x.data(), static_cast<Eigen::Index>(n), d);
  ds.costs = Eigen::Map<const Eigen::VectorXd>(y.data(), static_cast<Eigen::Index>(n));
  // Version 1 files hashed the reader's own %.17g rendering from a non-standard start value.
  const std::string actual =
      version == kLegacyVersion ? util::toHex(fnv1a64Legacy(rowsText(ds))) : util::toHex(hash);
  if (actual != expectedSum)
    fail(path, 2, "checksum mismatch: header says " + expectedSum + ", rows give " + actual);
  return ds;
}

void DataSet::append(const DataSet& other) {
  if (size() == 0 && info.object.empty()) {
    *this = other;
    return;
  }
  if (other.info.object != info.object || other.info.dim != info.dim)
    throw DataSetError("DataSet::append: cannot append object '" + other.info.object + "' (dim " +
                       std::to_string(other.info.dim) + ") to '" + info.object + "' (dim " +
                       std::to_string(info.dim) + ")");
  const int n = size(), m = other.size();
  Eigen::MatrixXd x(n + m, inputDim());
  if (n) x.topRows(n) = inputs;
  if (m) x.bottomRows(m) = other.inputs;
  Eigen::VectorXd y(n + m);
  y << costs, other.costs;
  inputs = std::move(x);
  costs = std::move(y);
  trajectoryIds.insert(trajectoryIds.end(), other.trajectoryIds.begin(), other.trajectoryIds.end());
  info.trajectoriesDrawn += other.info.trajectoriesDrawn;
  info.trajectoriesDiscarded += other.info.trajectoriesDiscarded;
}

}  // namespace ompl_deform::dataset
