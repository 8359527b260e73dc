#include "ompl_deform/planning/CollisionWorld.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "ompl_deform/planning/BulletCollisionWorld.h"
#include "ompl_deform/planning/FclCollisionWorld.h"
#include "ompl_deform/planning/PlanningError.h"

namespace ompl_deform::planning {

CollisionWorld::RobotShape CollisionWorld::robotShape(const Scene& scene) {
  const RobotSpec& r = scene.robot;
  RobotShape shape;
  const double radius = r.kind == RobotKind::Point ? kPointRadius : r.radius;
  if (r.kind != RobotKind::Point && r.kind != RobotKind::RigidBody && !(radius > 0))
    throw PlanningError("collision world: robot radius must be positive");
  if (scene.dimension == 2) {
    if (r.kind == RobotKind::RigidBody)
      throw PlanningError("collision world: a rigid_body robot needs dimension 3");
    if (!(r.height > 0)) throw PlanningError("collision world: robot height must be positive");
    shape.kind = RobotShape::Kind::Cylinder;
    shape.radius = radius;
    shape.height = r.height;
  } else if (r.kind == RobotKind::RigidBody) {
    if (!(r.boxSize.minCoeff() > 0))
      throw PlanningError("collision world: rigid_body box size must be positive");
    shape.kind = RobotShape::Kind::Box;
    shape.size = r.boxSize;
  } else {
    if (r.kind == RobotKind::Disc)
      throw PlanningError("collision world: a disc robot needs dimension 2");
    shape.kind = RobotShape::Kind::Sphere;
    shape.radius = radius;
  }
  return shape;
}

double CollisionWorld::boundingRadius(const RobotShape& shape) {
  switch (shape.kind) {
    case RobotShape::Kind::Sphere:
      return shape.radius;
    case RobotShape::Kind::Cylinder:
      return std::hypot(shape.radius, 0.5 * shape.height);
    case RobotShape::Kind::Box:
      return 0.5 * shape.size.norm();
  }
  return 0;
}

void CollisionWorld::checkObstacle(const RigidObstacle& o) {
  const auto bad = [&](const std::string& what) {
    throw PlanningError("collision world: obstacle '" + o.name + "': " + what);
  };
  if (!o.pose.matrix().allFinite()) bad("pose is not finite");
  switch (o.kind) {
    case ShapeKind::Box:
      if (!(o.size.minCoeff() > 0) || !o.size.allFinite()) bad("box size must be positive");
      break;
    case ShapeKind::Sphere:
      if (!(o.radius > 0) || !std::isfinite(o.radius)) bad("sphere radius must be positive");
      break;
    case ShapeKind::Cylinder:
      if (!(o.radius > 0) || !(o.height > 0) || !std::isfinite(o.radius + o.height))
        bad("cylinder radius and height must be positive");
      break;
    case ShapeKind::Mesh: {
      if (o.triangles.empty()) bad("mesh has no triangles");
      for (const auto& v : o.vertices)
        if (!v.allFinite()) bad("mesh vertex is not finite");
      const int n = static_cast<int>(o.vertices.size());
      for (const auto& t : o.triangles)
        if (t.minCoeff() < 0 || t.maxCoeff() >= n) bad("mesh triangle index out of range");
      break;
    }
  }
}

bool CollisionWorld::isClosedMesh(const RigidObstacle& o) {
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : o.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  if (uses.empty()) return false;
  return std::all_of(uses.begin(), uses.end(), [](const auto& kv) { return kv.second >= 2; });
}

bool CollisionWorld::meshContains(const RigidObstacle& o, const Eigen::Vector3d& p) {
  // Generalised winding number: sum of the signed solid angles of the triangles seen from p
  // (Van Oosterom & Strackee), divided by 4 pi.
  double omega = 0;
  for (const auto& t : o.triangles) {
    const Eigen::Vector3d a = o.vertices[t[0]] - p, b = o.vertices[t[1]] - p,
                          c = o.vertices[t[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    omega += 2.0 * std::atan2(num, den);
  }
  return std::abs(omega / (4.0 * M_PI)) > 0.5;
}

std::vector<std::string> CollisionWorld::backends() { return {"bullet", "fcl"}; }

namespace {
[[noreturn]] void unknownBackend(const std::string& backend) {
  std::string names;
  for (const auto& n : CollisionWorld::backends()) names += (names.empty() ? "" : ", ") + n;
  throw PlanningError("unknown collision backend '" + backend + "' (expected one of: " + names +
                      ")");
}
}  // namespace

CollisionWorldConstPtr makeCollisionWorld(const Scene& scene, const std::string& backend) {
  if (backend == "bullet") return std::make_shared<BulletCollisionWorld>(scene);
  if (backend == "fcl") return std::make_shared<FclCollisionWorld>(scene);
  unknownBackend(backend);
}

CollisionWorldConstPtr makeCollisionWorld(const Scene& scene,
                                          const CollisionWorld::RobotShape& robot,
                                          const std::string& backend) {
  using Kind = CollisionWorld::RobotShape::Kind;
  const auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  const bool ok = robot.kind == Kind::Box ? robot.size.allFinite() && (robot.size.array() > 0).all()
                                          : positive(robot.radius) && (robot.kind == Kind::Sphere ||
                                                                       positive(robot.height));
  if (!ok) throw PlanningError("makeCollisionWorld: robot shape sizes must be positive and finite");
  if (backend == "bullet") return std::make_shared<BulletCollisionWorld>(scene, robot);
  if (backend == "fcl") return std::make_shared<FclCollisionWorld>(scene, robot);
  unknownBackend(backend);
}

}  // namespace ompl_deform::planning
