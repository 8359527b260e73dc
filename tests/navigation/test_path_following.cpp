#include <gtest/gtest.h>

#include <cmath>

#include "ompl_deform/navigation/NavigationError.h"
#include "ompl_deform/navigation/PurePursuit.h"
#include "ompl_deform/navigation/WalkingPerson.h"

using namespace ompl_deform::navigation;

namespace {

struct Followed {
  bool done = false;
  double maxCrossTrack = 0, maxSpeed = 0, maxTurnRate = 0, time = 0;
  Eigen::Vector3d end = Eigen::Vector3d::Zero();
};

/** Drive from \p start along \p path at 10 Hz for at most 60 s. */
Followed follow(const std::vector<Eigen::Vector2d>& path, Eigen::Vector3d pose,
                const PurePursuit::Settings& s = {}) {
  PurePursuit pp(s);
  pp.setPath(path);
  Followed f;
  const double dt = 0.1;
  for (int k = 0; k < 600 && !pp.done(); ++k) {
    const PurePursuit::Command c = pp.command(pose);
    f.maxSpeed = std::max(f.maxSpeed, c.speed);
    f.maxTurnRate = std::max(f.maxTurnRate, std::abs(c.turnRate));
    pose = PurePursuit::integrate(pose, c, dt);
    f.maxCrossTrack = std::max(f.maxCrossTrack, pp.distanceToPath(pose.head<2>()));
    f.time += dt;
  }
  f.done = pp.done();
  f.end = pose;
  return f;
}

}  // namespace

TEST(PurePursuit, IntegratesTheDifferentialDriveArc) {
  // Quarter circle of radius 1: v = 1, w = 1 for pi / 2 s from the origin facing +x.
  const Eigen::Vector3d p = PurePursuit::integrate({0, 0, 0}, {1.0, 1.0}, M_PI / 2);
  EXPECT_NEAR(p.x(), 1.0, 1e-12);
  EXPECT_NEAR(p.y(), 1.0, 1e-12);
  EXPECT_NEAR(p.z(), M_PI / 2, 1e-12);
  const Eigen::Vector3d q = PurePursuit::integrate({1, 2, M_PI / 2}, {0.5, 0.0}, 2.0);
  EXPECT_NEAR(q.x(), 1.0, 1e-12);
  EXPECT_NEAR(q.y(), 3.0, 1e-12);
}

TEST(PurePursuit, FollowsAStraightPathAndStopsAtTheGoal) {
  // Starting 0.1 m beside the line and 0.2 rad off its heading.
  const Followed f = follow({{0, 0}, {2, 0}, {4, 0}}, {0, 0.1, 0.2});
  ASSERT_TRUE(f.done);
  EXPECT_LT(f.maxCrossTrack, 0.12);  // never further out than it started (plus the heading)
  EXPECT_LE(f.maxSpeed, 0.5 + 1e-12);
  EXPECT_LE(f.maxTurnRate, 1.5 + 1e-12);
  EXPECT_LT((f.end.head<2>() - Eigen::Vector2d(4, 0)).norm(), 0.05);
  // 4 m at 0.5 m/s take 8 s plus the slow-down near the goal.
  EXPECT_GT(f.time, 8.0);
  EXPECT_LT(f.time, 12.0);
}

TEST(PurePursuit, FollowsAnLShapedGridPath) {
  // A grid path: 0.05 m cells along +x, then a right angle to +y.
  std::vector<Eigen::Vector2d> path;
  for (int i = 0; i <= 60; ++i) path.emplace_back(0.05 * i, 0.0);
  for (int i = 1; i <= 40; ++i) path.emplace_back(3.0, 0.05 * i);
  const Followed f = follow(path, {0, 0, 0});
  ASSERT_TRUE(f.done);
  // Cutting the corner with a 0.4 m look-ahead: the arc through the look-ahead points keeps
  // within (1 - 1 / sqrt 2) 0.4 = 0.12 m of the corner.
  EXPECT_LT(f.maxCrossTrack, 0.12);
  EXPECT_LT((f.end.head<2>() - Eigen::Vector2d(3, 2)).norm(), 0.05);
  EXPECT_NEAR(f.end.z(), M_PI / 2, 0.2);
  // The same path, slower turn rate: still followed, within a wider band.
  PurePursuit::Settings slow;
  slow.maxTurnRate = 0.5;
  const Followed g = follow(path, {0, 0, 0}, slow);
  ASSERT_TRUE(g.done);
  EXPECT_LE(g.maxTurnRate, 0.5 + 1e-12);
  EXPECT_LT(g.maxCrossTrack, 0.3);
  EXPECT_GT(g.time, f.time);
}

TEST(PurePursuit, TurnsOnTheSpotForATargetBehind) {
  PurePursuit pp;
  pp.setPath({{0, 0}, {-2, 0}});
  const PurePursuit::Command c = pp.command({0, 0, 0});
  EXPECT_EQ(c.speed, 0.0);
  EXPECT_DOUBLE_EQ(std::abs(c.turnRate), 1.5);
  PurePursuit::Settings bad;
  bad.lookAhead = 0;
  EXPECT_THROW(PurePursuit{bad}, NavigationError);
  EXPECT_THROW(pp.setPath({}), NavigationError);
}

TEST(WalkingPerson, WalksThePolylineWithAlternatingLegs) {
  // Stands at (0, 0) until t = 2 s, then walks 1 m/s to (3, 0) and on to (3, 2).
  const WalkingPerson w({{0, 0}, {3, 0}, {3, 2}}, 1.0, 2.0, 0.4);
  EXPECT_DOUBLE_EQ(w.length(), 5.0);
  for (double t : {0.0, 1.0, 2.0}) {
    const Person p = w.at(t);
    EXPECT_NEAR(p.position.x(), 0.0, 1e-12);
    EXPECT_NEAR(p.position.y(), 0.0, 1e-12);
    EXPECT_NEAR(p.legOffset, 0.0, 1e-12);  // standing: legs side by side
  }
  Person p = w.at(3.5);  // 1.5 m walked
  EXPECT_NEAR(p.position.x(), 1.5, 1e-12);
  EXPECT_NEAR(p.heading, 0.0, 1e-12);
  p = w.at(6.0);  // 4 m walked: 1 m up the second segment
  EXPECT_NEAR(p.position.x(), 3.0, 1e-12);
  EXPECT_NEAR(p.position.y(), 1.0, 1e-12);
  EXPECT_NEAR(p.heading, M_PI / 2, 1e-12);
  p = w.at(100.0);  // stands at the end, facing along the last segment, legs side by side
  EXPECT_EQ(p.legOffset, 0.0);
  EXPECT_NEAR(p.position.y(), 2.0, 1e-12);
  EXPECT_NEAR(p.heading, M_PI / 2, 1e-12);
  // Legs: 0.2 m walked (half a stride of 0.4 m): the left leg is
  // 0.2 sin(pi / 2) = 0.2 m ahead; half a stride later the right leg leads.
  auto legs = w.at(2.2).legs();
  EXPECT_NEAR(legs.first.x() - 0.2, 0.2, 1e-12);
  EXPECT_NEAR(legs.first.y(), 0.125, 1e-12);
  EXPECT_NEAR(legs.second.x() - 0.2, -0.2, 1e-12);
  EXPECT_NEAR(legs.second.y(), -0.125, 1e-12);
  legs = w.at(2.6).legs();
  EXPECT_NEAR(legs.first.x() - 0.6, -0.2, 1e-12);
  EXPECT_NEAR(legs.second.x() - 0.6, 0.2, 1e-12);
  // The midpoint always lies halfway between the legs.
  for (double t = 0; t < 8; t += 0.37) {
    const Person q = w.at(t);
    const auto l = q.legs();
    EXPECT_NEAR(((l.first + l.second) / 2 - q.position).norm(), 0.0, 1e-12);
    EXPECT_NEAR((l.first - l.second).norm(), std::sqrt(0.25 * 0.25 + 4 * q.legOffset * q.legOffset),
                1e-12);
  }
  // A standing person: one point.
  const WalkingPerson s({{1, 1}}, 0.0);
  EXPECT_NEAR(s.at(5).position.x(), 1.0, 1e-12);
  EXPECT_THROW(WalkingPerson({}, 1.0), NavigationError);
  EXPECT_THROW(WalkingPerson({{0, 0}}, -1.0), NavigationError);
}
