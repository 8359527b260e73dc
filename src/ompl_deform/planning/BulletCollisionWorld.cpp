#include "ompl_deform/planning/BulletCollisionWorld.h"

#include <BulletCollision/CollisionShapes/btTriangleShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>
#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <limits>
#include <mutex>
#include <vector>

#include "ompl_deform/planning/ConvexSeparation.h"
#include "ompl_deform/planning/PlanningError.h"

namespace ompl_deform::planning {
namespace {

btVector3 toBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }

btTransform toBt(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d& R = T.linear();
  btMatrix3x3 m(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2));
  return btTransform(m, toBt(T.translation()));
}

/** Records whether any contact has negative distance, and the deepest one. */
struct ContactCallback : btCollisionWorld::ContactResultCallback {
  bool hit = false;
  double deepest = 0;
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper*, int, int,
                           const btCollisionObjectWrapper*, int, int) override {
    // Manifolds also carry points closer than the contact breaking threshold: keep real ones.
    if (cp.getDistance() < 0) {
      hit = true;
      deepest = std::min(deepest, static_cast<double>(cp.getDistance()));
    }
    return 0;
  }
};

Eigen::Vector3d toEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

/** Direction from convex shape a to convex shape b of their closest points by GJK
    (btGjkEpaSolver2, or btGjkPairDetector where the former reports an overlap below its 1e-4 m
    resolution); the centres' direction if neither answers. Only a direction: the distance is
    the support gap along it (ConvexSeparation), a lower bound whatever GJK's accuracy. */
Eigen::Vector3d gjkDirection(const btConvexShape* a, const btTransform& ta, const btConvexShape* b,
                             const btTransform& tb) {
  btGjkEpaSolver2::sResults res;
  if (btGjkEpaSolver2::Distance(a, ta, b, tb, tb.getOrigin() - ta.getOrigin(), res))
    return -toEigen(ta.getBasis() * res.normal);  // res.normal: from b to a, in a's frame
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver epa;
  btGjkPairDetector gjk(a, b, &simplex, &epa);
  btGjkPairDetector::ClosestPointInput input;
  input.m_transformA = ta;
  input.m_transformB = tb;
  btPointCollector out;
  gjk.getClosestPoints(input, out, nullptr);
  if (out.m_hasResult) return -toEigen(out.m_normalOnBInWorld);
  return toEigen(tb.getOrigin() - ta.getOrigin());
}

/** Smallest robot-triangle distance bound over the triangles a BVH query reports (all in the
    mesh frame). Triangles whose bounding box is farther from the robot centre than the robot's
    bounding radius plus `skipBeyond` (an upper bound of the mesh's distance, or a bound already
    found) cannot be the nearest and are skipped. */
struct TriangleDistance : btTriangleCallback {
  const btConvexShape* robot = nullptr;
  const CollisionWorld::RobotShape* shape = nullptr;
  const RigidObstacle* mesh = nullptr;
  double robotRadius = 0;
  btTransform robotInMesh;                                      // robot pose in the mesh frame
  Eigen::Isometry3d robotPose = Eigen::Isometry3d::Identity();  // the same in double
  double skipBeyond = std::numeric_limits<double>::infinity();
  double best = std::numeric_limits<double>::infinity();
  void processTriangle(btVector3* t, int, int index) override {
    const Eigen::Vector3i& v = mesh->triangles[index];
    const Eigen::Vector3d &a = mesh->vertices[v[0]], &b = mesh->vertices[v[1]],
                          &c = mesh->vertices[v[2]];
    const Eigen::Vector3d p = robotPose.translation();
    const Eigen::Vector3d lo = a.cwiseMin(b).cwiseMin(c), hi = a.cwiseMax(b).cwiseMax(c);
    const double far = (lo - p).cwiseMax(p - hi).cwiseMax(0.0).norm() - robotRadius;
    if (far > std::min(skipBeyond, best)) return;
    btTriangleShape tri(t[0], t[1], t[2]);
    tri.setMargin(0);
    const Eigen::Vector3d hint = gjkDirection(robot, robotInMesh, &tri, btTransform::getIdentity());
    best = std::min(
        best, std::max(far, ConvexSeparation::triangleBound(*shape, robotPose, a, b, c, hint)));
  }
};

/** A btCollisionWorld with its own dispatcher, broadphase and collision objects over the
    shared (immutable) shapes. */
struct QueryContext {
  std::vector<std::unique_ptr<btCollisionObject>> objects;  // outlive `world` (declared first)
  btCollisionObject robot;
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};
};

}  // namespace

struct BulletCollisionWorld::Impl {
  struct Obstacle {
    btTransform transform;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    const RigidObstacle* source = nullptr;
    bool closedMesh = false;
    Eigen::AlignedBox3d localBox;      // mesh vertices' box in the mesh frame
    std::vector<btScalar> vertexData;  // mesh arrays referenced by `mesh`
    std::vector<int> indexData;
    std::unique_ptr<btTriangleIndexVertexArray> mesh;
    std::unique_ptr<btCollisionShape> shape;  // last: destroyed before the mesh arrays
  };
  std::vector<RigidObstacle> shapes;
  std::vector<Obstacle> obstacles;
  std::unique_ptr<btConvexShape> robot;
  double robotRadius = 0;  // bounding radius of the robot shape about its centre

  // Thread safety: btCollisionWorld::contactTest is not reentrant (the dispatcher allocates
  // algorithms and manifolds from shared pools, the broadphase is shared), so every thread
  // borrows a QueryContext from this pool (growing it when all are busy) and returns it after
  // the query. Shapes are only read during queries and are shared by all contexts. A pool
  // keeps the memory bounded by the number of concurrent queries and, unlike thread_local
  // worlds, ties the contexts' lifetime to this object.
  mutable std::mutex mutex;
  mutable std::vector<std::unique_ptr<QueryContext>> pool;

  std::unique_ptr<QueryContext> makeContext() const {
    auto ctx = std::make_unique<QueryContext>();
    for (const auto& o : obstacles) {
      auto obj = std::make_unique<btCollisionObject>();
      obj->setCollisionShape(o.shape.get());
      obj->setWorldTransform(o.transform);
      ctx->world.addCollisionObject(obj.get());
      ctx->objects.push_back(std::move(obj));
    }
    ctx->robot.setCollisionShape(robot.get());
    return ctx;
  }

  /** Borrowed context, returned to the pool on destruction. */
  class Lease {
   public:
    explicit Lease(const Impl& impl) : impl_(impl) {
      {
        std::lock_guard<std::mutex> lock(impl_.mutex);
        if (!impl_.pool.empty()) {
          ctx_ = std::move(impl_.pool.back());
          impl_.pool.pop_back();
        }
      }
      if (!ctx_) ctx_ = impl_.makeContext();
    }
    ~Lease() {
      std::lock_guard<std::mutex> lock(impl_.mutex);
      impl_.pool.push_back(std::move(ctx_));
    }
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    QueryContext& operator*() const { return *ctx_; }

   private:
    const Impl& impl_;
    std::unique_ptr<QueryContext> ctx_;
  };

  /** Collision test; \p deepest gets the deepest contact distance (<= 0). */
  bool collides(const Eigen::Isometry3d& pose, double* deepest) const {
    ContactCallback cb;
    {
      Lease lease(*this);
      QueryContext& ctx = *lease;
      ctx.robot.setWorldTransform(toBt(pose));
      ctx.world.contactTest(&ctx.robot, cb);
    }
    if (deepest != nullptr) *deepest = cb.deepest;
    if (cb.hit) return true;
    const Eigen::Vector3d c = pose.translation();
    for (const auto& o : obstacles) {
      if (!o.closedMesh) continue;
      const Eigen::Vector3d local = o.pose.inverse() * c;
      if (o.localBox.contains(local) && CollisionWorld::meshContains(*o.source, local)) return true;
    }
    return false;
  }
};

BulletCollisionWorld::BulletCollisionWorld(const Scene& scene)
    : BulletCollisionWorld(scene, robotShape(scene)) {}

BulletCollisionWorld::BulletCollisionWorld(const Scene& scene, const RobotShape& shape)
    : CollisionWorld(shape), impl_(std::make_unique<Impl>()) {
  const RobotShape& r = robot();
  impl_->robotRadius = boundingRadius(r);
  switch (r.kind) {
    case RobotShape::Kind::Sphere:
      impl_->robot = std::make_unique<btSphereShape>(r.radius);
      break;
    case RobotShape::Kind::Cylinder:
      impl_->robot =
          std::make_unique<btCylinderShapeZ>(btVector3(r.radius, r.radius, 0.5 * r.height));
      break;
    case RobotShape::Kind::Box:
      impl_->robot = std::make_unique<btBoxShape>(toBt(0.5 * r.size));
      break;
  }
  if (r.kind != RobotShape::Kind::Sphere) impl_->robot->setMargin(0);  // keeps outer extents
  impl_->shapes = scene.obstacles;
  for (const auto& src : impl_->shapes) {
    checkObstacle(src);
    Impl::Obstacle o;
    o.source = &src;
    o.pose = src.pose;
    o.transform = toBt(src.pose);
    switch (src.kind) {
      case ShapeKind::Box:
        o.shape = std::make_unique<btBoxShape>(toBt(0.5 * src.size));
        o.shape->setMargin(0);
        break;
      case ShapeKind::Sphere:
        o.shape = std::make_unique<btSphereShape>(src.radius);
        break;
      case ShapeKind::Cylinder:
        o.shape =
            std::make_unique<btCylinderShapeZ>(btVector3(src.radius, src.radius, 0.5 * src.height));
        o.shape->setMargin(0);
        break;
      case ShapeKind::Mesh: {
        for (const auto& v : src.vertices) {
          o.vertexData.insert(o.vertexData.end(),
                              {btScalar(v.x()), btScalar(v.y()), btScalar(v.z())});
        }
        for (const auto& t : src.triangles) {
          o.indexData.insert(o.indexData.end(), {t[0], t[1], t[2]});
          for (int k = 0; k < 3; ++k) o.localBox.extend(src.vertices[t[k]]);
        }
        o.mesh = std::make_unique<btTriangleIndexVertexArray>(
            static_cast<int>(src.triangles.size()), o.indexData.data(), 3 * sizeof(int),
            static_cast<int>(src.vertices.size()), o.vertexData.data(), 3 * sizeof(btScalar));
        o.shape = std::make_unique<btBvhTriangleMeshShape>(o.mesh.get(), true);
        o.shape->setMargin(0);
        o.closedMesh = isClosedMesh(src);
        break;
      }
    }
    impl_->obstacles.push_back(std::move(o));
  }
  impl_->pool.push_back(impl_->makeContext());
}

BulletCollisionWorld::~BulletCollisionWorld() = default;

bool BulletCollisionWorld::inCollision(const Eigen::Isometry3d& robotPose) const {
  return impl_->collides(robotPose, nullptr);
}

double BulletCollisionWorld::clearance(const Eigen::Isometry3d& robotPose) const {
  double deepest = 0;
  if (impl_->collides(robotPose, &deepest)) return deepest;
  const btTransform tr = toBt(robotPose);
  const Eigen::Vector3d c = robotPose.translation();
  double best = std::numeric_limits<double>::infinity();
  // Convex obstacles first: their bounds limit the triangle search below.
  for (const auto& o : impl_->obstacles)
    if (o.shape->isConvex()) {
      const Eigen::Vector3d n = gjkDirection(
          impl_->robot.get(), tr, static_cast<const btConvexShape*>(o.shape.get()), o.transform);
      best = std::min(best, ConvexSeparation::obstacleBound(robot(), robotPose, *o.source, n));
    }
  for (const auto& o : impl_->obstacles) {
    if (o.shape->isConvex()) continue;
    const Eigen::Vector3d local = o.pose.inverse() * c;
    // Any vertex bounds the distance from above (the robot contains its centre): only
    // triangles within robotRadius + bound of the centre matter.
    double bound = best;
    for (const auto& v : o.source->vertices) bound = std::min(bound, (v - local).norm());
    const double reach = impl_->robotRadius + bound;
    if (o.localBox.exteriorDistance(local) > reach) continue;
    TriangleDistance cb;
    cb.robot = impl_->robot.get();
    cb.shape = &robot();
    cb.mesh = o.source;
    cb.robotRadius = impl_->robotRadius;
    cb.skipBeyond = bound;
    cb.robotInMesh = o.transform.inverse() * tr;
    cb.robotPose = o.pose.inverse() * robotPose;
    const btVector3 lo = toBt(local - Eigen::Vector3d::Constant(reach));
    const btVector3 hi = toBt(local + Eigen::Vector3d::Constant(reach));
    static_cast<const btBvhTriangleMeshShape*>(o.shape.get())->processAllTriangles(&cb, lo, hi);
    best = std::min(best, cb.best);
  }
  // Not colliding: report a positive distance even where the bound is <= 0.
  return std::max(best, std::numeric_limits<double>::min());
}

}  // namespace ompl_deform::planning
