#include "ompl_deform/cost/TrajectoryParametrisation.h"
#include "ompl_deform/cost/CostError.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ompl_deform::cost {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

}  // namespace

TrajectoryParametrisation::TrajectoryParametrisation(int dim, double radius, double planeHeight)
    : dim_(dim), radius_(radius), planeHeight_(planeHeight) {
  if (dim != 2 && dim != 3) {
    throw CostError("TrajectoryParametrisation: dim must be 2 or 3, got " + std::to_string(dim));
  }
  if (!(radius > 0.0) || !std::isfinite(radius)) {
    throw CostError("TrajectoryParametrisation: radius must be finite and > 0, got " +
                    std::to_string(radius));
  }
  if (!std::isfinite(planeHeight)) {
    throw CostError("TrajectoryParametrisation: plane height must be finite");
  }
}

Eigen::Vector3d TrajectoryParametrisation::unitVector(double theta, double phi) {
  const double c = std::cos(phi);
  return {c * std::cos(theta), c * std::sin(theta), std::sin(phi)};
}

double TrajectoryParametrisation::normaliseAzimuth(double theta) {
  double t = std::fmod(theta, kTwoPi);
  if (t < 0.0) t += kTwoPi;
  // fmod of a tiny negative number plus 2 pi rounds to 2 pi, which is outside [0, 2 pi).
  if (t >= kTwoPi) t = 0.0;
  return t;
}

void TrajectoryParametrisation::anglesOf(const Eigen::Vector3d& v, double& theta, double& phi) {
  const double rho = std::hypot(v.x(), v.y());
  // atan2 with the horizontal distance is accurate everywhere, including near the poles, where
  // asin(z / |v|) loses precision.
  phi = std::atan2(v.z(), rho);
  const double scale = std::max(rho, std::abs(v.z()));
  if (scale == 0.0 || rho <= 1e-14 * scale) {
    theta = 0.0;  // pole or zero vector: the azimuth is undefined
  } else {
    theta = normaliseAzimuth(std::atan2(v.y(), v.x()));
  }
}

void TrajectoryParametrisation::normaliseAngles(double& theta, double& phi) {
  // Wrap phi into [-pi, pi), then fold elevations past a pole back and turn the azimuth.
  double p = std::fmod(phi + kPi, kTwoPi);
  if (p < 0.0) p += kTwoPi;
  p -= kPi;
  double t = theta;
  if (p > 0.5 * kPi) {
    p = kPi - p;
    t += kPi;
  } else if (p < -0.5 * kPi) {
    p = -kPi - p;
    t += kPi;
  }
  phi = std::clamp(p, -0.5 * kPi, 0.5 * kPi);
  theta = normaliseAzimuth(t);
}

Eigen::Vector3d TrajectoryParametrisation::point(double theta, double phi) const {
  if (dim_ == 2) {
    return {radius_ * std::cos(theta), radius_ * std::sin(theta), planeHeight_};
  }
  return radius_ * unitVector(theta, phi);
}

void TrajectoryParametrisation::anglesOfPoint(const Eigen::Vector3d& p, double& theta,
                                              double& phi) const {
  if (dim_ == 2) {
    anglesOf(Eigen::Vector3d(p.x(), p.y(), 0.0), theta, phi);
    phi = 0.0;
  } else {
    anglesOf(p, theta, phi);
  }
}

Eigen::VectorXd TrajectoryParametrisation::toInput(const Eigen::Vector3d& start,
                                                   const Eigen::Vector3d& end, double l) const {
  double ts = 0, ps = 0, te = 0, pe = 0;
  anglesOfPoint(start, ts, ps);
  anglesOfPoint(end, te, pe);
  Eigen::VectorXd x(inputDim());
  if (dim_ == 2) {
    x << ts, te, l;
  } else {
    x << ts, ps, te, pe, l;
  }
  return x;
}

void TrajectoryParametrisation::fromInput(const Eigen::VectorXd& x, Eigen::Vector3d& start,
                                          Eigen::Vector3d& end, double& l) const {
  if (x.size() != inputDim()) {
    throw CostError("TrajectoryParametrisation::fromInput: expected " + std::to_string(inputDim()) +
                    " inputs for dim " + std::to_string(dim_) + ", got " +
                    std::to_string(x.size()));
  }
  if (dim_ == 2) {
    start = point(x[0]);
    end = point(x[1]);
    l = x[2];
  } else {
    start = point(x[0], x[1]);
    end = point(x[2], x[3]);
    l = x[4];
  }
}

double TrajectoryParametrisation::chordLength(double thetaS, double phiS, double thetaE,
                                              double phiE) const {
  return (point(thetaE, phiE) - point(thetaS, phiS)).norm();
}

double TrajectoryParametrisation::chordLength(const Eigen::VectorXd& x) const {
  Eigen::Vector3d s, e;
  double l = 0;
  fromInput(x, s, e, l);
  return (e - s).norm();
}

bool TrajectoryParametrisation::intersect(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          Segment& out) const {
  out = Segment();
  // Work with the xy components in 2D (the circle centred at the origin of the xy plane).
  Eigen::Vector3d pa = a, pb = b;
  if (dim_ == 2) {
    pa.z() = 0.0;
    pb.z() = 0.0;
  }
  const double r2 = radius_ * radius_;
  out.aInside = pa.squaredNorm() < r2;
  out.bInside = pb.squaredNorm() < r2;

  const Eigen::Vector3d d = pb - pa;
  const double len = d.norm();
  if (!(len > 0.0) || !std::isfinite(len)) return false;
  const Eigen::Vector3d u = d / len;
  // Closest point of the line to the centre and the half chord: robust also for far-away
  // points, unlike the textbook quadratic, which cancels catastrophically.
  const double tMid = -pa.dot(u);
  const Eigen::Vector3d q = pa + tMid * u;
  const double h2 = r2 - q.squaredNorm();
  if (!(h2 > 0.0)) return false;  // the line misses or only touches the sphere
  const double h = std::sqrt(h2);
  out.start = q - h * u;
  out.end = q + h * u;
  if (dim_ == 2) {
    out.start.z() = planeHeight_;
    out.end.z() = planeHeight_;
  }
  out.chordLength = 2.0 * h;
  const double t0 = tMid - h;  // line parameter of the entry point, a at 0 and b at len
  out.l2 = std::clamp(-t0, 0.0, out.chordLength);
  out.l1 = std::clamp(len - t0, 0.0, out.chordLength);
  // Make the results agree exactly with the inside flags despite rounding: a point outside on
  // the entry side (before the closest point) clips to the entry, one outside on the exit side
  // to the exit.
  if (!out.aInside && tMid >= 0.0) out.l2 = 0.0;
  if (!out.bInside && len >= tMid) out.l1 = out.chordLength;
  return out.l1 > out.l2;
}

std::vector<double> TrajectoryParametrisation::circleAngles(double resolutionDeg) {
  if (!(resolutionDeg > 0.0) || !(resolutionDeg <= 120.0)) {
    throw CostError(
        "TrajectoryParametrisation::circleAngles: resolution must be in (0, 120] degrees");
  }
  const long n = std::lround(360.0 / resolutionDeg);
  std::vector<double> angles(static_cast<std::size_t>(n));
  for (long k = 0; k < n; ++k) {
    angles[static_cast<std::size_t>(k)] = kTwoPi * static_cast<double>(k) / static_cast<double>(n);
  }
  return angles;
}

std::vector<Eigen::Vector3d> TrajectoryParametrisation::spiralPoints(int n) {
  if (n < 2) {
    throw CostError("TrajectoryParametrisation::spiralPoints: need n >= 2, got " +
                    std::to_string(n));
  }
  std::vector<Eigen::Vector3d> pts(static_cast<std::size_t>(n));
  const double step = 3.6 / std::sqrt(static_cast<double>(n));
  double azimuth = 0.0;
  for (int k = 1; k <= n; ++k) {
    const double h = -1.0 + 2.0 * static_cast<double>(k - 1) / static_cast<double>(n - 1);
    if (k == 1 || k == n) {
      azimuth = 0.0;
    } else {
      azimuth = std::fmod(azimuth + step / std::sqrt(1.0 - h * h), kTwoPi);
    }
    const double polar = std::acos(std::clamp(h, -1.0, 1.0));
    const double sp = std::sin(polar);
    pts[static_cast<std::size_t>(k - 1)] =
        Eigen::Vector3d(sp * std::cos(azimuth), sp * std::sin(azimuth), h);
  }
  return pts;
}

bool TrajectoryParametrisation::operator==(const TrajectoryParametrisation& o) const {
  return dim_ == o.dim_ && radius_ == o.radius_ && planeHeight_ == o.planeHeight_;
}

}  // namespace ompl_deform::cost
