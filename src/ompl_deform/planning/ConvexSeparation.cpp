#include "ompl_deform/planning/ConvexSeparation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ompl_deform/fem/SurfaceMesh.h"

namespace ompl_deform::planning {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/** Support of a box (half extents \p h), z cylinder (radius \p r, half height \p hh) or sphere
    (radius \p r) in local coordinates, for local direction \p d. */
double boxSupport(const Eigen::Vector3d& h, const Eigen::Vector3d& d) {
  return h.dot(d.cwiseAbs());
}
double cylinderSupport(double r, double hh, const Eigen::Vector3d& d) {
  return r * std::hypot(d.x(), d.y()) + hh * std::abs(d.z());
}

/** Unit \p v, or false if it has no direction. */
bool unit(const Eigen::Vector3d& v, Eigen::Vector3d& n) {
  const double len = v.norm();
  if (!(len > 0) || !std::isfinite(len)) return false;
  n = v / len;
  return true;
}

double triangleGap(const CollisionWorld::RobotShape& robot, const Eigen::Isometry3d& pose,
                   const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                   const Eigen::Vector3d& direction) {
  Eigen::Vector3d n;
  if (!unit(direction, n)) return -kInf;
  const double lo = std::min({n.dot(a), n.dot(b), n.dot(c)});
  return lo - ConvexSeparation::support(robot, pose, n);
}

/** Largest of \p gapAlong over the separating-axis candidates of a box robot against a polytope
    with face normals \p faces and edge directions \p edges: the robot's face normals, the
    polytope's, and the cross products of edge directions, both signs. Exact where the closest
    features are a face or two edges, where a direction of GJK loses most. */
template <class GapAlong>
double boxAxes(const Eigen::Isometry3d& pose, const Eigen::Vector3d* faces, int nFaces,
               const Eigen::Vector3d* edges, int nEdges, GapAlong gapAlong) {
  double best = -kInf;
  const auto consider = [&](const Eigen::Vector3d& axis) {
    best = std::max({best, gapAlong(axis), gapAlong(-axis)});
  };
  for (int i = 0; i < 3; ++i) consider(pose.linear().col(i));
  for (int i = 0; i < nFaces; ++i) consider(faces[i]);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < nEdges; ++j) {
      const Eigen::Vector3d c = pose.linear().col(i).cross(edges[j]);
      if (c.squaredNorm() > 1e-12 * edges[j].squaredNorm()) consider(c);
    }
  return best;
}

}  // namespace

double ConvexSeparation::support(const CollisionWorld::RobotShape& robot,
                                 const Eigen::Isometry3d& pose, const Eigen::Vector3d& n) {
  const double centre = n.dot(pose.translation());
  const Eigen::Vector3d d = pose.linear().transpose() * n;
  using Kind = CollisionWorld::RobotShape::Kind;
  switch (robot.kind) {
    case Kind::Sphere:
      return centre + robot.radius * n.norm();
    case Kind::Cylinder:
      return centre + cylinderSupport(robot.radius, 0.5 * robot.height, d);
    case Kind::Box:
      return centre + boxSupport(0.5 * robot.size, d);
  }
  return kInf;
}

double ConvexSeparation::support(const RigidObstacle& o, const Eigen::Vector3d& n) {
  const double centre = n.dot(o.pose.translation());
  const Eigen::Vector3d d = o.pose.linear().transpose() * n;
  switch (o.kind) {
    case ShapeKind::Box:
      return centre + boxSupport(0.5 * o.size, d);
    case ShapeKind::Sphere:
      return centre + o.radius * n.norm();
    case ShapeKind::Cylinder:
      return centre + cylinderSupport(o.radius, 0.5 * o.height, d);
    case ShapeKind::Mesh:
      return kInf;
  }
  return kInf;
}

double ConvexSeparation::gap(const CollisionWorld::RobotShape& robot, const Eigen::Isometry3d& pose,
                             const RigidObstacle& o, const Eigen::Vector3d& direction) {
  Eigen::Vector3d n;
  if (!unit(direction, n) || o.kind == ShapeKind::Mesh) return -kInf;
  return -support(o, -n) - support(robot, pose, n);
}

double ConvexSeparation::obstacleBound(const CollisionWorld::RobotShape& robot,
                                       const Eigen::Isometry3d& pose, const RigidObstacle& o,
                                       const Eigen::Vector3d& hint) {
  const Eigen::Vector3d toward = closestOnObstacle(pose.translation(), o) - pose.translation();
  double best = std::max(gap(robot, pose, o, hint), gap(robot, pose, o, toward));
  if (robot.kind == CollisionWorld::RobotShape::Kind::Box && o.kind == ShapeKind::Box) {
    const Eigen::Matrix3d& R = o.pose.linear();
    const Eigen::Vector3d axes[3] = {R.col(0), R.col(1), R.col(2)};
    best = std::max(best, boxAxes(pose, axes, 3, axes, 3, [&](const Eigen::Vector3d& n) {
                      return gap(robot, pose, o, n);
                    }));
  }
  return best;
}

Eigen::Vector3d ConvexSeparation::closestOnObstacle(const Eigen::Vector3d& p,
                                                    const RigidObstacle& o) {
  const Eigen::Vector3d l = o.pose.inverse() * p;
  Eigen::Vector3d q = l;
  switch (o.kind) {
    case ShapeKind::Box:
      q = l.cwiseMax(-0.5 * o.size).cwiseMin(0.5 * o.size);
      break;
    case ShapeKind::Sphere:
      if (l.norm() > o.radius) q = l * (o.radius / l.norm());
      break;
    case ShapeKind::Cylinder: {
      const double rho = std::hypot(l.x(), l.y());
      if (rho > o.radius) q.head<2>() *= o.radius / rho;
      q.z() = std::clamp(l.z(), -0.5 * o.height, 0.5 * o.height);
      break;
    }
    case ShapeKind::Mesh:
      break;
  }
  return o.pose * q;
}

double ConvexSeparation::triangleBound(const CollisionWorld::RobotShape& robot,
                                       const Eigen::Isometry3d& pose, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                       const Eigen::Vector3d& hint) {
  const Eigen::Vector3d centre = pose.translation();
  const Eigen::Vector3d toward = fem::SurfaceMesh::closestOnTriangle(centre, a, b, c) - centre;
  Eigen::Vector3d normal = (b - a).cross(c - a);
  if (normal.dot(a - centre) < 0) normal = -normal;
  double best =
      std::max({triangleGap(robot, pose, a, b, c, hint), triangleGap(robot, pose, a, b, c, toward),
                triangleGap(robot, pose, a, b, c, normal)});
  if (robot.kind == CollisionWorld::RobotShape::Kind::Box) {
    const Eigen::Vector3d edges[3] = {b - a, c - b, a - c};
    best = std::max(best, boxAxes(pose, &normal, 1, edges, 3, [&](const Eigen::Vector3d& n) {
                      return triangleGap(robot, pose, a, b, c, n);
                    }));
  }
  return best;
}

}  // namespace ompl_deform::planning
