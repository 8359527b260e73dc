#include "ompl_deform/gp/TrajectoryFeatures.h"

#include <cmath>

#include "ompl_deform/gp/GpError.h"

namespace ompl_deform::gp {

void TrajectoryFeatures::embedRow(const double* raw, int dim, double* out) {
  if (dim == 2) {
    out[0] = std::cos(raw[0]);
    out[1] = std::sin(raw[0]);
    out[2] = std::cos(raw[1]);
    out[3] = std::sin(raw[1]);
    out[4] = raw[2];
    return;
  }
  for (int k = 0; k < 2; ++k) {
    const double th = raw[2 * k], ph = raw[2 * k + 1];
    out[3 * k] = std::cos(ph) * std::cos(th);
    out[3 * k + 1] = std::cos(ph) * std::sin(th);
    out[3 * k + 2] = std::sin(ph);
  }
  out[6] = raw[4];
}

Eigen::MatrixXd TrajectoryFeatures::embed(const Eigen::MatrixXd& raw, int dim) {
  if (dim != 2 && dim != 3) throw GpError("TrajectoryFeatures: dim must be 2 or 3");
  if (raw.cols() != inputDim(dim))
    throw GpError("TrajectoryFeatures: dim " + std::to_string(dim) + " needs " +
                  std::to_string(inputDim(dim)) + " input columns, got " +
                  std::to_string(raw.cols()));
  const int n = static_cast<int>(raw.rows()), f = featureDim(dim);
  Eigen::MatrixXd out(n, f);
  double in[5], o[7];
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < raw.cols(); ++j) in[j] = raw(i, j);
    embedRow(in, dim, o);
    for (int j = 0; j < f; ++j) out(i, j) = o[j];
  }
  return out;
}

}  // namespace ompl_deform::gp
