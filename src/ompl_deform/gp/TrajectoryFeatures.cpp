#include "ompl_deform/gp/TrajectoryFeatures.h"

#include <cmath>

#include "ompl_deform/gp/GpError.h"

namespace ompl_deform::gp {

void TrajectoryFeatures::embedRow(const double* raw, int dim, double* out, FeatureKind kind,
                                  double radius) {
  const int d = dim == 2 ? 2 : 3;
  if (dim == 2) {
    out[0] = std::cos(raw[0]);
    out[1] = std::sin(raw[0]);
    out[2] = std::cos(raw[1]);
    out[3] = std::sin(raw[1]);
  } else {
    for (int k = 0; k < 2; ++k) {
      const double th = raw[2 * k], ph = raw[2 * k + 1];
      out[3 * k] = std::cos(ph) * std::cos(th);
      out[3 * k + 1] = std::cos(ph) * std::sin(th);
      out[3 * k + 2] = std::sin(ph);
    }
  }
  const double l = raw[dim == 2 ? 2 : 4];
  out[2 * d] = l;
  if (kind == FeatureKind::Endpoints) return;
  double h2 = 0;
  for (int k = 0; k < d; ++k) {
    const double s = out[k], e = out[d + k];
    out[k] = 0.5 * (s + e);
    out[d + k] = 0.5 * (e - s);
    h2 += out[d + k] * out[d + k];
  }
  out[2 * d] = l - radius * std::sqrt(h2);
}

Eigen::MatrixXd TrajectoryFeatures::embed(const Eigen::MatrixXd& raw, int dim, FeatureKind kind,
                                          double radius) {
  if (dim != 2 && dim != 3) throw GpError("TrajectoryFeatures: dim must be 2 or 3");
  if (raw.cols() != inputDim(dim))
    throw GpError("TrajectoryFeatures: dim " + std::to_string(dim) + " needs " +
                  std::to_string(inputDim(dim)) + " input columns, got " +
                  std::to_string(raw.cols()));
  if (kind == FeatureKind::Chord && !(radius > 0 && std::isfinite(radius)))
    throw GpError("TrajectoryFeatures: the chord embedding needs a radius > 0");
  const int n = static_cast<int>(raw.rows()), f = featureDim(dim);
  Eigen::MatrixXd out(n, f);
  double in[5], o[7];
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < raw.cols(); ++j) in[j] = raw(i, j);
    embedRow(in, dim, o, kind, radius);
    for (int j = 0; j < f; ++j) out(i, j) = o[j];
  }
  return out;
}

std::string TrajectoryFeatures::toString(FeatureKind kind) {
  return kind == FeatureKind::Chord ? "chord" : "endpoints";
}

FeatureKind TrajectoryFeatures::kindFromString(const std::string& name) {
  if (name == "endpoints") return FeatureKind::Endpoints;
  if (name == "chord") return FeatureKind::Chord;
  throw GpError("option 'features': unknown embedding '" + name + "' (endpoints, chord)");
}

}  // namespace ompl_deform::gp
