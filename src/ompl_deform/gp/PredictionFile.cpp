#include "ompl_deform/gp/PredictionFile.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <vector>

#include "ompl_deform/dataset/DataSet.h"
#include "ompl_deform/gp/GpError.h"
#include "ompl_deform/util/AtomicFileWriter.h"
#include "ompl_deform/util/CsvLine.h"
#include "ompl_deform/util/InputFile.h"

namespace ompl_deform::gp {
std::string PredictionFile::inputHeader(int dim) {
  return dim == 2 ? "theta_s,theta_e,l" : "theta_s,phi_s,theta_e,phi_e,l";
}

Eigen::MatrixXd PredictionFile::readRows(const std::string& path, int dim, double radius) {
  std::string text;
  try {
    text = util::InputFile::readAll(path, util::InputFile::kMaxDataBytes, "rows file");
  } catch (const std::runtime_error& e) {
    throw GpError(e.what());
  }
  const int d = dim == 2 ? 3 : 5;
  const std::string header = inputHeader(dim);
  std::vector<double> values;
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  bool first = true;
  auto fail = [&](const std::string& what) {
    throw GpError(path + ":" + std::to_string(lineNo) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++lineNo;
    const std::string t = util::CsvLine::trim(line);
    if (t.empty()) continue;
    const std::vector<std::string> fields = util::CsvLine::split(t);
    if (first) {
      first = false;
      const char c = fields[0].empty() ? ' ' : fields[0][0];
      if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.')) {
        std::string names;
        for (size_t j = 0; j < fields.size(); ++j) names += (j ? "," : "") + fields[j];
        if (names != header)
          fail("header '" + names + "' does not name the " + std::to_string(d) +
               " input columns of a dim " + std::to_string(dim) + " model (" + header + ")");
        continue;
      }
    }
    if (static_cast<int>(fields.size()) != d)
      fail("expected " + std::to_string(d) + " columns (" + header + "), found " +
           std::to_string(fields.size()));
    double x[5];
    for (int j = 0; j < d; ++j) {
      const char* p = fields[j].c_str();
      char* end = nullptr;
      errno = 0;
      x[j] = std::strtod(p, &end);
      if (fields[j].empty() || end != p + fields[j].size() || errno == ERANGE)
        fail("column " + std::to_string(j + 1) + " '" + fields[j] + "' is not a number");
      if (!std::isfinite(x[j])) fail("column " + std::to_string(j + 1) + " is NaN or infinite");
    }
    const std::string range = dataset::DataSet::inputRangeError(dim, x, radius);
    if (!range.empty()) fail(range);
    values.insert(values.end(), x, x + d);
  }
  if (values.empty()) throw GpError(path + ": no rows");
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      values.data(), static_cast<Eigen::Index>(values.size() / d), d);
}

void PredictionFile::write(const std::string& path, int dim, const Eigen::MatrixXd& inputs,
                           const Eigen::VectorXd& mean, const Eigen::VectorXd& variance) {
  util::AtomicFileWriter::write(path, [&](std::ostream& out) {
    out.precision(std::numeric_limits<double>::max_digits10);
    out << inputHeader(dim) << ",mean,sd\n";
    for (Eigen::Index i = 0; i < inputs.rows(); ++i) {
      for (Eigen::Index j = 0; j < inputs.cols(); ++j) out << inputs(i, j) << ",";
      out << mean[i] << "," << std::sqrt(variance[i]) << "\n";
    }
  });
}

}  // namespace ompl_deform::gp
