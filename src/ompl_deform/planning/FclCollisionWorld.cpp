#include "ompl_deform/planning/FclCollisionWorld.h"

#include <fcl/fcl.h>

#include <limits>
#include <vector>

#include "ompl_deform/planning/ConvexSeparation.h"
#include "ompl_deform/planning/PlanningError.h"

namespace ompl_deform::planning {

struct FclCollisionWorld::Impl {
  struct Obstacle {
    std::unique_ptr<fcl::CollisionObjectd> object;
    const RigidObstacle* source = nullptr;  // for the inside test of closed meshes
    bool closedMesh = false;
    Eigen::AlignedBox3d localBox;  // mesh vertices' box in the mesh frame
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  };
  std::vector<RigidObstacle> shapes;  // copies (meshes are used by the inside test)
  std::vector<Obstacle> obstacles;
  std::shared_ptr<fcl::CollisionGeometryd> robot;
  double robotRadius = 0;  // bounding radius of the robot shape about its centre

  fcl::CollisionObjectd robotAt(const Eigen::Isometry3d& pose) const {
    return fcl::CollisionObjectd(robot, fcl::Transform3d(pose.matrix()));
  }
  /** True if the robot centre \p c lies inside closed mesh obstacle \p o. */
  static bool insideClosed(const Obstacle& o, const Eigen::Vector3d& c) {
    if (!o.closedMesh) return false;
    const Eigen::Vector3d local = o.pose.inverse() * c;
    return o.localBox.contains(local) && CollisionWorld::meshContains(*o.source, local);
  }
  /** Direction from the robot at \p pose to triangle (a, b, c) by FCL's GJK (all in one frame;
      zero where GJK fails). */
  Eigen::Vector3d triangleDirection(const RobotShape& shape, const Eigen::Isometry3d& pose,
                                    const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c) const {
    const fcl::detail::GJKSolver_indep<double> solver;
    const fcl::Transform3d tf(pose.matrix());
    double d = -1;
    Eigen::Vector3d pa = Eigen::Vector3d::Zero(), pb = Eigen::Vector3d::Zero();
    switch (shape.kind) {
      case RobotShape::Kind::Sphere:
        solver.shapeTriangleDistance(static_cast<const fcl::Sphered&>(*robot), tf, a, b, c, &d, &pa,
                                     &pb);
        break;
      case RobotShape::Kind::Cylinder:
        solver.shapeTriangleDistance(static_cast<const fcl::Cylinderd&>(*robot), tf, a, b, c, &d,
                                     &pa, &pb);
        break;
      case RobotShape::Kind::Box:
        solver.shapeTriangleDistance(static_cast<const fcl::Boxd&>(*robot), tf, a, b, c, &d, &pa,
                                     &pb);
        break;
    }
    return d > 0 ? Eigen::Vector3d(pb - pa) : Eigen::Vector3d::Zero();
  }
  /** Lower \p best to a bound of the robot's distance from mesh obstacle \p o. Triangles
      whose bounding box is farther from the centre than the robot's bounding radius plus the
      best so far or plus an upper bound of the distance (any vertex's distance from the
      centre, which the robot contains) are skipped. */
  void meshBound(const Obstacle& o, const RobotShape& shape, const Eigen::Isometry3d& robotPose,
                 double& best) const {
    const Eigen::Isometry3d inMesh = o.pose.inverse() * robotPose;
    const Eigen::Vector3d local = inMesh.translation();
    const auto& verts = o.source->vertices;
    double skipBeyond = std::numeric_limits<double>::infinity();
    for (const auto& v : verts) skipBeyond = std::min(skipBeyond, (v - local).norm());
    for (const auto& t : o.source->triangles) {
      const Eigen::Vector3d &p0 = verts[t[0]], &p1 = verts[t[1]], &p2 = verts[t[2]];
      const Eigen::Vector3d lo = p0.cwiseMin(p1).cwiseMin(p2), hi = p0.cwiseMax(p1).cwiseMax(p2);
      const double far = (lo - local).cwiseMax(local - hi).cwiseMax(0.0).norm() - robotRadius;
      if (far > std::min(skipBeyond, best)) continue;
      double bound =
          ConvexSeparation::triangleBound(shape, inMesh, p0, p1, p2, Eigen::Vector3d::Zero());
      if (bound < best) {  // refine along this triangle's closest-point direction by GJK
        // FCL 0.7 reports the closest points of some shape-triangle pairs in the robot's
        // frame: both readings are tried (any direction gives a bound).
        const Eigen::Vector3d dir = triangleDirection(shape, inMesh, p0, p1, p2);
        for (const Eigen::Vector3d& n : {dir, Eigen::Vector3d(inMesh.linear() * dir)})
          bound = std::max(bound, ConvexSeparation::triangleBound(shape, inMesh, p0, p1, p2, n));
      }
      best = std::min(best, std::max(far, bound));
    }
  }
  bool collides(const fcl::CollisionObjectd& robotObj, const Obstacle& o,
                const Eigen::Vector3d& centre) const {
    if (!robotObj.getAABB().overlap(o.object->getAABB())) return false;
    fcl::CollisionRequestd request;  // one contact, no contact data
    fcl::CollisionResultd result;
    if (fcl::collide(&robotObj, o.object.get(), request, result) > 0) return true;
    return insideClosed(o, centre);
  }
};

namespace {

std::shared_ptr<fcl::CollisionGeometryd> geometry(const RigidObstacle& o) {
  switch (o.kind) {
    case ShapeKind::Box:
      return std::make_shared<fcl::Boxd>(o.size.x(), o.size.y(), o.size.z());
    case ShapeKind::Sphere:
      return std::make_shared<fcl::Sphered>(o.radius);
    case ShapeKind::Cylinder:
      return std::make_shared<fcl::Cylinderd>(o.radius, o.height);
    case ShapeKind::Mesh: {
      auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
      std::vector<fcl::Triangle> tris;
      for (const auto& t : o.triangles) tris.emplace_back(t[0], t[1], t[2]);
      model->beginModel(static_cast<int>(tris.size()), static_cast<int>(o.vertices.size()));
      model->addSubModel(o.vertices, tris);
      model->endModel();
      model->computeLocalAABB();
      return model;
    }
  }
  return nullptr;
}

}  // namespace

FclCollisionWorld::FclCollisionWorld(const Scene& scene)
    : FclCollisionWorld(scene, robotShape(scene)) {}

FclCollisionWorld::FclCollisionWorld(const Scene& scene, const RobotShape& shape)
    : CollisionWorld(shape) {
  auto impl = std::make_unique<Impl>();
  const RobotShape& r = robot();
  switch (r.kind) {
    case RobotShape::Kind::Sphere:
      impl->robot = std::make_shared<fcl::Sphered>(r.radius);
      break;
    case RobotShape::Kind::Cylinder:
      impl->robot = std::make_shared<fcl::Cylinderd>(r.radius, r.height);
      break;
    case RobotShape::Kind::Box:
      impl->robot = std::make_shared<fcl::Boxd>(r.size.x(), r.size.y(), r.size.z());
      break;
  }
  impl->robot->computeLocalAABB();
  impl->robotRadius = boundingRadius(r);
  impl->shapes = scene.obstacles;
  for (const auto& o : impl->shapes) {
    checkObstacle(o);
    Impl::Obstacle ob;
    auto geom = geometry(o);
    geom->computeLocalAABB();
    ob.object = std::make_unique<fcl::CollisionObjectd>(geom, fcl::Transform3d(o.pose.matrix()));
    ob.object->computeAABB();
    ob.source = &o;
    ob.pose = o.pose;
    if (o.kind == ShapeKind::Mesh) {
      ob.closedMesh = isClosedMesh(o);
      for (const auto& t : o.triangles)
        for (int k = 0; k < 3; ++k) ob.localBox.extend(o.vertices[t[k]]);
    }
    impl->obstacles.push_back(std::move(ob));
  }
  impl_ = std::move(impl);
}

FclCollisionWorld::~FclCollisionWorld() = default;

bool FclCollisionWorld::inCollision(const Eigen::Isometry3d& robotPose) const {
  const fcl::CollisionObjectd robot = impl_->robotAt(robotPose);
  for (const auto& o : impl_->obstacles)
    if (impl_->collides(robot, o, robotPose.translation())) return true;
  return false;
}

double FclCollisionWorld::clearance(const Eigen::Isometry3d& robotPose) const {
  const fcl::CollisionObjectd robot = impl_->robotAt(robotPose);
  const Eigen::Vector3d c = robotPose.translation();
  double best = std::numeric_limits<double>::infinity();
  for (const auto& o : impl_->obstacles) {
    if (impl_->collides(robot, o, c)) return 0.0;
    // AABB distance is a lower bound of the shape distance: skip obstacles that cannot win.
    const fcl::AABBd& a = robot.getAABB();
    const fcl::AABBd& b = o.object->getAABB();
    const Eigen::Vector3d gap =
        (a.min_ - b.max_).cwiseMax(b.min_ - a.max_).cwiseMax(Eigen::Vector3d::Zero());
    if (gap.norm() >= best) continue;
    if (o.source->kind == ShapeKind::Mesh) {
      impl_->meshBound(o, this->robot(), robotPose, best);
      continue;
    }
    fcl::DistanceRequestd request;
    request.gjk_solver_type = fcl::GST_INDEP;
    request.enable_nearest_points = true;
    fcl::DistanceResultd result;
    const double d = fcl::distance(&robot, o.object.get(), request, result);
    // Closest-point direction (any direction gives a lower bound; the centres' if FCL failed).
    const Eigen::Vector3d hint =
        d > 0 ? Eigen::Vector3d(result.nearest_points[1] - result.nearest_points[0])
              : Eigen::Vector3d(o.pose.translation() - c);
    best =
        std::min(best, ConvexSeparation::obstacleBound(this->robot(), robotPose, *o.source, hint));
  }
  // Not colliding: report a positive distance even where the solver rounds to <= 0.
  return std::max(best, std::numeric_limits<double>::min());
}

}  // namespace ompl_deform::planning
