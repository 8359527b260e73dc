#include "ompl_deform/navigation/LaserSimulator.h"

#include <algorithm>
#include <cmath>

#include "ompl_deform/navigation/NavigationError.h"

namespace ompl_deform::navigation {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

std::string beamClassName(BeamClass c) {
  switch (c) {
    case BeamClass::Map:
      return "map";
    case BeamClass::Deformable:
      return "deformable";
    case BeamClass::Person:
      return "person";
    case BeamClass::Nothing:
      break;
  }
  return "nothing";
}

void LaserSettings::validate() const {
  if (beams == 0) throw NavigationError("laser: 'beams' must be at least 1");
  if (!(fov > 0 && fov <= 2 * M_PI)) throw NavigationError("laser: 'fov' must lie in (0, 2 pi]");
  if (!(maxRange > 0) || !std::isfinite(maxRange))
    throw NavigationError("laser: 'max_range' must be positive");
  if (!(rangeNoise >= 0) || !std::isfinite(rangeNoise))
    throw NavigationError("laser: 'range_noise' must be >= 0");
  if (!std::isfinite(mountHeight)) throw NavigationError("laser: 'mount_height' must be finite");
  if (!mountOffset.allFinite()) throw NavigationError("laser: 'mount_offset' must be finite");
}

std::pair<Eigen::Vector2d, Eigen::Vector2d> Person::legs() const {
  const Eigen::Vector2d side(-std::sin(heading), std::cos(heading));
  const Eigen::Vector2d ahead(std::cos(heading), std::sin(heading));
  const Eigen::Vector2d d = side * (legSeparation / 2) + ahead * legOffset;
  return {position + d, position - d};
}

LaserSimulator::LaserSimulator(OccupancyGridConstPtr map, const LaserSettings& settings)
    : map_(std::move(map)), settings_(settings) {
  settings_.validate();
}

double LaserSimulator::rayCircle(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                 const Eigen::Vector2d& centre, double radius) {
  const Eigen::Vector2d oc = origin - centre;
  const double c = oc.squaredNorm() - radius * radius;
  if (c <= 0) return 0;
  const double b = oc.dot(dir);
  const double disc = b * b - c;
  if (b >= 0 || disc < 0) return kInf;
  return -b - std::sqrt(disc);
}

double LaserSimulator::raySegment(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                  const Segment& s) {
  const Eigen::Vector2d e = s.b - s.a, w = s.a - origin;
  const double denom = dir.x() * e.y() - dir.y() * e.x();  // cross(dir, e)
  if (std::abs(denom) < 1e-15) return kInf;
  const double t = (w.x() * e.y() - w.y() * e.x()) / denom;      // along the ray
  const double u = (w.x() * dir.y() - w.y() * dir.x()) / denom;  // along the segment
  if (t < 0 || u < 0 || u > 1) return kInf;
  return t;
}

double LaserSimulator::rayMap(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                              double maxRange) const {
  if (!map_) return kInf;
  const OccupancyGrid& m = *map_;
  const double res = m.resolution();
  // In map-frame cell units.
  const Eigen::Vector2d p = m.toMap(origin) / res;
  const double c = std::cos(-m.origin().z()), s = std::sin(-m.origin().z());
  const Eigen::Vector2d d(c * dir.x() - s * dir.y(), s * dir.x() + c * dir.y());
  const double tMax = maxRange / res;
  // Enter the map if the origin is outside it (slab test).
  double tEnter = 0, tExit = tMax;
  for (int k = 0; k < 2; ++k) {
    const double size = k == 0 ? m.width() : m.height();
    if (std::abs(d[k]) < 1e-15) {
      if (p[k] < 0 || p[k] >= size) return kInf;
      continue;
    }
    double t0 = (0 - p[k]) / d[k], t1 = (size - p[k]) / d[k];
    if (t0 > t1) std::swap(t0, t1);
    tEnter = std::max(tEnter, t0);
    tExit = std::min(tExit, t1);
  }
  if (tEnter > tExit) return kInf;
  const Eigen::Vector2d q = p + d * tEnter;
  long ix = std::clamp(static_cast<long>(std::floor(q.x())), 0L, static_cast<long>(m.width()) - 1);
  long iy = std::clamp(static_cast<long>(std::floor(q.y())), 0L, static_cast<long>(m.height()) - 1);
  const int stepX = d.x() > 0 ? 1 : -1, stepY = d.y() > 0 ? 1 : -1;
  const double dtX = std::abs(d.x()) < 1e-15 ? kInf : 1.0 / std::abs(d.x());
  const double dtY = std::abs(d.y()) < 1e-15 ? kInf : 1.0 / std::abs(d.y());
  double nextX = std::abs(d.x()) < 1e-15
                     ? kInf
                     : ((stepX > 0 ? ix + 1 - p.x() : p.x() - ix) / std::abs(d.x()));
  double nextY = std::abs(d.y()) < 1e-15
                     ? kInf
                     : ((stepY > 0 ? iy + 1 - p.y() : p.y() - iy) / std::abs(d.y()));
  double t = tEnter;
  while (t <= tExit) {
    if (!m.isFree(ix, iy)) return t * res;
    if (nextX < nextY) {
      t = nextX;
      nextX += dtX;
      ix += stepX;
    } else {
      t = nextY;
      nextY += dtY;
      iy += stepY;
    }
    if (!m.inside(ix, iy)) return kInf;
  }
  return kInf;
}

LaserScan LaserSimulator::scan(const Eigen::Vector3d& robotPose, std::mt19937* rng) const {
  const double cy = std::cos(robotPose.z()), sy = std::sin(robotPose.z());
  const Eigen::Vector2d origin(
      robotPose.x() + cy * settings_.mountOffset.x() - sy * settings_.mountOffset.y(),
      robotPose.y() + sy * settings_.mountOffset.x() + cy * settings_.mountOffset.y());
  LaserScan out;
  out.pose = {origin.x(), origin.y(), robotPose.z()};
  out.beams.resize(settings_.beams);
  std::normal_distribution<double> noise(0.0, settings_.rangeNoise);
  for (unsigned i = 0; i < settings_.beams; ++i) {
    Beam& b = out.beams[i];
    b.angle = -settings_.fov / 2 + (i + 0.5) * settings_.fov / settings_.beams;
    const double a = robotPose.z() + b.angle;
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    double best = rayMap(origin, dir, settings_.maxRange);
    b.label = std::isfinite(best) ? BeamClass::Map : BeamClass::Nothing;
    for (const Person& p : people_) {
      const auto [l, r] = p.legs();
      for (const Eigen::Vector2d& leg : {l, r}) {
        const double t = rayCircle(origin, dir, leg, p.legRadius);
        if (t < best) {
          best = t;
          b.label = BeamClass::Person;
        }
      }
    }
    for (const Segment& s : sections_) {
      const double t = raySegment(origin, dir, s);
      if (t < best) {
        best = t;
        b.label = BeamClass::Deformable;
      }
    }
    if (!(best <= settings_.maxRange)) {
      best = settings_.maxRange;
      b.label = BeamClass::Nothing;
    }
    b.trueRange = best;
    b.range = best;
    if (rng && settings_.rangeNoise > 0 && b.label != BeamClass::Nothing)
      b.range = std::clamp(best + noise(*rng), 0.0, settings_.maxRange);
  }
  return out;
}

}  // namespace ompl_deform::navigation
