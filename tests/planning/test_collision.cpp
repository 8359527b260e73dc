// Collision worlds: Bullet and FCL against analytic truth (and so each other) on random poses
// in scenes with every shape kind; clearance against analytic distances; thread safety.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <random>
#include <thread>

#include "AnalyticGeometry.h"
#include "ompl_deform/fem/SurfaceMesh.h"
#include "ompl_deform/planning/CollisionWorld.h"
#include "ompl_deform/planning/PlanningError.h"
#include "ompl_deform/planning/Scene.h"

using namespace ompl_deform::planning;
using analytic::boxBoxSeparation;
using analytic::boxDistance;

namespace {

constexpr double kBand = 1e-3;  // poses this close to a contact are not compared

Eigen::Matrix3d rpy(double r, double p, double y) {
  return (Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Isometry3d pose(const Eigen::Vector3d& t,
                       const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = t;
  T.linear() = R;
  return T;
}

/** Signed distance from local point \p p to the z cylinder of radius \p r, half height \p hh. */
double cylinderDistance(const Eigen::Vector3d& p, double r, double hh) {
  const Eigen::Vector2d d(std::hypot(p.x(), p.y()) - r, std::abs(p.z()) - hh);
  return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
}

/** Signed distance from \p p to the square [-s/2, s/2]^2 x {0} (a plate; never negative). */
double plateDistance(const Eigen::Vector3d& p, double s) {
  const Eigen::Vector2d q = p.head<2>().cwiseAbs() - Eigen::Vector2d::Constant(s / 2);
  return std::hypot(q.cwiseMax(0.0).norm(), p.z());
}

RigidObstacle box(const Eigen::Vector3d& c, const Eigen::Vector3d& size, const Eigen::Matrix3d& R) {
  RigidObstacle o;
  o.name = "box";
  o.kind = ShapeKind::Box;
  o.pose = pose(c, R);
  o.size = size;
  return o;
}
RigidObstacle sphere(const Eigen::Vector3d& c, double r) {
  RigidObstacle o;
  o.name = "sphere";
  o.kind = ShapeKind::Sphere;
  o.pose = pose(c);
  o.radius = r;
  return o;
}
RigidObstacle cylinder(const Eigen::Vector3d& c, double r, double h, const Eigen::Matrix3d& R) {
  RigidObstacle o;
  o.name = "cylinder";
  o.kind = ShapeKind::Cylinder;
  o.pose = pose(c, R);
  o.radius = r;
  o.height = h;
  return o;
}
RigidObstacle mesh(const ompl_deform::fem::SurfaceMesh& m, const Eigen::Vector3d& c,
                   const Eigen::Matrix3d& R, const std::string& name) {
  RigidObstacle o;
  o.name = name;
  o.kind = ShapeKind::Mesh;
  o.pose = pose(c, R);
  o.vertices = m.vertices();
  for (const auto& t : m.triangles()) o.triangles.emplace_back(t[0], t[1], t[2]);
  return o;
}
/** Open mesh: the square plate of side \p s in the local xy plane (2 triangles). */
RigidObstacle plate(double s, const Eigen::Vector3d& c, const Eigen::Matrix3d& R) {
  const double h = s / 2;
  ompl_deform::fem::SurfaceMesh m({{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}},
                                  {{0, 1, 2}, {0, 2, 3}});
  return mesh(m, c, R, "plate");
}

/** Signed distance of world point \p p to obstacle \p o; mesh obstacles are box meshes of size
    \p meshBox (or the plate when named "plate"). */
double signedDistance(const RigidObstacle& o, const Eigen::Vector3d& p,
                      const Eigen::Vector3d& meshBox, double plateSize) {
  const Eigen::Vector3d l = o.pose.inverse() * p;
  switch (o.kind) {
    case ShapeKind::Box:
      return boxDistance(l, o.size / 2);
    case ShapeKind::Sphere:
      return l.norm() - o.radius;
    case ShapeKind::Cylinder:
      return cylinderDistance(l, o.radius, o.height / 2);
    case ShapeKind::Mesh:
      return o.name == "plate" ? plateDistance(l, plateSize) : boxDistance(l, meshBox / 2);
  }
  return 0;
}

const Eigen::Vector3d kMeshBox(0.5, 0.5, 0.5);
constexpr double kPlate = 0.6;

/** 3D scene with a box, sphere, cylinder, closed box mesh and open plate mesh. */
Scene scene3d(RobotKind kind, double radius) {
  Scene s;
  s.dimension = 3;
  s.boundsMin = Eigen::Vector3d::Constant(-2);
  s.boundsMax = Eigen::Vector3d::Constant(2);
  s.robot.kind = kind;
  s.robot.radius = radius;
  s.obstacles = {
      box({0.8, 0, 0}, {0.6, 0.4, 0.5}, rpy(0.17, 0.35, 0.52)),
      sphere({-0.8, 0.5, 0}, 0.4),
      cylinder({0, -0.9, 0.3}, 0.3, 0.8, rpy(0.52, 0, 0)),
      mesh(ompl_deform::fem::SurfaceMesh::box(kMeshBox), {0, 0.9, -0.5}, rpy(0, 0, M_PI / 4),
           "meshbox"),
      plate(kPlate, {0, 0, 1.0}, rpy(0.3, 0, 0.2)),
  };
  return s;
}

struct Tally {
  int compared = 0, colliding = 0, wrong = 0;
};

/** Compare both backends to \p truth on \p n poses from \p sample; truth returns the robot's
    signed margin to the nearest obstacle (negative: colliding). */
template <class Sample, class Truth>
Tally compareToTruth(const Scene& scene, int n, Sample sample, Truth truth) {
  const auto bullet = makeCollisionWorld(scene, "bullet");
  const auto fcl = makeCollisionWorld(scene, "fcl");
  std::mt19937 rng(7);
  Tally t;
  for (int i = 0; i < n; ++i) {
    const Eigen::Isometry3d T = sample(rng);
    const double margin = truth(T);
    if (std::abs(margin) < kBand) continue;
    const bool expected = margin < 0;
    ++t.compared;
    t.colliding += expected;
    const bool b = bullet->inCollision(T), f = fcl->inCollision(T);
    if (b != expected || f != expected) {
      ++t.wrong;
      ADD_FAILURE() << "pose " << T.translation().transpose() << ": truth " << expected
                    << " (margin " << margin << "), bullet " << b << ", fcl " << f;
    }
  }
  return t;
}

Eigen::Vector3d uniform(std::mt19937& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  return {u(rng), u(rng), u(rng)};
}

Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> g;
  return Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
}

}  // namespace

TEST(CollisionWorld, BackendsAgreeWithAnalyticTruthForASphereRobot) {
  const double r = 0.15;
  const Scene s = scene3d(RobotKind::Sphere, r);
  const Tally t = compareToTruth(
      s, 3000, [](std::mt19937& rng) { return pose(uniform(rng, -1.3, 1.3)); },
      [&](const Eigen::Isometry3d& T) {
        double m = 1e9;
        for (const auto& o : s.obstacles)
          m = std::min(m, signedDistance(o, T.translation(), kMeshBox, kPlate) - r);
        return m;
      });
  EXPECT_GE(t.compared, 2500);
  EXPECT_GE(t.colliding, 200);
  EXPECT_GE(t.compared - t.colliding, 200);
  EXPECT_EQ(t.wrong, 0);
}

TEST(CollisionWorld, BackendsAgreeWithAnalyticTruthForAPointRobotInsideSolids) {
  const double r = CollisionWorld::kPointRadius;
  const Scene s = scene3d(RobotKind::Point, 0);
  int insideMesh = 0;
  const Tally t = compareToTruth(
      s, 3000, [](std::mt19937& rng) { return pose(uniform(rng, -1.3, 1.3)); },
      [&](const Eigen::Isometry3d& T) {
        double m = 1e9;
        for (const auto& o : s.obstacles) {
          const double d = signedDistance(o, T.translation(), kMeshBox, kPlate) - r;
          if (o.name == "meshbox" && d < -kBand) ++insideMesh;
          m = std::min(m, d);
        }
        return m;
      });
  EXPECT_GE(t.compared, 2500);
  EXPECT_GE(t.colliding, 100);
  EXPECT_GE(insideMesh, 10);  // points inside the closed mesh, away from its surface
  EXPECT_EQ(t.wrong, 0);
}

TEST(CollisionWorld, BackendsAgreeWithAnalyticTruthForAPlanarDiscRobot) {
  Scene s;
  s.dimension = 2;
  s.planeHeight = 0.5;
  s.extrusionHeight = 1.5;
  s.boundsMin = {0, 0, -0.25};
  s.boundsMax = {4, 3, 1.25};
  s.robot.kind = RobotKind::Disc;
  s.robot.radius = 0.2;
  s.robot.height = 0.1;
  const Eigen::Matrix3d yaw = rpy(0, 0, M_PI / 6);
  s.obstacles = {
      box({1, 1, 0.5}, {0.5, 0.2, 1.5}, yaw),
      cylinder({3, 1, 0.5}, 0.25, 1.5, Eigen::Matrix3d::Identity()),
      sphere({2, 2, 0.7}, 0.3),
      mesh(ompl_deform::fem::SurfaceMesh::box({0.5, 0.5, 1.5}), {3, 2.3, 0.5}, rpy(0, 0, 1.0),
           "meshbox"),
  };
  const double r = s.robot.radius, hh = s.robot.height / 2;
  const Tally t = compareToTruth(
      s, 3000,
      [&](std::mt19937& rng) {
        std::uniform_real_distribution<double> x(0, 4), y(0, 3), a(-M_PI, M_PI);
        return pose({x(rng), y(rng), 0.5}, rpy(0, 0, a(rng)));
      },
      [&](const Eigen::Isometry3d& T) {
        const Eigen::Vector3d c = T.translation();
        double m = 1e9;
        for (const auto& o : s.obstacles) {
          if (o.kind == ShapeKind::Sphere) {  // sphere vs the robot's vertical cylinder
            const Eigen::Vector3d d = o.pose.translation() - c;
            const double dr = std::max(std::hypot(d.x(), d.y()) - r, 0.0);
            const double dz = std::max(std::abs(d.z()) - hh, 0.0);
            m = std::min(m, std::hypot(dr, dz) - o.radius);
          } else {  // prisms over the robot's height: the planar distance decides
            Eigen::Vector3d l = o.pose.inverse() * c;
            l.z() = 0;
            const Eigen::Vector3d size =
                o.kind == ShapeKind::Mesh ? Eigen::Vector3d(0.5, 0.5, 1.5) : o.size;
            const double d =
                o.kind == ShapeKind::Cylinder ? l.norm() - o.radius : boxDistance(l, size / 2);
            m = std::min(m, d - r);
          }
        }
        return m;
      });
  EXPECT_GE(t.compared, 2500);
  EXPECT_GE(t.colliding, 200);
  EXPECT_EQ(t.wrong, 0);
}

TEST(CollisionWorld, BackendsAgreeWithSeparatingAxisTruthForARotatedBoxRobot) {
  Scene s;
  s.dimension = 3;
  s.robot.kind = RobotKind::RigidBody;
  s.robot.boxSize = {0.4, 0.2, 0.1};
  const Eigen::Vector3d boxSize(0.6, 0.4, 0.5);
  s.obstacles = {
      box({0.6, 0, 0}, boxSize, rpy(0.17, 0.35, 0.52)),
      sphere({-0.6, 0.5, 0}, 0.3),
      mesh(ompl_deform::fem::SurfaceMesh::box(kMeshBox), {0, -0.6, 0.2}, rpy(0.4, -0.2, 0.8),
           "meshbox"),
  };
  const Eigen::Vector3d hr = s.robot.boxSize / 2;
  const Tally t = compareToTruth(
      s, 2000, [](std::mt19937& rng) { return pose(uniform(rng, -1.1, 1.1), randomRotation(rng)); },
      [&](const Eigen::Isometry3d& T) {
        const double a = boxBoxSeparation(hr, T, boxSize / 2, s.obstacles[0].pose);
        const double b = boxDistance(T.inverse() * s.obstacles[1].pose.translation(), hr) -
                         s.obstacles[1].radius;
        const double c = boxBoxSeparation(hr, T, kMeshBox / 2, s.obstacles[2].pose);
        return std::min({a, b, c});
      });
  EXPECT_GE(t.compared, 1500);
  EXPECT_GE(t.colliding, 100);
  EXPECT_EQ(t.wrong, 0);
}

TEST(CollisionWorld, ClearanceMatchesAnalyticDistances) {
  const double r = 0.1;
  const Scene s = scene3d(RobotKind::Sphere, r);
  for (const std::string backend : {"bullet", "fcl"}) {
    const auto w = makeCollisionWorld(s, backend);
    EXPECT_EQ(w->name(), backend);
    std::mt19937 rng(11);
    int compared = 0;
    for (int i = 0; i < 600; ++i) {
      const Eigen::Vector3d c = uniform(rng, -1.5, 1.5);
      double truth = 1e9;
      for (const auto& o : s.obstacles)
        truth = std::min(truth, signedDistance(o, c, kMeshBox, kPlate) - r);
      if (truth < kBand) {
        if (truth < -kBand) {
          EXPECT_LE(w->clearance(pose(c)), 0) << backend << " " << c.transpose();
        }
        continue;
      }
      ++compared;
      EXPECT_NEAR(w->clearance(pose(c)), truth, 1e-3) << backend << " at " << c.transpose();
    }
    EXPECT_GE(compared, 300) << backend;
  }
}

TEST(CollisionWorld, ClearanceOfBoxRobotMatchesBoxAndSphereDistances) {
  Scene s;
  s.dimension = 3;
  s.robot.kind = RobotKind::RigidBody;
  s.robot.boxSize = {0.4, 0.2, 0.1};
  Scene boxScene = s, sphereScene = s;
  boxScene.obstacles = {box({0, 0, 0}, {0.6, 0.4, 0.5}, Eigen::Matrix3d::Identity())};
  sphereScene.obstacles = {sphere({0.2, -0.1, 0.3}, 0.3)};
  for (const std::string backend : {"bullet", "fcl"}) {
    const auto wb = makeCollisionWorld(boxScene, backend);
    const auto ws = makeCollisionWorld(sphereScene, backend);
    std::mt19937 rng(5);
    for (int i = 0; i < 300; ++i) {
      // Axis-aligned robot and box: the distance of the two AABBs.
      const Eigen::Vector3d c = uniform(rng, -1.5, 1.5);
      const Eigen::Vector3d gap = (c.cwiseAbs() - Eigen::Vector3d(0.5, 0.3, 0.3)).cwiseMax(0.0);
      if (gap.norm() > kBand) {
        EXPECT_NEAR(wb->clearance(pose(c)), gap.norm(), 1e-3) << backend << " " << c.transpose();
      }
      // Rotated robot and sphere: the sphere centre's distance to the box minus the radius.
      const Eigen::Isometry3d T = pose(c, randomRotation(rng));
      const double d = boxDistance(T.inverse() * Eigen::Vector3d(0.2, -0.1, 0.3),
                                   Eigen::Vector3d(0.2, 0.1, 0.05)) -
                       0.3;
      if (d > kBand) {
        EXPECT_NEAR(ws->clearance(T), d, 1e-3) << backend << " " << c.transpose();
      }
    }
  }
}

TEST(CollisionWorld, EmptyWorldAndCollidingClearance) {
  Scene s = scene3d(RobotKind::Sphere, 0.2);
  Scene empty = s;
  empty.obstacles.clear();
  for (const std::string backend : {"bullet", "fcl"}) {
    const auto w = makeCollisionWorld(empty, backend);
    EXPECT_FALSE(w->inCollision(pose({0, 0, 0})));
    EXPECT_EQ(w->clearance(pose({0, 0, 0})), std::numeric_limits<double>::infinity());
    const auto full = makeCollisionWorld(s, backend);
    const Eigen::Isometry3d inSphere = pose({-0.8, 0.5, 0});
    EXPECT_TRUE(full->inCollision(inSphere));
    EXPECT_LE(full->clearance(inSphere), 0);
  }
  // Bullet reports the penetration: a 0.2 sphere 0.1 deep into the 0.4 sphere.
  const auto bullet = makeCollisionWorld(s, "bullet");
  EXPECT_NEAR(bullet->clearance(pose({-0.8 + 0.5, 0.5, 0})), -0.1, 1e-3);
}

TEST(CollisionWorld, ClosedMeshesAreSolidOpenMeshesAreSurfaces) {
  Scene s;
  s.dimension = 3;
  s.robot.kind = RobotKind::Sphere;
  s.robot.radius = 0.05;
  const auto cube = ompl_deform::fem::SurfaceMesh::box({1, 1, 1});
  s.obstacles = {mesh(cube, {0, 0, 0}, Eigen::Matrix3d::Identity(), "cube")};
  EXPECT_TRUE(CollisionWorld::isClosedMesh(s.obstacles[0]));
  Scene open = s;
  open.obstacles[0].triangles.pop_back();  // a hole: now an open surface
  EXPECT_FALSE(CollisionWorld::isClosedMesh(open.obstacles[0]));
  for (const std::string backend : {"bullet", "fcl"}) {
    const auto closedWorld = makeCollisionWorld(s, backend);
    const auto openWorld = makeCollisionWorld(open, backend);
    EXPECT_TRUE(closedWorld->inCollision(pose({0.1, 0.2, 0})));  // inside, off the surface
    EXPECT_FALSE(openWorld->inCollision(pose({0.1, 0.2, 0})));   // documented limit
    EXPECT_TRUE(openWorld->inCollision(pose({0.48, 0, 0})));     // surface contact
    EXPECT_FALSE(closedWorld->inCollision(pose({0.6, 0, 0})));
    EXPECT_NEAR(closedWorld->clearance(pose({0.6, 0, 0})), 0.05, 1e-3);
  }
}

TEST(CollisionWorld, QueriesFromManyThreadsMatchSerialAnswers) {
  const Scene s = scene3d(RobotKind::Sphere, 0.15);
  for (const std::string backend : {"bullet", "fcl"}) {
    const auto w = makeCollisionWorld(s, backend);
    std::mt19937 rng(3);
    std::vector<Eigen::Isometry3d> poses;
    for (int i = 0; i < 400; ++i) poses.push_back(pose(uniform(rng, -1.3, 1.3)));
    std::vector<char> hit(poses.size());
    std::vector<double> dist(poses.size());
    for (size_t i = 0; i < poses.size(); ++i) {
      hit[i] = w->inCollision(poses[i]);
      dist[i] = w->clearance(poses[i]);
    }
    std::atomic<int> mismatches{0};
    std::vector<std::thread> threads;
    for (int k = 0; k < 4; ++k)
      threads.emplace_back([&, k] {
        for (int rep = 0; rep < 3; ++rep)
          for (size_t j = 0; j < poses.size(); ++j) {
            const size_t i = (j * 7 + k * 13 + rep) % poses.size();
            if (w->inCollision(poses[i]) != static_cast<bool>(hit[i])) ++mismatches;
            if (std::abs(w->clearance(poses[i]) - dist[i]) > 1e-9) ++mismatches;
          }
      });
    for (auto& t : threads) t.join();
    EXPECT_EQ(mismatches.load(), 0) << backend;
  }
}

TEST(CollisionWorld, FactoryRejectsUnknownBackendsAndBadShapes) {
  const Scene s = scene3d(RobotKind::Sphere, 0.1);
  EXPECT_EQ(makeCollisionWorld(s)->name(), "bullet");
  try {
    makeCollisionWorld(s, "ode");
    ADD_FAILURE() << "no error for backend 'ode'";
  } catch (const PlanningError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'ode'"), std::string::npos) << m;
    EXPECT_NE(m.find("bullet, fcl"), std::string::npos) << m;
  }
  Scene bad = s;
  bad.obstacles[1].radius = -1;
  EXPECT_THROW(makeCollisionWorld(bad, "bullet"), PlanningError);
  EXPECT_THROW(makeCollisionWorld(bad, "fcl"), PlanningError);
  bad = s;
  bad.obstacles[3].triangles[0] = Eigen::Vector3i(0, 1, 999);
  EXPECT_THROW(makeCollisionWorld(bad, "fcl"), PlanningError);
  bad = s;
  bad.robot.kind = RobotKind::Disc;  // dimension 3
  EXPECT_THROW(makeCollisionWorld(bad, "bullet"), PlanningError);
}
