#pragma once
// Test-only scenes with corners for motion validation (a wall with a doorway, an L-shaped
// obstacle, rotated boxes, a rotated closed box mesh) and their analytic signed distance to the
// robot, computed with AnalyticGeometry (independent of the collision backends).
#include <ompl/base/State.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "AnalyticGeometry.h"
#include "ompl_deform/fem/SurfaceMesh.h"
#include "ompl_deform/planning/Scene.h"
#include "ompl_deform/planning/StateGeometry.h"

namespace motion_test {

using namespace ompl_deform::planning;

/** Closed box mesh obstacle of full sides \p size at \p pose; `size` is kept for the analytic
    distance (the backends read the mesh). */
inline RigidObstacle boxMesh(const Eigen::Isometry3d& pose, const Eigen::Vector3d& size) {
  RigidObstacle m;
  m.name = "mesh_box";
  m.kind = ShapeKind::Mesh;
  m.pose = pose;
  const auto box = ompl_deform::fem::SurfaceMesh::box(size);
  m.vertices = box.vertices();
  for (const auto& t : box.triangles()) m.triangles.emplace_back(t[0], t[1], t[2]);
  m.size = size;
  return m;
}

/** Planar scene (4 x 3 m): wall at x = 2 with a 0.3 m doorway, an L of two boxes, three
    rotated boxes and a rotated box mesh; robot \p robot (YAML mapping), start and goal. */
inline Scene planarScene(const std::string& robot, const std::string& start,
                         const std::string& goal) {
  Scene s = Scene::parse(
      "dimension: 2\n"
      "bounds: {min: [0, 0], max: [4, 3]}\n"
      "plane_height: 0.2\n"
      "robot: " +
          robot +
          "\n"
          "obstacles:\n"
          "  - {name: wall_low, type: box, position: [2, 0.6], size: [0.1, 1.2]}\n"
          "  - {name: wall_high, type: box, position: [2, 2.25], size: [0.1, 1.5]}\n"
          "  - {name: l_bar, type: box, position: [0.8, 2.2], size: [0.8, 0.1]}\n"
          "  - {name: l_leg, type: box, position: [1.15, 1.9], size: [0.1, 0.6]}\n"
          "  - {name: rot_a, type: box, position: [3.0, 1.0], size: [0.4, 0.2], yaw_deg: 30}\n"
          "  - {name: rot_b, type: box, position: [1.0, 0.8], size: [0.3, 0.3], yaw_deg: 45}\n"
          "  - {name: rot_c, type: box, position: [3.2, 2.3], size: [0.5, 0.1], yaw_deg: -60}\n"
          "start: " +
          start +
          "\n"
          "goal: " +
          goal + "\n",
      "planar_corners.yaml");
  s.obstacles.push_back(boxMesh(
      Eigen::Translation3d(2.9, 0.3, 0.2) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()),
      {0.3, 0.2, 2.0}));
  return s;
}

/** Scene in 3D (2 m cube): a wall at x = 1 with a 0.35 m square window, two rotated boxes and
    a rotated box mesh; robot \p robot. */
inline Scene spatialScene(const std::string& robot, const std::string& start,
                          const std::string& goal) {
  Scene s = Scene::parse(
      "dimension: 3\n"
      "bounds: {min: [0, 0, 0], max: [2, 2, 2]}\n"
      "robot: " +
          robot +
          "\n"
          "obstacles:\n"
          "  - {name: w_left, type: box, position: [1, 0.4125, 1], size: [0.1, 0.825, 2]}\n"
          "  - {name: w_right, type: box, position: [1, 1.5875, 1], size: [0.1, 0.825, 2]}\n"
          "  - {name: w_low, type: box, position: [1, 1, 0.4125], size: [0.1, 0.35, 0.825]}\n"
          "  - {name: w_high, type: box, position: [1, 1, 1.5875], size: [0.1, 0.35, 0.825]}\n"
          "  - {name: r1, type: box, position: [0.5, 1.2, 0.8], size: [0.4, 0.2, 0.3], "
          "rpy_deg: [20, 35, 50]}\n"
          "  - {name: r2, type: box, position: [1.5, 0.7, 1.3], size: [0.3, 0.5, 0.15], "
          "rpy_deg: [-40, 10, 75]}\n"
          "start: " +
          start +
          "\n"
          "goal: " +
          goal + "\n",
      "spatial_corners.yaml");
  s.obstacles.push_back(boxMesh(Eigen::Translation3d(1.5, 1.5, 0.5) *
                                    Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 1, 0).normalized()),
                                {0.3, 0.3, 0.3}));
  return s;
}

/** A named test scene. */
struct Case {
  std::string name;
  Scene scene;
};

/** The scenes of the tests: planar point, sphere (R^2) and disc (SE(2)) robots, a sphere in
    R^3 and a box in SE(3). */
inline std::vector<Case> cases() {
  return {
      {"planar point", planarScene("{type: point}", "[0.3, 0.3]", "[3.7, 2.7]")},
      {"planar sphere", planarScene("{type: sphere, radius: 0.08}", "[0.3, 0.3]", "[3.7, 2.7]")},
      {"planar disc",
       planarScene("{type: disc, radius: 0.05, height: 0.1}", "[0.3, 0.3, 0]", "[3.7, 2.7, 0]")},
      {"spatial sphere",
       spatialScene("{type: sphere, radius: 0.05}", "[0.2, 0.2, 0.2]", "[1.8, 1.8, 1.8]")},
      {"spatial box", spatialScene("{type: rigid_body, size: [0.25, 0.1, 0.06]}",
                                   "[0.2, 0.2, 0.2, 0, 0, 0, 1]", "[1.8, 1.8, 1.8, 0, 0, 0, 1]")},
  };
}

/** Signed distance (negative: penetration) between the robot of \p s at world pose \p T and
    the nearest obstacle; every obstacle is a box (meshes are box meshes of their `size`). In
    dimension 2 obstacles must be vertical prisms covering the robot cylinder's height. */
inline double signedDistance(const Scene& s, const Eigen::Isometry3d& T) {
  double best = std::numeric_limits<double>::infinity();
  const RobotSpec& r = s.robot;
  const double radius = r.kind == RobotKind::Point ? 1e-4 : r.radius;
  for (const auto& o : s.obstacles) {
    const Eigen::Vector3d h = o.size / 2;
    if (s.dimension == 2) {
      const Eigen::Vector3d l = o.pose.inverse() * T.translation();
      if (std::abs(o.pose.linear()(2, 2) - 1) > 1e-12 || std::abs(l.z()) + r.height / 2 > h.z())
        throw std::logic_error("planar analytic distance needs prisms covering the robot");
      best = std::min(best, analytic::boxDistance(l, h) - radius);
    } else if (r.kind == RobotKind::RigidBody) {
      const Eigen::Vector3d hr = r.boxSize / 2;
      const double sep = analytic::boxBoxSeparation(hr, T, h, o.pose);
      best = std::min(best, sep > 0 ? analytic::boxBoxDistance(hr, T, h, o.pose) : sep);
    } else {
      best = std::min(best, analytic::boxDistance(o.pose.inverse() * T.translation(), h) - radius);
    }
  }
  return best;
}

/** Uniformly random state values of \p s's space (SE(3): a uniform random quaternion, SE(2): a
    yaw in [-pi, pi)). */
inline std::vector<double> randomValues(const Scene& s, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> g;
  std::vector<double> v;
  for (int i = 0; i < s.dimension; ++i)
    v.push_back(s.boundsMin[i] + (s.boundsMax[i] - s.boundsMin[i]) * u(rng));
  if (s.robot.kind == RobotKind::Disc) v.push_back(-M_PI + 2 * M_PI * u(rng));
  if (s.robot.kind == RobotKind::RigidBody) {
    Eigen::Vector4d q(g(rng), g(rng), g(rng), g(rng));
    q.normalize();
    v.insert(v.end(), {q[0], q[1], q[2], q[3]});
  }
  return v;
}

}  // namespace motion_test
