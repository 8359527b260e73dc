#include "ompl_deform/cost/DataSet.h"

#include "ompl_deform/cost/AtomicFile.h"
#include "ompl_deform/cost/Checksum.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace ompl_deform::cost {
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
  const std::uint64_t h = fnv1a64(text.data(), text.size());
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
  std::ostringstream os;
  os << path;
  if (line > 0) os << ":" << line;
  os << ": " << what;
  throw std::runtime_error(os.str());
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

bool parseDouble(const char*& p, double& v) {
  char* end = nullptr;
  errno = 0;
  v = std::strtod(p, &end);
  if (end == p || errno == ERANGE) return false;
  p = end;
  return true;
}

std::string countColumns(const std::string& line) {
  std::istringstream ls(line);
  std::string tok;
  int k = 0;
  while (ls >> tok) ++k;
  return std::to_string(k);
}

}  // namespace

void DataSet::validate(const std::string& source) const {
  if (info.dim != 2 && info.dim != 3)
    throw std::runtime_error(source + ": field 'dim' must be 2 or 3, is " +
                             std::to_string(info.dim));
  const int n = size();
  if (inputs.rows() != n || static_cast<int>(trajectoryIds.size()) != n)
    throw std::runtime_error(source + ": inputs has " + std::to_string(inputs.rows()) +
                             " rows, costs " + std::to_string(n) + ", trajectory ids " +
                             std::to_string(trajectoryIds.size()));
  if (n > 0 && inputs.cols() != inputDim())
    throw std::runtime_error(source + ": inputs has " + std::to_string(inputs.cols()) +
                             " columns, dim " + std::to_string(info.dim) + " needs " +
                             std::to_string(inputDim()));
  for (int i = 0; i < n; ++i) {
    if (!inputs.row(i).allFinite() || !std::isfinite(costs[i]))
      throw std::runtime_error(source + ": row " + std::to_string(i) +
                               " holds a NaN or infinite value");
    if (costs[i] < 0)
      throw std::runtime_error(source + ": row " + std::to_string(i) + " has negative cost " +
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
      throw std::out_of_range("DataSet::subset: row " + std::to_string(rows[i]) + " outside [0, " +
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

void DataSet::save(const std::string& path) const {
  validate(path);
  const std::string rows = rowsText(*this);
  nlohmann::json h = info.toJson();
  h["input_names"] = inputNames(info.dim);
  h["checksum"] = fnv1a(rows);
  writeFileAtomically(path, [&](std::ostream& out) {
    out << kMagic << " " << kFormatVersion << "\n"
        << h.dump() << "\n"
        << "rows " << size() << "\n"
        << rows << "end\n";
  });
}

DataSet DataSet::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, 0, "cannot open data set");
  std::string line;
  int lineNo = 0;
  auto next = [&](const char* what) {
    if (!std::getline(in, line)) fail(path, lineNo + 1, std::string("truncated: missing ") + what);
    ++lineNo;
  };
  next("magic line 'ompl_deform_dataset 1'");
  {
    std::istringstream ls(line);
    std::string magic;
    int version = -1;
    ls >> magic >> version;
    if (magic != kMagic)
      fail(path, 1, "not an ompl_deform data set (expected 'ompl_deform_dataset 1')");
    if (version != kFormatVersion)
      fail(path, 1,
           "data-set format version " + std::to_string(version) + ", this build reads " +
               std::to_string(kFormatVersion));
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
  {
    // A row takes at least two bytes per column: refuse counts the file cannot hold before
    // allocating for them.
    const std::streamoff here = in.tellg();
    in.seekg(0, std::ios::end);
    const std::streamoff left = in.tellg() - here;
    in.seekg(here);
    if (!in || n > left / (2 * (d + 2)))
      fail(path, 3,
           "header says " + std::to_string(n) + " rows, the " + std::to_string(left) +
               " bytes after it hold at most " + std::to_string(left / (2 * (d + 2))));
  }
  ds.inputs.resize(n, d);
  ds.costs.resize(n);
  ds.trajectoryIds.resize(n);
  for (long long i = 0; i < n; ++i) {
    if (!std::getline(in, line))
      fail(path, lineNo + 1,
           "truncated: header says " + std::to_string(n) + " rows, found " + std::to_string(i) +
               " (no 'end' line)");
    ++lineNo;
    if (line == "end")
      fail(path, lineNo,
           "'end' after " + std::to_string(i) + " rows, header says " + std::to_string(n));
    const char* p = line.c_str();
    char* endp = nullptr;
    errno = 0;
    const long long id = std::strtoll(p, &endp, 10);
    if (endp == p || errno == ERANGE) fail(path, lineNo, "trajectory id is not an integer");
    p = endp;
    double v[16];
    int cols = 0;
    double x;
    while (cols < d + 2 && parseDouble(p, x)) v[cols++] = x;
    while (*p == ' ' || *p == '\t' || *p == '\r') ++p;
    if (cols != d + 1 || *p != '\0')
      fail(path, lineNo,
           "expected " + std::to_string(d + 2) + " columns (trajectory_id, " + std::to_string(d) +
               " inputs, cost), found " + countColumns(line) + " (or an unreadable value)");
    for (int j = 0; j <= d; ++j)
      if (!std::isfinite(v[j])) fail(path, lineNo, "row holds a NaN or infinite value");
    if (v[d] < 0) fail(path, lineNo, "negative cost");
    ds.trajectoryIds[i] = id;
    for (int j = 0; j < d; ++j) ds.inputs(i, j) = v[j];
    ds.costs[i] = v[d];
  }
  if (!std::getline(in, line) || (line != "end" && line != "end\r"))
    fail(path, lineNo + 1,
         "truncated or malformed: expected 'end' after " + std::to_string(n) + " rows");
  const std::string actual = ds.checksum();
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
    throw std::runtime_error("DataSet::append: cannot append object '" + other.info.object +
                             "' (dim " + std::to_string(other.info.dim) + ") to '" + info.object +
                             "' (dim " + std::to_string(info.dim) + ")");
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

}  // namespace ompl_deform::cost
