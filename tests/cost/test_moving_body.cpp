// A body of several posed shapes (ContactSimulator::simulateBody): one translating shape is
// simulatePath() bitwise; rotated shapes against their upright equivalents; a capsule's
// push-out against the analytic distance to its segment; a body far from the object costs 0.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ContactResultCheck.h"
#include "ompl_deform/cost/ContactSimulator.h"
#include "ompl_deform/cost/CostError.h"

namespace ompl_deform::cost {
namespace {

using Waypoints = std::vector<std::vector<Eigen::Isometry3d>>;

DeformableObjectConstPtr foamCube() {
  return std::make_shared<DeformableObject>(ObjectLibrary::make("foam_cube"));
}

// One shape per waypoint at \p points with the constant rotation \p rot.
Waypoints posed(const std::vector<Eigen::Vector3d>& points,
                const Eigen::Matrix3d& rot = Eigen::Matrix3d::Identity()) {
  Waypoints w;
  for (const auto& p : points) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = rot;
    t.translation() = p;
    w.push_back({t});
  }
  return w;
}

MovingBody single(const RobotShape& s) {
  MovingBody b;
  b.add(s);
  return b;
}

// A bent sweep over the cube's top face, 3 cm deep for a 4 cm sphere.
std::vector<Eigen::Vector3d> cubeSweep(const DeformableObject& o, double radius) {
  const double z = o.mesh.bounds().second.z() + radius - 0.03;
  return {{0.02, -0.3, z}, {0.0, 0.0, z - 0.01}, {0.1, 0.3, z}};
}

TEST(MovingBody, OneTranslatingShapeIsSimulatePathBitwise) {
  auto curtain = std::make_shared<DeformableObject>(ObjectLibrary::make("curtain"));
  const auto [lo, hi] = curtain->mesh.bounds();
  const RobotShape disc = RobotShape::cylinder(0.15, lo.z() - 0.15, hi.z() + 0.15);
  const ContactSimulator onCurtain(curtain, disc);
  const ContactSimulator onCube(foamCube(), RobotShape::sphere(0.04));
  struct Case {
    const ContactSimulator* sim;
    std::vector<Eigen::Vector3d> path;
  };
  const std::vector<Case> cases = {{&onCurtain, {{0, -0.5, 0}, {0, 0.1, 0}, {0.8, 0.1, 0}}},
                                   {&onCurtain, {{0.1, -0.6, 0}, {-0.05, 0.6, 0}}},
                                   {&onCube, cubeSweep(onCube.object(), 0.04)}};
  for (const Case& c : cases) {
    const TrajectoryResult path = c.sim->simulatePath(c.path);
    const TrajectoryResult body = c.sim->simulateBody(single(c.sim->robot()), posed(c.path));
    ASSERT_GT(path.cost, 0);
    expectSameResult(body, path);
  }
}

TEST(MovingBody, RotatedShapesActAsTheirUprightEquivalents) {
  const ContactSimulator sim(foamCube(), RobotShape::sphere(0.04));
  const auto sweep = cubeSweep(sim.object(), 0.04);
  const Eigen::Matrix3d tilt =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  // A capsule of length 0 is a sphere whatever its rotation.
  const double sphere = sim.simulatePath(sweep).cost;
  const double capsule =
      sim.simulateBody(single(RobotShape::capsule(0.04, 0)), posed(sweep, tilt)).cost;
  ASSERT_GT(sphere, 0);
  EXPECT_NEAR(capsule, sphere, 1e-9 * sphere);
  // A box turned by 90 degrees about z is the box with x and y swapped.
  const Eigen::Matrix3d quarter =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const double turned =
      sim.simulateBody(single(RobotShape::box({0.03, 0.05, 0.02})), posed(sweep, quarter)).cost;
  const double swapped =
      sim.simulateBody(single(RobotShape::box({0.05, 0.03, 0.02})), posed(sweep)).cost;
  ASSERT_GT(swapped, 0);
  EXPECT_NEAR(turned, swapped, 1e-6 * swapped);
}

TEST(MovingBody, TurningShapesWeightTheEnergyByTheirCentresTravel) {
  // A disc robot carried on a 0.6 m arm about a vertical axis through the curtain turns as it
  // goes: its step length counts the turn at its bounding radius (0.76 m), so it takes over
  // twice the steps, but its energy is weighted by its centre's travel, so it costs what the
  // disc translating through the same centres does, up to the step grid (unweighted it would
  // cost about 2.3 times as much).
  auto curtain = std::make_shared<DeformableObject>(ObjectLibrary::make("curtain"));
  const auto [lo, hi] = curtain->mesh.bounds();
  const RobotShape disc = RobotShape::cylinder(0.15, lo.z() - 0.15, hi.z() + 0.15);
  const ContactSimulator sim(curtain, disc);
  Waypoints turning;
  std::vector<Eigen::Vector3d> centres;
  for (int k = 0; k <= 20; ++k) {
    const Eigen::Isometry3d pose =
        Eigen::Translation3d(0.6, 0, 0) *
        Eigen::AngleAxisd(M_PI - 0.6 + 0.06 * k, Eigen::Vector3d::UnitZ()) *
        Eigen::Translation3d(0.6, 0, 0);
    turning.push_back({pose});
    centres.push_back(pose.translation());
  }
  const TrajectoryResult turned = sim.simulateBody(single(disc), turning);
  const TrajectoryResult shifted = sim.simulatePath(centres);
  ASSERT_GT(shifted.cost, 0);
  EXPECT_GT(turned.arcLength.size(), 2 * shifted.arcLength.size());
  EXPECT_NEAR(turned.cost, shifted.cost, 0.05 * shifted.cost);
}

TEST(MovingBody, CapsulePushOutMatchesTheDistanceToItsSegment) {
  const double r = 0.05, h = 0.12;
  const RobotShape c = RobotShape::capsule(r, h);
  EXPECT_EQ(RobotShape::parse(c.toString()).toString(), c.toString());
  EXPECT_DOUBLE_EQ(c.boundingRadius(), r + h);
  EXPECT_THROW(RobotShape::capsule(0.05, -0.1), CostError);
  EXPECT_THROW(RobotShape::parse("capsule:0.05"), CostError);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  int inside = 0;
  for (int t = 0; t < 2000; ++t) {
    const Eigen::Vector3d p(u(rng) * 0.5, u(rng) * 0.5, u(rng));
    // Analytic: distance from p to the segment (0, 0, -h) .. (0, 0, h).
    const Eigen::Vector3d foot(0, 0, std::max(-h, std::min(h, p.z())));
    const double dist = (p - foot).norm();
    Eigen::Vector3d q = p, n;
    const bool pushed = c.pushOut(q, &n);
    EXPECT_EQ(pushed, dist < r) << p.transpose();
    if (!pushed) {
      EXPECT_EQ(q, p);
      continue;
    }
    ++inside;
    // Moved straight away from the closest axis point onto the surface, by r - dist.
    EXPECT_NEAR((q - foot).norm(), r, 1e-12);
    EXPECT_NEAR((q - p).norm(), r - dist, 1e-12);
    EXPECT_NEAR((n - (p - foot) / dist).norm(), 0.0, 1e-9);
  }
  EXPECT_GT(inside, 100);
}

TEST(MovingBody, ShapesThatNeverComeNearCostExactlyZero) {
  const ContactSimulator sim(foamCube(), RobotShape::sphere(0.04));
  MovingBody arm;
  arm.add(RobotShape::capsule(0.05, 0.2), 0);
  arm.add(RobotShape::capsule(0.04, 0.15), 1, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.3)));
  EXPECT_EQ(arm.numBodies(), 2);
  Waypoints w;
  for (int k = 0; k <= 10; ++k) {
    // Swing about a pivot 1 m beside the cube: the shapes stay > 0.5 m away.
    Eigen::Isometry3d link[2];
    link[0] =
        Eigen::Translation3d(1.0, 0, 0) * Eigen::AngleAxisd(0.1 * k, Eigen::Vector3d::UnitY());
    link[1] = link[0] * Eigen::Translation3d(0, 0, 0.2);
    w.push_back(arm.place(link));
  }
  const TrajectoryResult r = sim.simulateBody(arm, w);
  EXPECT_EQ(r.cost, 0.0);
  EXPECT_EQ(r.simulatedSteps, 0);
  // The length counts the rotation: 1 rad at the outer capsule's bounding radius at least.
  EXPECT_GE(r.arcLength.back(), 0.19 + 1e-9);
  // The same swing about the cube's centre goes through it.
  for (int k = 0; k <= 10; ++k) {
    Eigen::Isometry3d link[2];
    link[0] =
        Eigen::Translation3d(0, 0, 0) * Eigen::AngleAxisd(0.3 * k - 1.5, Eigen::Vector3d::UnitY());
    link[1] = link[0] * Eigen::Translation3d(0, 0, 0.2);
    w[k] = arm.place(link);
  }
  EXPECT_GT(sim.simulateBody(arm, w).cost, 0);
}

TEST(MovingBody, BadBodiesAndPosesAreRejected) {
  const ContactSimulator sim(foamCube(), RobotShape::sphere(0.04));
  const auto w = posed({{0, 0, 1}, {0, 1, 1}});
  EXPECT_THROW(sim.simulateBody(MovingBody(), w), CostError);
  const MovingBody one = single(RobotShape::sphere(0.04));
  EXPECT_THROW(sim.simulateBody(one, {w[0]}), CostError);
  Waypoints two = w;
  two[1].push_back(two[1][0]);
  EXPECT_THROW(sim.simulateBody(one, two), CostError);
  Waypoints scaled = w;
  scaled[1][0].linear() *= 2.0;
  EXPECT_THROW(sim.simulateBody(one, scaled), CostError);
  Waypoints nan = w;
  nan[0][0].translation().x() = NAN;
  EXPECT_THROW(sim.simulateBody(one, nan), CostError);
  MovingBody b;
  EXPECT_THROW(b.add(RobotShape::sphere(0.1), -1), CostError);
}

}  // namespace
}  // namespace ompl_deform::cost
